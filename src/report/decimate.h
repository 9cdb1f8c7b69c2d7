// A series reduced to the pixel grid it is drawn on, so a plot holds at most a few points
// per pixel column whatever the run's length.
//
//   (t_k, y_k), k = 0..n-1  →  columns of equal width over [t0, t1]: first, last, min, max
//     and the variation inside each column
//   → per column a line (first → last, when that stays within a pixel of every sample)
//     or a band (min..max, when they chatter)
//   → runs of line points and runs of band rows, at most 2 per column
//
// A smooth curve stays a line within one pixel of the samples; a ±6 N chatter at 1 kHz
// becomes a ±6 N band instead of a solid block of zig-zags.
#pragma once

#include <span>
#include <vector>

namespace sliderlab::report {

// The samples of a series that fall in one pixel column.
struct Column {
  double t_first = 0, t_last = 0;  // times of its first and last sample
  double first = 0, last = 0;      // their values
  double min = 0, max = 0;
  double variation = 0;  // sum of |y_{k+1} - y_k| between the column's own samples
};

// Splits [t0, t1] into `width` equal columns and summarises the samples in each as they
// arrive, so a series of any length costs one Column per pixel (a sample at t1 counts in
// the last column; samples outside [t0, t1] or not finite, as a diverged run's last, are
// skipped, as are columns without samples). t increasing, width > 0, t1 > t0.
class ColumnBuilder {
 public:
  ColumnBuilder(double t0, double t1, int width);
  void add(double t, double y);
  const std::vector<Column>& columns() const { return columns_; }

 private:
  double t0_, t1_, scale_;
  long width_;
  long current_ = -1;  // column of the latest sample
  std::vector<Column> columns_;
};

// The same for a whole series at once; t and y of one length.
std::vector<Column> decimate(std::span<const double> t, std::span<const double> y, double t0,
                             double t1, int width);

// A column drawn as a band: taller than `pixel` (a y distance), and its samples travel more than
// `pixel` (a y distance) beyond the shortest path from first to last through min and max (they
// chatter) or an extreme inside it lies more than `pixel` outside the line from first to last.
bool is_band(const Column& column, double pixel);

struct LinePoint {
  double t = 0, y = 0;
};
struct BandRow {
  double t = 0, low = 0, high = 0;
};

// What to draw: polylines and filled bands, each a maximal run of neighbouring columns of
// its kind. At most 2 points per column in all.
struct Envelope {
  std::vector<std::vector<LinePoint>> lines;
  std::vector<std::vector<BandRow>> bands;
  size_t points() const;
};

Envelope envelope(const std::vector<Column>& columns, double pixel);

}  // namespace sliderlab::report
