// One scenario run into its folder, the step run, compare, sweep --traces and check --out
// share:
//
//   Scenario → [simulate, each row streamed as it ticks] → DIR/trace.csv (every
//     trace_every-th row), the plot's pixel columns, a benchmark's quantities → Run
//   → DIR/metrics.json, scenario.ini (every key as used), plot.png (report/folder_layout.h)
//
// No run is held in memory: memory does not grow with a run's length. Files appear only
// complete; an interrupted run leaves no trace.csv.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "report/metrics.h"
#include "report/plot.h"
#include "scenario/scenario.h"
#include "sim/benchmark_quantities.h"

namespace sliderlab::app {

struct Run {
  std::string name;  // "" for a single run, else the case or grid point
  scenario::Scenario scenario;
  std::filesystem::path dir = {};  // where write_run put its files ("" before, or unwritten)
  report::Metrics metrics = {};    // with its divergence
  // the literature's quantities, measured when benchmark.kind is set
  std::optional<sim::BenchmarkQuantities> benchmark = {};
};

struct RunOutputs {
  bool plot = true;                         // DIR/plot.png (with gnuplot on PATH)
  long trace_every = 1;                     // trace.csv keeps every N-th row (and the last)
  report::PlotRecorder* overlay = nullptr;  // also records the run's rows (compare's figure)
};

// Simulates the run and measures it (run.metrics, run.benchmark, run.dir = dir) while
// streaming DIR/trace.csv; then DIR/metrics.json, scenario.ini and, with plot, plot.png.
void write_run(Run& run, const std::filesystem::path& dir, const RunOutputs& outputs = {});

// Simulates and measures only (run.metrics, run.benchmark), writing nothing.
void measure_run(Run& run);

// Builds every run's loops, so bad input is reported before any output, and returns one
// warning line per given key that no run reads. Throws scenario::ScenarioError.
std::vector<std::string> check_runs(const std::vector<Run>& runs);

// The span the figure of these runs shows: from 0 to the latest planned last row.
report::PlotAxis plot_axis(const std::vector<Run>& runs);

// OUT/STEM.csv and OUT/STEM.md: one row per run, labelled by labels[i] under the label
// columns, titled by the first run's scenario. Returns the Markdown table.
std::string write_table(const std::filesystem::path& out, const std::string& stem,
                        const std::vector<std::string>& label_columns,
                        const std::vector<std::vector<std::string>>& labels,
                        const std::vector<Run>& runs);

// True when any run diverged.
bool any_diverged(const std::vector<Run>& runs);

}  // namespace sliderlab::app
