#include "scenario/measure.h"

#include "scenario/build.h"
#include "scenario/measured_run.h"

namespace sliderlab::scenario {

Measurement measure(const Scenario& s, sim::TraceSink* rows) {
  const auto build = [&s] { return build_simulation(s); };
  Measurement measured;
  if (s.benchmark.kind == sim::BenchmarkKind::none) {
    measured.metrics = simulate_measured(build, tracked_signal(s), s.delay, rows);
    return measured;
  }
  sim::BenchmarkWatch watch(s.benchmark, s.spring_with_anchor(), s.dt);
  sim::TraceSinks sinks({rows, &watch});
  measured.metrics = simulate_measured(build, tracked_signal(s), s.delay, &sinks);
  measured.benchmark = watch.quantities();
  return measured;
}

sim::TrackedSignal tracked_signal(const Scenario& s) {
  return s.position_mode() ? sim::TrackedSignal::position : sim::TrackedSignal::velocity;
}

}  // namespace sliderlab::scenario
