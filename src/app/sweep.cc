#include "app/sweep.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <thread>

#include "app/input_error.h"
#include "app/output_folder.h"
#include "app/run.h"
#include "report/folder_layout.h"
#include "scenario/build.h"
#include "scenario/load.h"
#include "scenario/measure.h"
#include "scenario/unused.h"
#include "sim/benchmark_quantities.h"
#include "sweep/grid.h"
#include "sweep/merge.h"
#include "sweep/point_runner.h"
#include "sweep/rank.h"
#include "sweep/resume.h"
#include "sweep/row_writer.h"
#include "sweep/shard.h"
#include "sweep/sweep_error.h"
#include "sweep/sweep_table.h"
#include "util/atomic_file.h"
#include "util/interrupt.h"

namespace sliderlab::app {
namespace fs = std::filesystem;
namespace layout = report::layout;

namespace {

// a range axis even force does not make (its values are held while the sweep runs)
constexpr size_t kMaxAxisValues = 10'000'000;
// threads a sweep starts at most
constexpr unsigned kMaxJobs = 1024;

struct SweepPlan {
  sweep::Grid grid;
  sweep::Shard shard = {};
  unsigned jobs = 1;
};

SweepPlan plan_of(const SweepRequest& request) {
  if (request.grid.empty())
    throw InputError("command line: --grid: at least one axis is needed", "grid");
  std::vector<sweep::Axis> axes;
  for (const std::string& word : request.grid)
    axes.push_back(sweep::parse_axis(word, request.force ? kMaxAxisValues : sweep::kPointLimit));
  SweepPlan plan{sweep::Grid(std::move(axes), request.zip)};
  plan.grid.check_limit(sweep::kPointLimit, request.force);
  if (request.shard) plan.shard = sweep::parse_shard(*request.shard);
  if (!request.rank.empty()) sweep::check_rank_metric(request.rank);
  plan.jobs = request.jobs.value_or(std::max(1u, std::thread::hardware_concurrency()));
  if (plan.jobs == 0 || plan.jobs > kMaxJobs)
    throw InputError("command line: --jobs: from 1 to " + std::to_string(kMaxJobs), "jobs");
  return plan;
}

std::string join_words(const std::vector<std::string>& words) {
  std::string text;
  for (const std::string& word : words) text += (text.empty() ? "" : ", ") + word;
  return text;
}

scenario::LoadOptions grid_load(const SweepRequest& request) {
  scenario::LoadOptions load;
  load.command_line = request.keys;
  load.overrides_source = "command line: --grid";
  return load;
}

// the scenario at one point: the grid's values set over the request's keys
scenario::Scenario point_scenario(const SweepRequest& request, const sweep::Grid& grid,
                                  size_t point) {
  scenario::LoadOptions load = grid_load(request);
  const std::vector<std::string> keys = grid.keys();
  const std::vector<std::string> values = grid.point(point);
  for (size_t a = 0; a < keys.size(); ++a) load.overrides.emplace_back(keys[a], values[a]);
  return scenario::load(request.scenario, load);
}

// Every axis value loaded and built on its own, so a bad value is reported before any
// output rather than at the point that first uses it.
void check_axes(const SweepRequest& request, const sweep::Grid& grid) {
  for (const sweep::Axis& axis : grid.axes()) {
    // the benchmark's kind names the CSV's columns, the same for every point
    if (axis.key == "benchmark.kind")
      throw InputError(
          "command line: --grid: benchmark.kind names the sweep's columns and "
          "cannot be swept (sweep one kind per run)",
          "grid");
    for (const std::string& value : axis.values) {
      scenario::LoadOptions load = grid_load(request);
      load.overrides.emplace_back(axis.key, value);
      scenario::build_simulation(scenario::load(request.scenario, load));
    }
  }
}

// The resolved keys without comment lines: those name files by the path they were given
// (relative or absolute), which differs between shards started from other folders.
std::string keys_only(const std::string& resolved_ini) {
  std::string keys;
  std::istringstream lines(resolved_ini);
  for (std::string line; std::getline(lines, line);)
    if (!line.empty() && line.front() != '#') keys += line + "\n";
  return keys;
}

sweep::Manifest manifest_of(const SweepRequest& request, const SweepPlan& plan,
                            const scenario::Scenario& base) {
  std::ifstream in(request.scenario, std::ios::binary);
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
// resume (or with nothing there to resume) OUT starts afresh with its manifest.
std::optional<size_t> prepare_folder(const fs::path& out, const SweepRequest& request,
                                     const SweepPlan& plan, const sweep::Manifest& manifest,
                                     const std::string& header) {
  if (request.resume && fs::exists(out / layout::kSweepManifest)) {
    const std::string difference =
        sweep::first_difference(sweep::read_manifest(out / layout::kSweepManifest), manifest, true);
    if (!difference.empty())
      throw InputError("command line: --resume: " + (out / layout::kSweepManifest).string() +
                           ": the sweep there differs from this command in its " + difference,
                       "resume");
    if (fs::exists(out / layout::kSweepTable)) return std::nullopt;
    return sweep::recover_partial(out / layout::kSweepPartial, header,
                                  [&](size_t row) { return plan.shard.point_of_row(row); });
  }
  // a sweep keeps its finished rows when it fails (to resume), so the folder is not rolled
  // back like a run's; it must still be new, empty or one sliderlab wrote
  check_output_folder(out);
  // the old manifest goes first: a kill before the new one is written leaves a folder that
  // resume starts afresh, never an old sweep.csv that a new manifest would call complete
  fs::create_directories(out);
  util::write_file_atomically(out / kOutputMarker, "written by sliderlab\n");
  for (const char* name : layout::kSweepFiles) fs::remove_all(out / name);
  util::write_file_atomically(out / layout::kSweepManifest, sweep::manifest_json(manifest));
  return 0;
}

// one point's row: measured alone, or run into its folder when its trace is kept
sweep::PointOutcome point_row(const SweepRequest& request, const SweepPlan& plan,
                              const fs::path& out, size_t point) {
  Run run{"", point_scenario(request, plan.grid, point)};
  if (request.traces)
    write_run(run, out / layout::point_folder(point), {.plot = false});
  else
    measure_run(run);
  const std::vector<std::string> cells =
      run.benchmark ? sim::benchmark_cells(*run.benchmark) : std::vector<std::string>{};
  return {sweep::row_line(point, plan.grid.point(point), run.metrics, cells), run.metrics.diverged};
}

SweepResult run_sweep(const SweepRequest& request, Listener& listener) {
  const SweepPlan plan = plan_of(request);
  scenario::LoadOptions load;
  load.command_line = request.keys;
  const scenario::Scenario base = scenario::load(request.scenario, load);
  check_axes(request, plan.grid);
  const std::vector<std::string> benchmark = sim::benchmark_columns(base.benchmark.kind);
  if (request.rank.starts_with("benchmark_") &&
      std::find(benchmark.begin(), benchmark.end(), request.rank) == benchmark.end())
    throw InputError("command line: --rank: no column '" + request.rank +
                         "': the scenario's benchmark.kind = " +
                         std::string(util::enum_name(base.benchmark.kind)) + " has " +
                         (benchmark.empty() ? std::string("none") : join_words(benchmark)),
                     "rank");
  const size_t rows = plan.shard.row_count(plan.grid.size());
  if (rows > 0)
    for (const scenario::UnusedKey& u :
         scenario::unused_keys(point_scenario(request, plan.grid, plan.shard.index)))
      listener.warning(scenario::warning_line(u));
  SweepResult result{request.out ? *request.out : default_output_folder(base.name, "-sweep"),
                     manifest_of(request, plan, base),
                     {}};
  const fs::path& out = result.out;
  // a benchmark's quantities (benchmark.kind) are columns after the metrics
  const std::string header = sweep::header_line(plan.grid.keys(), benchmark);
  const std::optional<size_t> done = prepare_folder(out, request, plan, result.manifest, header);
  if (done) {
    sweep::RowWriter writer(out / layout::kSweepPartial, header);
    listener.started("sweep", rows, "points", *done);
    size_t written = *done;
    const auto evaluate = [&](size_t row) {
      return point_row(request, plan, out, plan.shard.point_of_row(row));
    };
    const auto deliver = [&](size_t, sweep::PointOutcome&& outcome) {
      writer.append(outcome.row);
      ++written;
      listener.advanced(1, outcome.diverged ? 1 : 0);
    };
    try {
      sweep::run_rows(*done, rows, {.jobs = plan.jobs, .heartbeat = [&] { listener.waiting(); }},
                      evaluate, deliver);
    } catch (const util::Interrupted&) {
      listener.finished();
      listener.warning("sliderlab sweep: " + std::to_string(written) + " of " +
                       std::to_string(rows) + " rows kept in " +
                       (out / layout::kSweepPartial).string() +
                       "; the same command with --resume continues");
      throw;
    }
    listener.finished();
    writer.finish(out / layout::kSweepTable);
  }
  result.summary = sweep::write_sweep_outputs(out, result.manifest, request.plot, request.rank);
  return result;
}

}  // namespace

SweepResult sweep(const SweepRequest& request, Listener& listener) {
  try {
    return run_sweep(request, listener);
  } catch (const sweep::SweepInputError& e) {
    throw InputError(e.what());
  }
}

SweepResult merge(const MergeRequest& request) {
  try {
    if (!request.rank.empty()) sweep::check_rank_metric(request.rank);
    // the merged folder is one sliderlab may write (new, empty or its own), left as it was
    // when the merge fails
    OutputFolder folder(request.out);
    folder.open();
    SweepResult result{request.out, sweep::merge_shards(request.shards, request.out), {}};
    result.summary =
        sweep::write_sweep_outputs(request.out, result.manifest, request.plot, request.rank);
    folder.commit();
    return result;
  } catch (const sweep::SweepInputError& e) {
    throw InputError(e.what());
  }
}

}  // namespace sliderlab::app
