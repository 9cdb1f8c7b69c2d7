// The best points of a finished sweep by one metric, lowest first:
//
//   rows of sweep.csv, one at a time → those with a value that did not diverge
//   → the `top` lowest kept (ties in point order) → "best N of M points by METRIC" and
//   a line per point with its key values
//
// Only the best rows are held, however long the sweep. Lowest first suits every metric the
// CSV holds (errors, times, overshoot, effort).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace sliderlab::sweep {

// Throws SweepInputError naming --rank unless metric is one of the CSV's number metrics.
void check_rank_metric(const std::string& metric);

class Ranking {
 public:
  // header: the CSV's columns; throws SweepInputError for a metric check_rank_metric refuses
  Ranking(std::vector<std::string> header, std::string metric, std::size_t top = 10);
  void add(const std::vector<std::string>& cells);
  std::string text() const;

 private:
  struct Entry {
    double value;
    std::string line;  // "point 12: observer.k=5 observer.mu=1.2  iae = 2.5"
  };
  std::vector<std::string> header_;
  std::string metric_;
  std::size_t top_;
  std::size_t column_;
  std::size_t diverged_;
  std::size_t rows_ = 0;
  std::size_t left_out_ = 0;
  std::vector<Entry> best_;  // sorted, at most top_
};

}  // namespace sliderlab::sweep
