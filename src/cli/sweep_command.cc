#include "cli/sweep_command.h"

#include <iostream>

#include "app/sweep.h"
#include "cli/cli_listener.h"
#include "cli/command_line.h"
#include "cli/exit_codes.h"
#include "cli/runs.h"
#include "report/folder_layout.h"
#include "sweep/grid.h"

namespace sliderlab::cli {
namespace po = boost::program_options;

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

void print_summary(const app::SweepResult& result) {
  const sweep::SweepSummary& summary = result.summary;
  const sweep::Manifest& manifest = result.manifest;
  if (!summary.small_table.empty()) std::cout << summary.small_table << "\n";
  std::cout << "sweep " << manifest.scenario_name << ": " << summary.points << " points";
  if (manifest.shard.count > 1)
    std::cout << " (shard " << manifest.shard.text() << " of " << manifest.total << ")";
  std::cout << ", " << summary.diverged << " diverged -> "
            << (result.out / report::layout::kSweepTable).string() << "\n";
}

}  // namespace

int sweep_main(const std::vector<std::string>& args) {
  std::optional<ParsedRuns> parsed = parse_runs(kSweep, sweep_options(), args);
  if (!parsed) return kExitOk;
  const app::RunsRequest& runs = parsed->options.request;
  const po::variables_map& values = parsed->values;
  app::SweepRequest request{.scenario = runs.scenario, .keys = runs.keys, .out = runs.out};
  if (values.count("grid")) request.grid = values["grid"].as<std::vector<std::string>>();
  request.zip = values["zip"].as<bool>();
  request.force = values["force"].as<bool>();
  if (values.count("jobs")) request.jobs = values["jobs"].as<unsigned>();
  request.traces = values["traces"].as<bool>();
  request.resume = values["resume"].as<bool>();
  if (values.count("shard")) request.shard = values["shard"].as<std::string>();
  if (values.count("rank")) request.rank = values["rank"].as<std::string>();
  request.plot = !values["no-plot"].as<bool>();
  CliListener listener(parsed->options.quiet);
  const app::SweepResult result = app::sweep(request, listener);
  if (!parsed->options.quiet) print_summary(result);
  std::cout << result.summary.ranking;
  return kExitOk;
}

}  // namespace sliderlab::cli
