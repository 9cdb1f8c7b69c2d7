#include "cli/sweep_command.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include "cli/command_line.h"
#include "cli/exit_codes.h"
#include "cli/output_folder.h"
#include "cli/runs.h"
#include "scenario/unused.h"
#include "sim/benchmark_quantities.h"
#include "sweep/grid.h"
#include "sweep/manifest.h"
#include "sweep/point_measure.h"
#include "sweep/point_runner.h"
#include "sweep/rank.h"
#include "sweep/resume.h"
#include "sweep/row_writer.h"
#include "sweep/shard.h"
#include "sweep/sweep_error.h"
#include "sweep/sweep_outputs.h"
#include "sweep/sweep_table.h"
#include "util/atomic_file.h"
#include "util/interrupt.h"
#include "util/progress.h"

namespace sliderlab::cli {
namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace {

const RunsCommand kSweep{
    .name = "sweep",
    .folder_suffix = "-sweep",
    .synopsis = " --grid KEY=V1,V2,...|KEY=START:STOP:N|KEY=log:START:STOP:N [--grid ...]",
    .writes =
        "Runs the scenario at every point of a grid of key values, on all cores, and writes one\n"
        "row per point to OUT/sweep.csv (point, the grid keys, every metric, diverged, then a\n"
        "benchmark's quantities as benchmark_* columns when benchmark.kind is set; in point\n"
        "order, the same bytes for any --jobs), OUT/sweep.md, OUT/sweep.png (a heat map for two\n"
        "axes, a line for one) and OUT/sweep.json (what --resume and `sliderlab merge` check).\n"
        "Rows are appended to OUT/sweep.csv.partial as points finish; it becomes sweep.csv at\n"
        "the end. Several --grid axes form every combination (the first axis slowest).\n"
        "A sweep that finishes exits 0, also when points diverged (the summary counts them).",
    .shows_runs = false,
    .exit_codes =
        "0 every point ran (diverged ones too), 2 bad input, 130/143 stopped by "
        "SIGINT/SIGTERM (finished rows kept for --resume)",
};

po::options_description sweep_options() {
  po::options_description options = runs_options(kSweep);
  const std::string limit = "run a grid of more than " + std::to_string(sweep::kPointLimit) +
                            " points (refused without it)";
  options.add_options()(
      "grid", po::value<std::vector<std::string>>(),
      "KEY=V1,V2,... (the values), KEY=START:STOP:N (N values, linear, both ends included) or "
      "KEY=log:START:STOP:N (log-spaced); repeat for more axes")(
      "zip", po::bool_switch(), "pair the axes' values (equal lengths) instead of combining them")(
      "jobs,j", po::value<unsigned>(), "points run at once (default: every core)")(
      "traces", po::bool_switch(),
      "keep every point's trace and metrics in OUT/point_NNN/, written as it finishes")(
      "resume", po::bool_switch(),
      "continue the sweep in OUT from its sweep.csv.partial, redoing only missing rows (the "
      "command must match OUT/sweep.json; a folder without one starts afresh); without "
      "--resume a sweep starts afresh")(
      "shard", po::value<std::string>(),
      "I/N: run only the points with index % N == I (I from 0); join shards with `sliderlab "
      "merge`")("rank", po::value<std::string>(),
                "METRIC: print the 10 best points by METRIC, lowest first (e.g. iae, "
                "settling_time_2pct)")("force", po::bool_switch(), limit.c_str())(
      "no-plot", po::bool_switch(), "skip the gnuplot figure");
  return options;
}

// a range axis even --force does not make (its values are held while the sweep runs)
constexpr size_t kMaxAxisValues = 10'000'000;
// threads a sweep starts at most
constexpr unsigned kMaxJobs = 1024;

struct SweepPlan {
  sweep::Grid grid;
  sweep::Shard shard;
  std::string rank = {};  // empty: no ranking
  unsigned jobs = 1;
  bool traces = false;
  bool resume = false;
  bool plot = true;
};

SweepPlan plan_of(const po::variables_map& values) {
  if (!values.count("grid")) throw UsageError("command line: --grid: at least one axis is needed");
  const bool force = values["force"].as<bool>();
  std::vector<sweep::Axis> axes;
  for (const std::string& word : values["grid"].as<std::vector<std::string>>())
    axes.push_back(sweep::parse_axis(word, force ? kMaxAxisValues : sweep::kPointLimit));
  SweepPlan plan{sweep::Grid(std::move(axes), values["zip"].as<bool>()), {}};
  plan.grid.check_limit(sweep::kPointLimit, force);
  if (values.count("shard")) plan.shard = sweep::parse_shard(values["shard"].as<std::string>());
  if (values.count("rank")) {
    plan.rank = values["rank"].as<std::string>();
    sweep::check_rank_metric(plan.rank);
  }
  plan.jobs = values.count("jobs") ? values["jobs"].as<unsigned>()
                                   : std::max(1u, std::thread::hardware_concurrency());
  if (plan.jobs == 0 || plan.jobs > kMaxJobs)
    throw UsageError("command line: --jobs: from 1 to " + std::to_string(kMaxJobs));
  plan.traces = values["traces"].as<bool>();
  plan.resume = values["resume"].as<bool>();
  plan.plot = !values["no-plot"].as<bool>();
  return plan;
}

std::string join_words(const std::vector<std::string>& words) {
  std::string text;
  for (const std::string& word : words) text += (text.empty() ? "" : ", ") + word;
  return text;
}

std::string point_name(size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "point_%03zu", index);
  return name;
}

// a point whose trace is kept: run through the run writer into its own folder
report::Metrics traced_point(const scenario::Scenario& s, const fs::path& dir,
                             std::vector<std::string>& benchmark_cells) {
  Run run{"", s, {}, {}};
  write_run(run, dir, false);
  benchmark_cells =
      run.benchmark ? sim::benchmark_cells(*run.benchmark) : std::vector<std::string>{};
  return run.metrics;
}

// the scenario at one point: the grid's values set over the command line's keys
scenario::Scenario point_scenario(const RunsOptions& options, const sweep::Grid& grid,
                                  size_t point) {
  scenario::LoadOptions load = load_options(options);
  load.overrides_source = "command line: --grid";
  const std::vector<std::string> keys = grid.keys();
  const std::vector<std::string> values = grid.point(point);
  for (size_t a = 0; a < keys.size(); ++a) load.overrides.emplace_back(keys[a], values[a]);
  return scenario::load(options.scenario, load);
}

// Every axis value loaded and built on its own, so a bad value is reported before any
// output rather than at the point that first uses it.
void check_axes(const RunsOptions& options, const sweep::Grid& grid) {
  for (const sweep::Axis& axis : grid.axes()) {
    // the benchmark's kind names the CSV's columns, the same for every point
    if (axis.key == "benchmark.kind")
      throw UsageError(
          "command line: --grid: benchmark.kind names the sweep's columns and "
          "cannot be swept (sweep one kind per run)");
    for (const std::string& value : axis.values) {
      scenario::LoadOptions load = load_options(options);
      load.overrides_source = "command line: --grid";
      load.overrides.emplace_back(axis.key, value);
      scenario::build_simulation(scenario::load(options.scenario, load));
    }
  }
}

// The resolved keys without comment lines: those name files by the path they were given
// (relative or absolute), which differs between shards started from other folders.
std::string keys_only(const std::string& resolved_ini) {
  std::string keys;
  for (const std::string& line : split_list(resolved_ini, '\n'))
    if (!line.empty() && line.front() != '#') keys += line + "\n";
  return keys;
}

sweep::Manifest manifest_of(const RunsOptions& options, const SweepPlan& plan,
                            const scenario::Scenario& base) {
  std::ifstream in(options.scenario, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  return {.version = sweep::build_version(),
          .scenario_name = base.name,
          .scenario_hash = sweep::content_hash(bytes),
          .resolved_ini = keys_only(base.resolved_ini),
          .axes = plan.grid.axes(),
          .zip = plan.grid.zipped(),
          .total = plan.grid.size(),
          .shard = plan.shard};
}

// Rows already in OUT/sweep.csv.partial, or nullopt when OUT/sweep.csv is complete. Without
// --resume (or with nothing there to resume) OUT starts afresh with its manifest.
std::optional<size_t> prepare_folder(const fs::path& out, const SweepPlan& plan,
                                     const sweep::Manifest& manifest, const std::string& header) {
  if (plan.resume && fs::exists(out / "sweep.json")) {
    const std::string difference =
        sweep::first_difference(sweep::read_manifest(out / "sweep.json"), manifest, true);
    if (!difference.empty())
      throw UsageError("command line: --resume: " + (out / "sweep.json").string() +
                       ": the sweep there differs from this command in its " + difference);
    if (fs::exists(out / "sweep.csv")) return std::nullopt;
    return sweep::recover_partial(out / "sweep.csv.partial", header,
                                  [&](size_t row) { return plan.shard.point_of_row(row); });
  }
  // a sweep keeps its finished rows when it fails (to resume), so the folder is not rolled
  // back like a run's; it must still be new, empty or one sliderlab wrote
  check_output_folder(out);
  // the old manifest goes first: a kill before the new one is written leaves a folder that
  // --resume starts afresh, never an old sweep.csv that a new manifest would call complete
  fs::create_directories(out);
  util::write_file_atomically(out / kOutputMarker, "written by sliderlab\n");
  for (const char* name : {"sweep.json", "sweep.csv", "sweep.csv.partial", "sweep.md", "sweep.png"})
    fs::remove_all(out / name);
  util::write_file_atomically(out / "sweep.json", sweep::manifest_json(manifest));
  return 0;
}

void print_summary(const sweep::SweepSummary& summary, const sweep::Manifest& manifest,
                   const fs::path& out) {
  // a small table is worth reading on the screen; a big one is in the files
  if (summary.points <= 24) {
    std::ifstream md(out / "sweep.md", std::ios::binary);
    std::cout << md.rdbuf() << "\n";
  }
  std::cout << "sweep " << manifest.scenario_name << ": " << summary.points << " points";
  if (manifest.shard.count > 1)
    std::cout << " (shard " << manifest.shard.text() << " of " << manifest.total << ")";
  std::cout << ", " << summary.diverged << " diverged -> " << (out / "sweep.csv").string() << "\n";
}

}  // namespace

int sweep_main(const std::vector<std::string>& args) {
  std::optional<ParsedRuns> parsed = parse_runs(kSweep, sweep_options(), args);
  if (!parsed) return kExitOk;
  const RunsOptions& options = parsed->options;
  try {
    const SweepPlan plan = plan_of(parsed->values);
    const scenario::Scenario base = scenario::load(options.scenario, load_options(options));
    check_axes(options, plan.grid);
    const std::vector<std::string> benchmark = sim::benchmark_columns(base.benchmark.kind);
    if (plan.rank.starts_with("benchmark_") &&
        std::find(benchmark.begin(), benchmark.end(), plan.rank) == benchmark.end())
      throw UsageError("command line: --rank: no column '" + plan.rank +
                       "': the scenario's benchmark.kind = " +
                       std::string(util::enum_name(base.benchmark.kind)) + " has " +
                       (benchmark.empty() ? std::string("none") : join_words(benchmark)));
    const size_t rows = plan.shard.row_count(plan.grid.size());
    if (rows > 0)
      for (const scenario::UnusedKey& u :
           scenario::unused_keys(point_scenario(options, plan.grid, plan.shard.index)))
        std::cerr << scenario::warning_line(u) << "\n";
    const fs::path out =
        options.out_given ? options.out : default_output_folder(base.name, "-sweep");
    const sweep::Manifest manifest = manifest_of(options, plan, base);
    // a benchmark's quantities (benchmark.kind) are columns after the metrics
    const std::string header = sweep::header_line(plan.grid.keys(), benchmark);
    const std::optional<size_t> done = prepare_folder(out, plan, manifest, header);
    if (done) {
      sweep::RowWriter writer(out / "sweep.csv.partial", header);
      util::Progress progress("sweep", rows, "points", {.quiet = options.quiet}, *done);
      const auto evaluate = [&](size_t row) {
        const size_t point = plan.shard.point_of_row(row);
        const scenario::Scenario s = point_scenario(options, plan.grid, point);
        std::vector<std::string> cells;
        const report::Metrics metrics = plan.traces
                                            ? traced_point(s, out / point_name(point), cells)
                                            : sweep::measure_point(s, cells);
        return sweep::PointOutcome{sweep::row_line(point, plan.grid.point(point), metrics, cells),
                                   metrics.diverged};
      };
      size_t written = *done;
      const auto deliver = [&](size_t, sweep::PointOutcome&& outcome) {
        writer.append(outcome.row);
        ++written;
        progress.advance(1, outcome.diverged ? 1 : 0);
      };
      try {
        sweep::run_rows(*done, rows, {.jobs = plan.jobs, .heartbeat = [&] { progress.update(); }},
                        evaluate, deliver);
      } catch (const util::Interrupted&) {
        // say how to go on before the guarded entry reports the stop
        progress.finish();
        std::cerr << "sliderlab sweep: " << written << " of " << rows << " rows kept in "
                  << (out / "sweep.csv.partial").string()
                  << "; the same command with --resume continues\n";
        throw;
      }
      progress.finish();
      writer.finish(out / "sweep.csv");
    }
    const sweep::SweepSummary summary =
        sweep::write_sweep_outputs(out, manifest, plan.plot, plan.rank);
    if (!options.quiet) print_summary(summary, manifest, out);
    std::cout << summary.ranking;
    return kExitOk;
  } catch (const sweep::SweepInputError& e) {
    throw UsageError(e.what());
  }
}

}  // namespace sliderlab::cli
