// The command-line side of run and compare (app/runs.h does the work):
//
//   SCENARIO.ini + --section.key=value + the command's own options → app::RunsRequest
//     → app::run / app::compare → the summary, the table, the exit code
//
// A command describes itself with a RunsCommand; its --help comes from it.
#pragma once

#include <boost/program_options.hpp>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/runs.h"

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
  app::RunsRequest request;  // the scenario, its keys, --out, the outputs, --render*
  bool quiet = false;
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

// A few lines on the run: what it is, its metrics, where it went (run.dir).
void print_summary(const app::Run& run);

// What run and compare print after their runs: the renderer's line and warnings.
void print_render(const app::RenderOutcome& render);

// 3 when any run diverged, else 0.
int exit_code(const app::RunsResult& result);

}  // namespace sliderlab::cli
