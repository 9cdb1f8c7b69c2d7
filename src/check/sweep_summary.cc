#include "check/sweep_summary.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace sliderlab::check {

namespace {

struct LineShape {
  bool rises = false, falls = false;
  int turns = 0;
};

// one line's points in order, a missing value above every value: do they rise, fall, and
// how often do they turn
LineShape shape_of(const std::vector<double>& line) {
  LineShape shape;
  int last = 0;  // the sign of the last step that moved
  for (size_t i = 1; i < line.size(); ++i) {
    const auto rank = [](double x) {
      return std::isnan(x) ? std::numeric_limits<double>::infinity() : x;
    };
    const double v = rank(line[i]), previous = rank(line[i - 1]);
    if (v != previous) {
      const int sign = v > previous ? 1 : -1;
      (sign > 0 ? shape.rises : shape.falls) = true;
      if (last != 0 && sign != last) ++shape.turns;
      last = sign;
    }
  }
  return shape;
}

}  // namespace

const std::vector<std::string>& sweep_stat_names() {
  static const std::vector<std::string> names = {
      "min", "max", "mean", "count", "increasing", "decreasing", "reversals", "monotone"};
  return names;
}

std::map<std::string, double> sweep_stats(const std::vector<std::size_t>& axis_lengths,
                                          const std::vector<double>& values) {
  std::size_t points = axis_lengths.empty() ? 0 : 1;
  for (const std::size_t n : axis_lengths) points *= n;
  if (points == 0 || values.size() != points)
    throw std::invalid_argument("sweep: " + std::to_string(values.size()) + " values for " +
                                std::to_string(points) + " points");
  double low = std::numeric_limits<double>::infinity(), high = -low, sum = 0;
  double count = 0;
  for (const double v : values)
    if (!std::isnan(v)) {
      low = std::min(low, v), high = std::max(high, v), sum += v, ++count;
    }
  bool rises = false, falls = false;
  int turns = 0;
  // the stride of axis a: the product of the lengths of the axes after it
  for (std::size_t a = 0; a < axis_lengths.size(); ++a) {
    std::size_t stride = 1;
    for (std::size_t b = a + 1; b < axis_lengths.size(); ++b) stride *= axis_lengths[b];
    for (std::size_t start = 0; start < points; ++start) {
      if ((start / stride) % axis_lengths[a] != 0) continue;  // not the first of its line
      std::vector<double> line;
      for (std::size_t i = 0; i < axis_lengths[a]; ++i) line.push_back(values[start + i * stride]);
      const LineShape shape = shape_of(line);
      rises = rises || shape.rises, falls = falls || shape.falls, turns += shape.turns;
    }
  }
  return {{"min", count > 0 ? low : NAN},
          {"max", count > 0 ? high : NAN},
          {"mean", count > 0 ? sum / count : NAN},
          {"count", count},
          {"increasing", falls ? 0.0 : 1.0},
          {"decreasing", rises ? 0.0 : 1.0},
          {"reversals", static_cast<double>(turns)},
          {"monotone", turns == 0 ? 1.0 : 0.0}};
}

}  // namespace sliderlab::check
