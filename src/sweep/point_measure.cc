#include "sweep/point_measure.h"

#include "sim/measured_run.h"

namespace sliderlab::sweep {

report::Metrics measure_point(const scenario::Scenario& s) {
  return sim::simulate_measured(
      [&s] { return scenario::build_simulation(s); },
      s.position_mode() ? report::TrackedSignal::position : report::TrackedSignal::velocity,
      s.delay);
}

}  // namespace sliderlab::sweep
