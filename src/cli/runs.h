// Simulations from a scenario to an output folder: what run, compare and sweep share.
//
//   SCENARIO.ini + --section.key=value + the command's own keys → Scenario per run
//     → [build every loop, check the render options]  (bad input stops here, nothing written)
//     → [simulate, each row streamed as it ticks] → DIR/trace.csv (every --trace-every
//       th row), the metrics and the plot's pixel columns → Run (metrics)
//     → DIR/metrics.json, scenario.ini (every key as used), plot.png
//     → OUT/STEM.csv and OUT/STEM.md (one row per run), a summary, OUT/render (frames, mp4,
//       from the trace.csv files)
// No run is held in memory: memory does not grow with a run's length.
//
// A command describes itself with a RunsCommand and strings these steps together; the
// scenario's choice fields are read here through one small function each.
#pragma once

#include <boost/program_options.hpp>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "render/render.h"  // the options only (GL-free), built with rendering or not
#include "report/metrics.h"
#include "report/plot.h"
#include "scenario/scenario.h"
#include "sim/simulation.h"

namespace sliderlab::cli {

// How a simulating command presents itself (the {} let a command's table omit a field).
struct RunsCommand {
  std::string name;             // "run", "compare", "sweep"
  std::string folder_suffix{};  // the default output folder: out/<scenario.name><suffix>
  std::string synopsis{};       // usage words after [options], e.g. " --grid KEY=V1,V2,..."
  std::string writes;           // --help: what the command runs and writes
  bool shows_runs = true;       // has --render* and --no-plot
  std::string exit_codes = "0 ok, 2 bad input, 3 diverged";  // --help's last line
};

struct RunsOptions {
  std::string scenario;                    // SCENARIO.ini
  std::vector<std::string> scenario_keys;  // --section.key=value
  std::filesystem::path out;               // with out_given; else the command's default
  bool out_given = false;                  // --out, even an empty one (refused)
  bool quiet = false;
  bool plot = true;                      // gnuplot figures (with gnuplot on PATH)
  bool render = false;                   // frames and an mp4 in OUT/render
  long trace_every = 1;                  // trace.csv keeps every N-th row (and the last)
  render::RenderOptions render_options;  // with render; out_dir set by prepare_output
};

// --help, --out, --quiet and, for a command that shows its runs, --render*, --no-plot and
// --trace-every.
// The command adds its own options after these.
boost::program_options::options_description runs_options(const RunsCommand& command);

struct ParsedRuns {
  RunsOptions options;
  boost::program_options::variables_map values;  // for the command's own options
};

// The shared options of args; nullopt once --help is printed. Throws UsageError or
// boost::program_options::error.
std::optional<ParsedRuns> parse_runs(const RunsCommand& command,
                                     const boost::program_options::options_description& options,
                                     const std::vector<std::string>& args);

// Load options carrying the command line's scenario keys; the command adds its overrides.
scenario::LoadOptions load_options(const RunsOptions& options);

struct Run {
  std::string name;  // "" for a single run, else the case or grid point
  scenario::Scenario scenario;
  std::filesystem::path dir;  // where write_run put its files ("" before, or unwritten)
  report::Metrics metrics;    // with its divergence
  // the literature's quantities, measured by write_run when benchmark.kind is set
  std::optional<sim::BenchmarkQuantities> benchmark = {};
};

// Builds every run's loop and checks the render options against the first run's length,
// so bad input is reported before any output; returns the output folder (and points
// the render options into it). Throws ScenarioError or UsageError.
std::filesystem::path prepare_output(const RunsCommand& command, RunsOptions& options,
                                     const std::vector<Run>& runs);

// Simulate and measure only: the run's metrics (with its divergence), writing nothing
// and holding no trace.
report::Metrics simulate_metrics(const scenario::Scenario& s);

// Simulates each run and measures it (simulate_metrics), writing nothing.
void simulate_all(std::vector<Run>& runs);

struct RunOutputs {
  bool plot = true;                         // DIR/plot.png (with gnuplot on PATH)
  long trace_every = 1;                     // trace.csv keeps every N-th row (and the last)
  report::PlotRecorder* overlay = nullptr;  // also records the run's rows (compare's figure)
};

// Simulates the run and measures it (run.metrics, run.dir = dir) while streaming
// DIR/trace.csv; then DIR/metrics.json, scenario.ini and, with plot, plot.png. Files
// appear only complete; an interrupted run leaves no trace.csv.
void write_run(Run& run, const std::filesystem::path& dir, const RunOutputs& outputs);
inline void write_run(Run& run, const std::filesystem::path& dir, bool plot) {
  write_run(run, dir, RunOutputs{.plot = plot});
}

// The span the figure of these runs shows: from 0 to the latest planned last row.
report::PlotAxis plot_axis(const std::vector<Run>& runs);

// A few lines on the run: what it is, its metrics, where it went.
void print_summary(const Run& run, const std::filesystem::path& dir);

// OUT/STEM.csv and OUT/STEM.md: one row per run, labelled by labels[i] under the label
// columns, titled by the first run's scenario. Returns the Markdown table.
std::string write_table(const std::filesystem::path& out, const std::string& stem,
                        const std::vector<std::string>& label_columns,
                        const std::vector<std::vector<std::string>>& labels,
                        const std::vector<Run>& runs);

// The runs as lanes of one video in OUT/render, when --render asked for it, from the
// trace.csv each write_run left.
void render_runs(const std::vector<Run>& runs, const RunsOptions& options);

// 3 when any run diverged, else 0.
int exit_code(const std::vector<Run>& runs);

// The signal the scenario's loop tracks: position in position mode, else velocity.
report::TrackedSignal tracked_signal(const scenario::Scenario& s);

}  // namespace sliderlab::cli
