#include "sweep/grid.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <set>

#include "sweep/sweep_error.h"
#include "util/decimal.h"

namespace sliderlab::sweep {
namespace {

[[noreturn]] void bad_word(const GridSource& source, const std::string& word,
                           const std::string& why) {
  throw SweepInputError(source.where + ": '" + word + "': " + why);
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  size_t start = 0;
  while (true) {
    const size_t at = text.find(separator, start);
    parts.push_back(text.substr(start, at - start));
    if (at == std::string::npos) return parts;
    start = at + 1;
  }
}

double number(const GridSource& source, const std::string& word, const std::string& text) {
  char* end = nullptr;
  const double x = text.empty() ? 0 : std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(x))
    bad_word(source, word, "'" + text + "' is not a number");
  return x;
}

// 12 significant digits, then the shortest text that reads back as that double
std::string rounded(double x) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.12g", x);
  return util::shortest_decimal(std::strtod(buffer, nullptr));
}

// START:STOP:N, evenly spaced in x or, for log, in log10 x
std::vector<std::string> range(const GridSource& source, const std::string& word,
                               const std::vector<std::string>& parts, bool log, size_t max_values) {
  const double start = number(source, word, parts[0]);
  const double stop = number(source, word, parts[1]);
  const double n = number(source, word, parts[2]);
  if (n < 1 || n != std::floor(n)) bad_word(source, word, "N must be a whole number >= 1");
  if (n > double(max_values))
    bad_word(
        source, word,
        "N over the limit of " + std::to_string(max_values) + " points" + source.over_limit_hint);
  if (n == 1 && start != stop) bad_word(source, word, "one value needs START = STOP");
  if (log && (start <= 0 || stop <= 0))
    bad_word(source, word, "a log range needs START and STOP > 0");
  const double from = log ? std::log10(start) : start;
  const double to = log ? std::log10(stop) : stop;
  const auto count = static_cast<size_t>(n);
  std::vector<std::string> values;
  for (size_t i = 0; i < count; ++i) {
    const double at = i + 1 == count ? to : from + (to - from) * double(i) / (n - 1);
    const double x = i + 1 == count ? stop : log ? std::pow(10.0, at) : at;
    values.push_back(rounded(i == 0 ? start : x));
  }
  return values;
}

}  // namespace

Axis parse_axis(const std::string& word, size_t max_values, const GridSource& source) {
  const size_t equals = word.find('=');
  if (equals == std::string::npos || equals == 0 || equals + 1 == word.size())
    bad_word(source, word, "not KEY=V1,V2,..., KEY=START:STOP:N or KEY=log:START:STOP:N");
  Axis axis{word.substr(0, equals), {}};
  const std::string spec = word.substr(equals + 1);
  if (spec.find(':') == std::string::npos) {
    axis.values = split(spec, ',');
    for (const std::string& value : axis.values)
      if (value.empty()) bad_word(source, word, "an empty value");
    return axis;
  }
  std::vector<std::string> parts = split(spec, ':');
  const bool log = parts.front() == "log";
  if (log) parts.erase(parts.begin());
  if (parts.size() != 3) bad_word(source, word, "a range is START:STOP:N or log:START:STOP:N");
  axis.values = range(source, word, parts, log, max_values);
  return axis;
}

Grid::Grid(std::vector<Axis> axes, bool zip, const GridSource& source)
    : axes_(std::move(axes)), zip_(zip), size_(1) {
  if (axes_.empty()) throw SweepInputError(source.where + ": at least one axis is needed");
  std::set<std::string> seen;
  for (const Axis& axis : axes_)
    if (!seen.insert(axis.key).second)
      throw SweepInputError(source.where + ": key '" + axis.key + "' given twice");
  if (zip_) {
    for (const Axis& axis : axes_)
      if (axis.values.size() != axes_.front().values.size())
        throw SweepInputError(source.where + ": zipped axes " + axes_.front().key + " (" +
                              std::to_string(axes_.front().values.size()) + " values) and " +
                              axis.key + " (" + std::to_string(axis.values.size()) +
                              " values) differ in length");
    size_ = axes_.front().values.size();
    return;
  }
  constexpr size_t kMax = std::numeric_limits<size_t>::max();
  for (const Axis& axis : axes_)
    size_ = size_ > kMax / axis.values.size() ? kMax : size_ * axis.values.size();
}

std::vector<std::string> Grid::keys() const {
  std::vector<std::string> keys;
  for (const Axis& axis : axes_) keys.push_back(axis.key);
  return keys;
}

std::vector<std::string> Grid::point(size_t index) const {
  std::vector<std::string> values(axes_.size());
  for (size_t a = axes_.size(); a-- > 0;) {
    const std::vector<std::string>& axis = axes_[a].values;
    values[a] = axis[zip_ ? index : index % axis.size()];
    if (!zip_) index /= axis.size();
  }
  return values;
}

void Grid::check_limit(size_t limit, bool force) const {
  if (size_ <= limit || force) return;
  throw SweepInputError("command line: --grid: " +
                        (size_ == std::numeric_limits<size_t>::max() ? std::string("over 10^19")
                                                                     : std::to_string(size_)) +
                        " points, more than the limit of " + std::to_string(limit) +
                        " (add --force to run them)");
}

}  // namespace sliderlab::sweep
