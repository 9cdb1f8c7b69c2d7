// The points of a sweep: axes parsed from --grid words, combined into numbered points.
//
//   "KEY=V1,V2,..."          the values as written
//   "KEY=START:STOP:N"       N values evenly spaced from START to STOP (both included)
//   "KEY=log:START:STOP:N"   N values evenly spaced in log10 from START to STOP (> 0)
//     → Axis (key, value texts) ... → Grid: the product (first axis slowest, point i's
//       last axis fastest) or, zipped, the i-th value of every axis
//     → point(i): the key values of point i, 0 <= i < size()
//
// Computed values are rounded to 12 significant digits, so a value reads the way a person
// would write it (0.3, not 0.30000000000000004) and the CSV shows exactly what ran.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace sliderlab::sweep {

struct Axis {
  std::string key;                  // "observer.k"
  std::vector<std::string> values;  // as handed to the scenario
};

// The default largest grid a sweep runs without --force.
inline constexpr std::size_t kPointLimit = 100000;

// Where a grid's words were written, for its errors: the command line's --grid (the
// default, whose limits --force lifts) or a file's section.
struct GridSource {
  std::string where = "command line: --grid";  // an error reads "WHERE: 'WORD': why"
  std::string over_limit_hint = " (add --force to run more)";
  static GridSource in_file(std::string where) { return {std::move(where), ""}; }
};

// Throws SweepInputError naming the source and the word: no '=', an empty key or value,
// a range with N < 1 or N = 1 and START != STOP, a non-number, a log range with a bound
// <= 0, or a range of more than max_values values (refused before they are made).
Axis parse_axis(const std::string& word, std::size_t max_values = kPointLimit,
                const GridSource& source = {});

class Grid {
 public:
  // Throws SweepInputError naming the source for no axes, a key given twice or, zipped,
  // axes of unequal length.
  Grid(std::vector<Axis> axes, bool zip, const GridSource& source = {});

  const std::vector<Axis>& axes() const { return axes_; }
  bool zipped() const { return zip_; }
  std::size_t size() const { return size_; }
  std::vector<std::string> keys() const;
  // the key values of point index, one per axis
  std::vector<std::string> point(std::size_t index) const;
  // Throws SweepInputError naming the command line's --grid unless size() <= limit or
  // force.
  void check_limit(std::size_t limit, bool force) const;

 private:
  std::vector<Axis> axes_;
  bool zip_;
  std::size_t size_;  // saturates at SIZE_MAX for an absurd product
};

}  // namespace sliderlab::sweep
