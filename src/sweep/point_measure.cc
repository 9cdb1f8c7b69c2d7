#include "sweep/point_measure.h"

namespace sliderlab::sweep {

report::Metrics measure_point(const scenario::Scenario& s, const KeepRun& keep) {
  const sim::RunResult result = sim::Simulation(scenario::build_simulation(s)).run();
  const report::Metrics metrics = sim::measure(
      result, s.position_mode() ? report::TrackedSignal::position : report::TrackedSignal::velocity,
      s.delay);
  if (keep) keep(result, metrics);
  return metrics;
}

}  // namespace sliderlab::sweep
