#include "cli/sweep_command.h"

#include <cstdio>
#include <iostream>

#include "cli/command_line.h"
#include "cli/exit_codes.h"
#include "cli/output_folder.h"
#include "cli/runs.h"

namespace sliderlab::cli {
namespace po = boost::program_options;

namespace {

const RunsCommand kSweep{
    .name = "sweep",
    .folder_suffix = "-sweep",
    .synopsis = " --grid KEY=V1,V2,...",
    .writes =
        "Runs the scenario at every point of a grid of key values and writes the metrics "
        "of each point to OUT/sweep.csv and OUT/sweep.md.",
    .shows_runs = false,
};

// one axis of a sweep: a scenario key and the values it takes
struct GridAxis {
  std::string key;
  std::vector<std::string> values;
};

po::options_description sweep_options() {
  po::options_description options = runs_options(kSweep);
  options.add_options()("grid", po::value<std::vector<std::string>>(),
                        "KEY=V1,V2,...: a scenario key and its values; repeat for more axes "
                        "(every combination runs)")(
      "traces", po::bool_switch(), "keep every point's trace and metrics in OUT/point_NNN/");
  return options;
}

std::vector<GridAxis> grid_axes(const po::variables_map& values) {
  if (!values.count("grid")) throw UsageError("command line: --grid: at least one axis is needed");
  std::vector<GridAxis> grid;
  for (const std::string& axis : values["grid"].as<std::vector<std::string>>()) {
    const size_t equals = axis.find('=');
    if (equals == std::string::npos || equals == 0 || equals + 1 == axis.size())
      throw UsageError("command line: --grid: '" + axis + "' is not KEY=V1,V2,...");
    grid.push_back({axis.substr(0, equals), split_list(axis.substr(equals + 1))});
  }
  return grid;
}

// every combination of the grid's values, the first axis slowest
std::vector<std::vector<std::string>> grid_points(const std::vector<GridAxis>& grid) {
  std::vector<std::vector<std::string>> points = {{}};
  for (const GridAxis& axis : grid) {
    std::vector<std::vector<std::string>> next;
    for (const auto& point : points)
      for (const std::string& value : axis.values) {
        next.push_back(point);
        next.back().push_back(value);
      }
    points = std::move(next);
  }
  return points;
}

std::string point_name(size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "point_%03zu", index);
  return name;
}

}  // namespace

int sweep_main(const std::vector<std::string>& args) {
  std::optional<ParsedRuns> parsed = parse_runs(kSweep, sweep_options(), args);
  if (!parsed) return kExitOk;
  RunsOptions& options = parsed->options;
  const std::vector<GridAxis> grid = grid_axes(parsed->values);
  const bool traces = parsed->values["traces"].as<bool>();
  const std::vector<std::vector<std::string>> points = grid_points(grid);
  scenario::LoadOptions load = load_options(options);
  load.overrides_source = "command line: --grid";
  std::vector<Run> runs;
  std::vector<std::string> columns;
  for (const GridAxis& axis : grid) columns.push_back(axis.key);
  for (size_t i = 0; i < points.size(); ++i) {
    load.overrides.clear();
    for (size_t a = 0; a < grid.size(); ++a) load.overrides.emplace_back(columns[a], points[i][a]);
    runs.push_back({point_name(i), scenario::load(options.scenario, load), {}, {}});
  }
  OutputFolder folder(prepare_output(kSweep, options, runs));
  const std::filesystem::path& out = folder.path();
  simulate_all(runs);
  folder.open();
  if (traces)
    for (const Run& run : runs) write_run(run, out / run.name, false);
  const std::string markdown = write_table(out, "sweep", columns, points, runs);
  folder.commit();
  if (!options.quiet) std::cout << markdown;
  return exit_code(runs);
}

}  // namespace sliderlab::cli
