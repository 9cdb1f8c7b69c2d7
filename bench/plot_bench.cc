// The plot of a run: building its gnuplot script (decimation to the pixel columns
// included) and the whole png with gnuplot, for scenario 4.1 (20 s at 1 kHz) and the same
// run lasting 300 s. Report the medians (--benchmark_repetitions=5).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "report/plot.h"
#include "scenario/scenario.h"
#include "sim/simulation.h"

namespace {

namespace fs = std::filesystem;
using sliderlab::sim::TrackedSignal;

const sliderlab::sim::Trace& trace_of(double duration) {
  static std::map<double, sliderlab::sim::Trace> traces;
  auto it = traces.find(duration);
  if (it == traces.end()) {
    sliderlab::scenario::LoadOptions options;
    options.command_line = {"--scenario.duration=" + std::to_string(duration)};
    const auto s = sliderlab::scenario::load(
        std::string(SLIDERLAB_SOURCE_DIR) + "/scenarios/thesis/4_1_step.ini", options);
    it = traces
             .emplace(
                 duration,
                 sliderlab::sim::Simulation(sliderlab::scenario::build_simulation(s)).run().trace)
             .first;
  }
  return it->second;
}

void PlotScript(benchmark::State& state) {
  const auto& trace = trace_of(static_cast<double>(state.range(0)));
  const std::vector<sliderlab::report::PlotCase> cases = {{"", "", true, &trace}};
  for (auto _ : state)
    benchmark::DoNotOptimize(
        sliderlab::report::plot_script(cases, {&trace}, "4_1_step", TrackedSignal::position));
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(trace.rows.size()));
}
BENCHMARK(PlotScript)->Arg(20)->Arg(300)->Unit(benchmark::kMillisecond);

void PlotPng(benchmark::State& state) {
  if (!sliderlab::report::plotting_available()) {
    state.SkipWithError("gnuplot not on PATH");
    return;
  }
  const auto& trace = trace_of(static_cast<double>(state.range(0)));
  const std::vector<sliderlab::report::PlotCase> cases = {{"", "", true, &trace}};
  const fs::path png =
      fs::temp_directory_path() / ("sliderlab_plot_bench_" + std::to_string(::getpid()) + ".png");
  for (auto _ : state)
    sliderlab::report::plot_cases(cases, "4_1_step", TrackedSignal::position, png);
  fs::remove(png);
}
BENCHMARK(PlotPng)->Arg(20)->Arg(300)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
