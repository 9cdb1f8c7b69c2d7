// A claim's expression over case metrics, evaluated (muparser), with its margin.
//
//   "compensated.iae <= 0.5 * uncompensated.iae" + each case's metrics
//     → [names checked against the cases and the metric set] → holds?, margin
//
// Names are CASE.METRIC: a case of the scenario and a metric of the CSV columns of the
// metric table (report/metric_table.h: iae, steady_state_error, settled, diverged, ...);
// IMPORT.CASE.METRIC: a case of the scenario file an `[import IMPORT]` section names, run
// with that file's keys; SWEEP.METRIC.STAT: a statistic of a metric over the points of a
// `[sweep SWEEP]` section (sweep_summary.h: min, max, mean, count, increasing,
// decreasing, reversals, monotone). Flags read 1 or 0; a metric with no value (no settling
// time for a run that never settles) reads NaN, so a comparison with it does not hold. muparser's
// operators apply: < <= > >= == !=
// && || + - * / ^, abs(), min(), max(), and `!` for not.
//
// The margin says by how much a claim holds (> 0) or fails (< 0), in the units of its
// two sides: for `a < b` and `a <= b` it is b - a, for `a > b` and `a >= b` it is a - b.
// Any other expression (a flag, a conjunction) has none.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "report/metrics.h"

namespace sliderlab::check {

// The metric names a claim may use, in sweep-row order.
const std::vector<std::string>& claim_metrics();

// The value of one metric of a run as a claim reads it.
double metric_value(const report::Metrics& metrics, const std::string& metric);

// Every metric of a run by name.
std::map<std::string, double> metric_values(const report::Metrics& metrics);

// The CASE.METRIC names an expression uses, in first-use order. Throws std::invalid_argument
// with muparser's message for an expression that does not parse.
std::vector<std::string> claim_names(const std::string& expression);

// What a scenario's claims may name: the first word of each name.
struct ClaimScope {
  std::vector<std::string> cases;
  std::map<std::string, std::vector<std::string>> imports;  // import → its file's cases
  std::vector<std::string> sweeps;
};

// The first name that is not a known case, import, sweep, metric or statistic: "unknown
// case 'x' in 'x.iae'"; nullopt when every name is known.
std::optional<std::string> unknown_name(const std::vector<std::string>& names,
                                        const ClaimScope& scope);
inline std::optional<std::string> unknown_name(const std::vector<std::string>& names,
                                               const std::vector<std::string>& cases) {
  return unknown_name(names, ClaimScope{cases, {}, {}});
}

struct ClaimValue {
  bool holds = false;
  std::optional<double> margin;  // see above; none for flags, conjunctions, NaN sides
};

// values: every name's value ("compensated.iae", "step.uncompensated.iae",
// "k_mu.iae.max"). Throws std::invalid_argument for an expression that does not parse or
// names something without a value.
ClaimValue evaluate_claim(const std::string& expression,
                          const std::map<std::string, double>& values);
// cases: each case's metric values (metric_values), named CASE.METRIC.
ClaimValue evaluate_claim(const std::string& expression,
                          const std::map<std::string, std::map<std::string, double>>& cases);

}  // namespace sliderlab::check
