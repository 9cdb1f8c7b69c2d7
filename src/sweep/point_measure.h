// One sweep point, reduced to its metrics as it runs:
//
//   Scenario → [build, simulate] → rows → metrics on the signal the loop tracks
//
// No row is kept, so a sweep holds no trace at all, whatever the number of points
// (--traces writes each point's trace through the run writer instead).
#pragma once

#include "report/metrics.h"
#include "scenario/scenario.h"

namespace sliderlab::sweep {

report::Metrics measure_point(const scenario::Scenario& scenario);

}  // namespace sliderlab::sweep
