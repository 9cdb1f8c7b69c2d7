#include "report/curve_csv.h"

#include "util/atomic_file.h"
#include "util/decimal.h"

namespace sliderlab::report {
namespace {

// one "a,b" row per point, under the given header row
template <class Point>
std::string two_columns(const char* header, const std::vector<Point>& points, double Point::*first,
                        double Point::*second) {
  std::string text = header;
  for (const Point& p : points) {
    util::append_shortest_decimal(text, p.*first);
    text += ',';
    util::append_shortest_decimal(text, p.*second);
    text += '\n';
  }
  return text;
}

}  // namespace

std::string curve_csv(const std::vector<friction::CurvePoint>& curve) {
  return two_columns("v,F\n", curve, &friction::CurvePoint::v, &friction::CurvePoint::force);
}

std::string hysteresis_csv(const std::vector<friction::HysteresisPoint>& loop) {
  return two_columns("x,F\n", loop, &friction::HysteresisPoint::x,
                     &friction::HysteresisPoint::force);
}

void write_curve_csv(const std::filesystem::path& path,
                     const std::vector<friction::CurvePoint>& curve) {
  util::write_file_atomically(path, curve_csv(curve));
}

void write_hysteresis_csv(const std::filesystem::path& path,
                          const std::vector<friction::HysteresisPoint>& loop) {
  util::write_file_atomically(path, hysteresis_csv(loop));
}

}  // namespace sliderlab::report
