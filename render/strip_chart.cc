#include "render/strip_chart.h"

#include <algorithm>
#include <cmath>

#include "render/trace_sample.h"

namespace sliderlab::render {

using report::TraceRow;

Range value_range(const std::vector<Lane>& lanes, double start, double end,
                  std::initializer_list<double TraceRow::*> fields, double minimum_span) {
  double lo = INFINITY;
  double hi = -INFINITY;
  for (const Lane& lane : lanes)
    for (const TraceRow& row : lane.trace.rows) {
      if (row.t < start || row.t > end) continue;
      for (const auto field : fields) {
        lo = std::min(lo, row.*field);
        hi = std::max(hi, row.*field);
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

std::vector<float> chart_polyline(const report::Trace& trace, double TraceRow::*field, double start,
                                  double end, const PixelRect& plot, const Range& range) {
  const int columns = std::max(plot.width, 1);
  const double slice = (end - start) / columns;
  struct Bin {
    double lo, hi, t_lo, t_hi;
  };
  // each column starts from the trace at its middle, so a column no row falls in still
  // joins its neighbours
  std::vector<Bin> bins(static_cast<size_t>(columns));
  for (int c = 0; c < columns; ++c) {
    const double t = start + (c + 0.5) * slice;
    const double value = sample_at(trace, t).*field;
    bins[static_cast<size_t>(c)] = {value, value, t, t};
  }
  for (const TraceRow& row : trace.rows) {
    if (row.t < start || row.t > end) continue;
    const int c = std::clamp(static_cast<int>((row.t - start) / slice), 0, columns - 1);
    Bin& bin = bins[static_cast<size_t>(c)];
    const double value = row.*field;
    if (value < bin.lo) bin = {value, bin.hi, row.t, bin.t_hi};
    if (value > bin.hi) bin = {bin.lo, value, bin.t_lo, row.t};
  }
  const auto to_y = [&](double value) {
    const double share = std::clamp((value - range.lo) / (range.hi - range.lo), 0.0, 1.0);
    return static_cast<float>(plot.y + plot.height - share * plot.height);
  };
  std::vector<float> xy;
  xy.reserve(static_cast<size_t>(columns) * 4);
  for (int c = 0; c < columns; ++c) {
    const Bin& bin = bins[static_cast<size_t>(c)];
    const float x = static_cast<float>(plot.x + c + 0.5);
    const bool low_first = bin.t_lo <= bin.t_hi;
    xy.insert(xy.end(),
              {x, to_y(low_first ? bin.lo : bin.hi), x, to_y(low_first ? bin.hi : bin.lo)});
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
