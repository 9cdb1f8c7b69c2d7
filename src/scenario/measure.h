// A scenario simulated and measured: the one way every command, sweep point, claim and
// front end runs a scenario.
//
//   Scenario → [build, simulate] → rows → metrics on the signal the loop tracks
//                                       → a benchmark's quantities (benchmark.kind set)
//                                       → the caller's sink (trace writer, plot), or none
//
// No row is kept: memory does not grow with the run's length.
#pragma once

#include <optional>

#include "report/metrics.h"
#include "report/trace.h"
#include "scenario/scenario.h"
#include "sim/benchmark_quantities.h"

namespace sliderlab::scenario {

struct Measurement {
  report::Metrics metrics;  // with its divergence
  // the literature's quantities, when the scenario's benchmark.kind is set
  std::optional<sim::BenchmarkQuantities> benchmark = {};
};

// Throws util::Interrupted when interrupted (the sink then holds a partial run).
Measurement measure(const Scenario& scenario, sim::TraceSink* rows = nullptr);

// The signal the scenario's loop tracks: position in position mode, else velocity.
sim::TrackedSignal tracked_signal(const Scenario& scenario);

}  // namespace sliderlab::scenario
