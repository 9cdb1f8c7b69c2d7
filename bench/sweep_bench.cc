// A Fig. 4.12 sweep point (load the scenario with the point's k and mu, simulate, reduce
// to metrics, drop the trace) against the bare loop of WholeLoopScenario41 (loop_bench):
// the sweep's cost over the physics, as a ratio that holds on a loaded machine too; and
// the pool's points per second over a slice of the grid with 1 and 2 threads.
#include <benchmark/benchmark.h>

#include "scenario/measure.h"
#include "scenario/scenario.h"
#include "sim/simulation.h"
#include "sweep/grid.h"
#include "sweep/point_runner.h"
#include "sweep/sweep_table.h"

namespace {

using namespace sliderlab;

const char* const kScenario = SLIDERLAB_SOURCE_DIR "/scenarios/thesis/4_1_step.ini";

// the thesis' k x mu grid at 40 x 40
const sweep::Grid& fig_4_12() {
  static const sweep::Grid grid(
      {sweep::parse_axis("observer.k=1:20:40"), sweep::parse_axis("observer.mu=1:2:40")}, false);
  return grid;
}

sweep::PointOutcome sweep_point(size_t point) {
  scenario::LoadOptions load;
  const std::vector<std::string> values = fig_4_12().point(point);
  for (size_t a = 0; a < values.size(); ++a)
    load.overrides.emplace_back(fig_4_12().keys()[a], values[a]);
  const report::Metrics metrics = scenario::measure(scenario::load(kScenario, load)).metrics;
  return {sweep::row_line(point, values, metrics), metrics.diverged};
}

void WholeLoopScenario41(benchmark::State& state) {
  const auto s = scenario::load(kScenario);
  for (auto _ : state) {
    const auto result = sim::Simulation(scenario::build_simulation(s)).run();
    benchmark::DoNotOptimize(result.trace.rows.back().p);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(WholeLoopScenario41)->Unit(benchmark::kMillisecond);

void SweepPoint(benchmark::State& state) {
  size_t point = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(sweep_point(point).row.size());
    point = (point + 37) % fig_4_12().size();  // across the grid, not one corner
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(SweepPoint)->Unit(benchmark::kMillisecond);

// 40 points of the grid (a row of k at one mu, spread over the grid) on N threads
void SweepPool(benchmark::State& state) {
  const auto jobs = static_cast<size_t>(state.range(0));
  for (auto _ : state) {
    size_t rows = 0;
    sweep::run_rows(
        0, 40, {.jobs = jobs}, [](size_t row) { return sweep_point(row * 40); },
        [&](size_t, sweep::PointOutcome&&) { ++rows; });
    benchmark::DoNotOptimize(rows);
  }
  state.SetItemsProcessed(state.iterations() * 40);
}
BENCHMARK(SweepPool)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
