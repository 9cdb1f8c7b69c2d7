// One sweep point, reduced to its metrics:
//
//   Scenario → [build, simulate] → RunResult → metrics on the signal the loop tracks
//     → keep(result, metrics) when traces are kept → the trace is dropped on return
//
// So a sweep holds one trace per worker thread, whatever the number of points.
#pragma once

#include <functional>

#include "report/metrics.h"
#include "scenario/scenario.h"
#include "sim/simulation.h"

namespace sliderlab::sweep {

using KeepRun = std::function<void(const sim::RunResult&, const report::Metrics&)>;

// keep, when set, sees the run before its trace is dropped (to write it to disk).
report::Metrics measure_point(const scenario::Scenario& scenario, const KeepRun& keep = {});

}  // namespace sliderlab::sweep
