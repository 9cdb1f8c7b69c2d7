#include "scenario/measured_run.h"

#include <stdexcept>

namespace sliderlab::scenario {

report::Metrics simulate_measured(const SetupBuilder& build, sim::TrackedSignal tracked,
                                  double reference_delay, sim::TraceSink* rows) {
  sim::Simulation simulation(build());
  const report::MetricsPlan plan{tracked, reference_delay, simulation.ticks_total(),
                                 simulation.final_reference(tracked)};
  report::MetricsAccumulator accumulator(plan);
  sim::TraceSinks sinks({&accumulator, rows});
  const sim::RunEnd end = std::move(simulation).run(sinks);
  std::optional<report::Metrics> metrics = accumulator.finish();
  if (!metrics) {
    // stopped early: measure the same run again against the rows it really gave
    report::MetricsAccumulator again(accumulator.actual_plan());
    sim::Simulation(build()).run(again);
    metrics = again.finish();
    if (!metrics)
      throw std::logic_error("simulation: a repeated run gave other rows than the first");
  }
  metrics->diverged = end.diverged;
  metrics->divergence = end.divergence;
  return *metrics;
}

report::Metrics metrics_of(const sim::RunResult& run, sim::TrackedSignal tracked,
                           double reference_delay) {
  const auto& rows = run.trace.rows;
  if (run.breakaway.size() != rows.size())
    throw std::invalid_argument("metrics_of: one break-away force per row");
  report::MetricsPlan plan{tracked, reference_delay, static_cast<long>(rows.size())};
  if (!rows.empty())
    plan.final_reference =
        tracked == sim::TrackedSignal::position ? rows.back().r_p : rows.back().r_v;
  report::MetricsAccumulator accumulator(plan);
  for (std::size_t k = 0; k < rows.size(); ++k) accumulator.add(rows[k], run.breakaway[k]);
  report::Metrics m = *accumulator.finish();
  m.diverged = run.diverged;
  m.divergence = run.divergence;
  return m;
}

}  // namespace sliderlab::scenario
