#include "render/strip_chart.h"

#include <algorithm>
#include <cmath>

#include "render/trace_sample.h"

namespace sliderlab::render {

using sim::TraceRow;

Range value_range(const std::vector<Lane>& lanes, double start, double end,
                  std::initializer_list<double TraceRow::*> fields, double minimum_span) {
  double lo = INFINITY;
  double hi = -INFINITY;
  for (const Lane& lane : lanes) {
    // what the charts draw at their left edge: a force held from a row before start
    const TraceRow first = sample_at(lane.trace, start);
    for (const auto field : fields) {
      lo = std::min(lo, first.*field);
      hi = std::max(hi, first.*field);
    }
    for (const TraceRow& row : lane.trace.rows) {
      if (row.t < start || row.t > end) continue;
      for (const auto field : fields) {
        lo = std::min(lo, row.*field);
        hi = std::max(hi, row.*field);
      }
    }
  }
  if (!(hi >= lo)) lo = hi = 0;  // no row inside the window
  if (hi - lo < minimum_span) {
    const double middle = 0.5 * (lo + hi);
    lo = middle - 0.5 * minimum_span;
    hi = middle + 0.5 * minimum_span;
  }
  const double pad = 0.08 * (hi - lo);
  return {lo - pad, hi + pad};
}

std::vector<float> chart_polyline(const sim::Trace& trace, double TraceRow::*field, double start,
                                  double end, const PixelRect& plot, const Range& range) {
  const int columns = std::max(plot.width, 1);
  const double slice = (end - start) / columns;
  const bool held = is_held(field);
  // the value in effect at each column's left edge (entry) and right edge (exit), and the
  // extremes in between in the order they occur
  struct Bin {
    double entry, exit, lo, hi, t_lo, t_hi;
    void add(double value, double t) {
      if (value < lo) {
        lo = value;
        t_lo = t;
      }
      if (value > hi) {
        hi = value;
        t_hi = t;
      }
    }
  };
  std::vector<Bin> bins(static_cast<size_t>(columns));
  auto row = std::lower_bound(trace.rows.begin(), trace.rows.end(), start,
                              [](const TraceRow& r, double time) { return r.t < time; });
  double carried = sample_at(trace, start).*field;
  for (int c = 0; c < columns; ++c) {
    const double left = start + c * slice;
    const double right = c + 1 == columns ? end : left + slice;
    // a force is held from its row on, so a column enters with the value its left
    // neighbour left in effect; a state is read at the edges
    const double entry = held ? carried : sample_at(trace, left).*field;
    Bin bin{entry, entry, entry, entry, left, left};
    for (; row != trace.rows.end() && (row->t < right || (c + 1 == columns && row->t <= end));
         ++row) {
      bin.add((*row).*field, row->t);
      bin.exit = (*row).*field;
    }
    if (!held) bin.exit = sample_at(trace, right).*field;
    bin.add(bin.exit, right);
    carried = bin.exit;
    bins[static_cast<size_t>(c)] = bin;
  }
  const auto to_y = [&](double value) {
    const double share = std::clamp((value - range.lo) / (range.hi - range.lo), 0.0, 1.0);
    return static_cast<float>(plot.y + plot.height - share * plot.height);
  };
  std::vector<float> xy;
  xy.reserve(static_cast<size_t>(columns) * 2 * kChartVerticesPerColumn);
  for (int c = 0; c < columns; ++c) {
    const Bin& bin = bins[static_cast<size_t>(c)];
    const float x = static_cast<float>(plot.x + c + 0.5);
    const bool low_first = bin.t_lo <= bin.t_hi;
    xy.insert(xy.end(), {x, to_y(bin.entry), x, to_y(low_first ? bin.lo : bin.hi), x,
                         to_y(low_first ? bin.hi : bin.lo), x, to_y(bin.exit)});
  }
  return xy;
}

PixelRect plot_area(const PixelRect& panel, int font_px) {
  const int left = static_cast<int>(std::lround(font_px * 3.6));
  const int bottom = font_px + 4;
  const int top = 4;
  const int right = 8;
  return {panel.x + left, panel.y + top, std::max(panel.width - left - right, 1),
          std::max(panel.height - top - bottom, 1)};
}

int chart_columns(const PixelRect& plot, double start, double end, double t) {
  const double share = (t - start) / (end - start);
  return std::clamp(static_cast<int>(share * plot.width), 0, plot.width - 1) + 1;
}

}  // namespace sliderlab::render
