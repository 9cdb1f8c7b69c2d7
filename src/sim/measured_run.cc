#include "sim/measured_run.h"

#include <stdexcept>

namespace sliderlab::sim {

report::Metrics simulate_measured(const SetupBuilder& build, report::TrackedSignal tracked,
                                  double reference_delay, report::TraceSink* rows) {
  Simulation simulation(build());
  const report::MetricsPlan plan{tracked, reference_delay, simulation.ticks_total(),
                                 simulation.final_reference(tracked)};
  report::MetricsAccumulator accumulator(plan);
  report::TraceSinks sinks({&accumulator, rows});
  const RunEnd end = std::move(simulation).run(sinks);
  std::optional<report::Metrics> metrics = accumulator.finish();
  if (!metrics) {
    // stopped early: measure the same run again against the rows it really gave
    report::MetricsAccumulator again(accumulator.actual_plan());
    Simulation(build()).run(again);
    metrics = again.finish();
    if (!metrics)
      throw std::logic_error("simulation: a repeated run gave other rows than the first");
  }
  metrics->diverged = end.diverged;
  metrics->divergence = end.divergence;
  return *metrics;
}

}  // namespace sliderlab::sim
