#include "report/decimate.h"

#include <algorithm>
#include <cmath>

namespace sliderlab::report {

ColumnBuilder::ColumnBuilder(double t0, double t1, int width)
    : t0_(t0), t1_(t1), scale_(static_cast<double>(width) / (t1 - t0)), width_(width) {}

void ColumnBuilder::add(double t, double y) {
  if (t < t0_ || t > t1_ || !std::isfinite(y)) return;
  const long index = std::min(static_cast<long>((t - t0_) * scale_), width_ - 1);
  if (index != current_) {
    columns_.push_back({t, t, y, y, y, y, 0.0});
    current_ = index;
    return;
  }
  Column& c = columns_.back();
  c.variation += std::abs(y - c.last);
  c.t_last = t;
  c.last = y;
  c.min = std::min(c.min, y);
  c.max = std::max(c.max, y);
}

std::vector<Column> decimate(std::span<const double> t, std::span<const double> y, double t0,
                             double t1, int width) {
  ColumnBuilder builder(t0, t1, width);
  for (size_t k = 0; k < t.size() && k < y.size(); ++k) builder.add(t[k], y[k]);
  return builder.columns();
}

bool is_band(const Column& column, double pixel) {
  // the shortest path from first to last that visits min and max is
  // 2 (max - min) - |last - first| long; samples that travel further go back and forth
  const double range = column.max - column.min;
  const double through = std::abs(column.last - column.first);
  if (range <= pixel) return false;  // whatever it does, it fits in one pixel
  if (column.variation - (2 * range - through) > pixel) return true;
  // a line first -> last would cut off an extreme inside the column
  return range - through > pixel;
}

size_t Envelope::points() const {
  size_t n = 0;
  for (const auto& line : lines) n += line.size();
  for (const auto& band : bands) n += band.size();
  return n;
}

Envelope envelope(const std::vector<Column>& columns, double pixel) {
  Envelope out;
  bool previous_band = false;
  for (size_t i = 0; i < columns.size(); ++i) {
    const Column& c = columns[i];
    const bool band = is_band(c, pixel);
    if (i == 0 || band != previous_band) {
      if (band)
        out.bands.emplace_back();
      else
        out.lines.emplace_back();
    }
    previous_band = band;
    if (band) {
      out.bands.back().push_back({c.t_first, c.min, c.max});
      if (c.t_last > c.t_first) out.bands.back().push_back({c.t_last, c.min, c.max});
    } else {
      out.lines.back().push_back({c.t_first, c.first});
      if (c.t_last > c.t_first) out.lines.back().push_back({c.t_last, c.last});
    }
  }
  return out;
}

}  // namespace sliderlab::report
