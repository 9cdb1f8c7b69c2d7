// The best points of a finished sweep by one metric, lowest first:
//
//   sweep.csv table + METRIC → rows with a value that did not diverge, sorted by the
//   metric (ties in point order) → the first few, with their key values
//
// Lowest first suits every metric the CSV holds (errors, times, overshoot, effort).
#pragma once

#include <cstddef>
#include <string>

#include "sweep/sweep_table.h"

namespace sliderlab::sweep {

// Throws SweepInputError naming --rank unless metric is one of the CSV's number metrics.
void check_rank_metric(const std::string& metric);

// "best 3 of 1600 points by iae (lowest first) ..." and a line per point.
std::string ranking(const Table& table, const std::string& metric, std::size_t top = 10);

}  // namespace sliderlab::sweep
