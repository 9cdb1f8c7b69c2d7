// One sweep point, reduced to its metrics as it runs:
//
//   Scenario → [build, simulate] → rows → metrics on the signal the loop tracks
//
// With a benchmark set its quantities are measured from the same rows. No row is kept, so a sweep
// holds no trace at all, whatever the number of points
// (--traces writes each point's trace through the run writer instead).
#pragma once

#include <string>
#include <vector>

#include "report/metrics.h"
#include "scenario/scenario.h"

namespace sliderlab::sweep {

report::Metrics measure_point(const scenario::Scenario& scenario);

// The same, with the cells of the scenario's benchmark (sim/benchmark_quantities.h:
// benchmark_cells; none without benchmark.kind) measured from the same rows.
report::Metrics measure_point(const scenario::Scenario& scenario,
                              std::vector<std::string>& benchmark_cells);

}  // namespace sliderlab::sweep
