// A metric over a sweep's points, as the scalars a claim reads (SWEEP.METRIC.STAT):
//
//   the grid's axis lengths + the metric at each point (grid order, first axis slowest)
//     → min, max, mean, count: over the points with a value
//     → reversals: how often the metric turns (rises then falls, or falls then rises)
//       along the grid's lines, every line of every axis, summed
//     → increasing / decreasing: 1 when along every line it never falls / never rises
//     → monotone: 1 when no line turns (each line rising or falling on its own)
//
// A point without a value (NaN: no settling time for a run that never settles) is left
// out of min, max, mean and count, and ranks above every value in the order statistics:
// a settling time that never comes is longer than any. Ties neither rise nor fall. So
// "the settling time is not monotone in k and mu" reads
// `k_mu.settling_time_2pct.reversals > 0`, with the number of turns as its margin.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace sliderlab::check {

// min, max, mean, count, increasing, decreasing, reversals, monotone
const std::vector<std::string>& sweep_stat_names();

// Throws std::invalid_argument when values does not hold one value per grid point.
std::map<std::string, double> sweep_stats(const std::vector<std::size_t>& axis_lengths,
                                          const std::vector<double>& values);

}  // namespace sliderlab::check
