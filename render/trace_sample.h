// Reading a trace between its rows: every column interpolated linearly in time.
#pragma once

#include "report/trace.h"

namespace sliderlab::render {

// The trace's state at time t (s), interpolated between the two rows around t; before the
// first row it is the first row, after the last row the last. The trace must have rows.
report::TraceRow sample_at(const report::Trace& trace, double t);

}  // namespace sliderlab::render
