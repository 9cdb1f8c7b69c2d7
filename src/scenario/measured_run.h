// One simulated run measured as it ticks, its rows streamed to the caller's sinks:
//
//   build() → Simulation → rows → MetricsAccumulator (planned: rows, final reference)
//                               → the caller's sink (trace writer, plot columns), or none
//
// Nothing grows with the run's length but the tail's error samples. A run that stops
// early (diverged) did not follow the plan, whose tail and final reference were those of
// the full run: it is simulated once more, metrics only, planned with the rows and the
// final reference it really gave (runs are deterministic), so its metrics keep their
// definitions. The caller's sink sees the rows once.
#pragma once

#include <functional>

#include "report/metrics.h"
#include "report/trace.h"
#include "sim/simulation.h"

namespace sliderlab::scenario {

// Builds the same setup on every call.
using SetupBuilder = std::function<sim::SimulationSetup()>;

// The metrics of the run, with its divergence (metrics.diverged, metrics.divergence);
// also, when given, each row to `rows` as it is made. reference_delay: the plant's Td, s.
// Throws util::Interrupted when interrupted (the sinks then hold a partial run).
report::Metrics simulate_measured(const SetupBuilder& build, sim::TrackedSignal tracked,
                                  double reference_delay, sim::TraceSink* rows = nullptr);

// The tracking metrics of a run held in memory, with its divergence.
report::Metrics metrics_of(const sim::RunResult& run, sim::TrackedSignal tracked,
                           double reference_delay);

}  // namespace sliderlab::scenario
