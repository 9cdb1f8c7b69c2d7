// Ticks per second of scenario 4.1 (20 s at 1 kHz) by route: the whole trace kept in
// memory and measured after (Simulation::run() + measure), measured as it ticks with
// nothing kept (simulate_measured, the metrics-only route of a sweep), and that plus
// the plot's pixel columns and trace.csv streamed to disk (what `sliderlab run` does).
// Report medians (--benchmark_repetitions=5) and the ratios of items_per_second.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "report/plot.h"
#include "scenario/measured_run.h"
#include "scenario/scenario.h"

namespace {

namespace fs = std::filesystem;
using sliderlab::sim::TrackedSignal;

constexpr int kTicks = 20000;

const sliderlab::scenario::Scenario& scenario41() {
  static const auto s =
      sliderlab::scenario::load(SLIDERLAB_SOURCE_DIR "/scenarios/thesis/4_1_step.ini");
  return s;
}

void InMemoryThenMeasured(benchmark::State& state) {
  const auto& s = scenario41();
  for (auto _ : state) {
    const auto run = sliderlab::sim::Simulation(sliderlab::scenario::build_simulation(s)).run();
    benchmark::DoNotOptimize(
        sliderlab::scenario::metrics_of(run, TrackedSignal::position, s.delay).iae);
  }
  state.SetItemsProcessed(state.iterations() * kTicks);
}
BENCHMARK(InMemoryThenMeasured)->Unit(benchmark::kMillisecond);

void MeasuredOnly(benchmark::State& state) {
  const auto& s = scenario41();
  const sliderlab::scenario::SetupBuilder build = [&s] {
    return sliderlab::scenario::build_simulation(s);
  };
  for (auto _ : state)
    benchmark::DoNotOptimize(
        sliderlab::scenario::simulate_measured(build, TrackedSignal::position, s.delay).iae);
  state.SetItemsProcessed(state.iterations() * kTicks);
}
BENCHMARK(MeasuredOnly)->Unit(benchmark::kMillisecond);

void MeasuredPlottedAndWritten(benchmark::State& state) {
  const auto& s = scenario41();
  const sliderlab::scenario::SetupBuilder build = [&s] {
    return sliderlab::scenario::build_simulation(s);
  };
  const fs::path csv = fs::temp_directory_path() /
                       ("sliderlab_measured_bench_" + std::to_string(::getpid()) + ".csv");
  for (auto _ : state) {
    sliderlab::report::TraceWriter writer(csv);
    sliderlab::report::PlotRecorder plot("", true, TrackedSignal::position,
                                         sliderlab::report::PlotAxis::of_run(kTicks, s.dt));
    sliderlab::sim::TraceSinks rows({&writer, &plot});
    benchmark::DoNotOptimize(
        sliderlab::scenario::simulate_measured(build, TrackedSignal::position, s.delay, &rows).iae);
    writer.commit();
  }
  fs::remove(csv);
  state.SetItemsProcessed(state.iterations() * kTicks);
}
BENCHMARK(MeasuredPlottedAndWritten)->Unit(benchmark::kMillisecond);

}  // namespace
