#include "sweep/point_measure.h"

#include <optional>

#include "sim/benchmark_quantities.h"
#include "sim/measured_run.h"

namespace sliderlab::sweep {
namespace {

report::Metrics measured(const scenario::Scenario& s, report::TraceSink* rows) {
  return sim::simulate_measured(
      [&s] { return scenario::build_simulation(s); },
      s.position_mode() ? report::TrackedSignal::position : report::TrackedSignal::velocity,
      s.delay, rows);
}

}  // namespace

report::Metrics measure_point(const scenario::Scenario& s) {
  return measured(s, nullptr);
}

report::Metrics measure_point(const scenario::Scenario& s,
                              std::vector<std::string>& benchmark_cells) {
  if (s.benchmark.kind == sim::BenchmarkKind::none) {
    benchmark_cells.clear();
    return measure_point(s);
  }
  sim::BenchmarkWatch watch(s.benchmark, s.spring_with_anchor(), s.dt);
  report::Metrics metrics = measured(s, &watch);
  benchmark_cells = sim::benchmark_cells(watch.quantities());
  return metrics;
}

}  // namespace sliderlab::sweep
