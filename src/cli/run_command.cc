#include "cli/run_command.h"

#include "cli/cli_listener.h"
#include "cli/exit_codes.h"
#include "cli/runs.h"

namespace sliderlab::cli {
namespace {

const RunsCommand kRun{
    .name = "run",
    .writes =
        "Runs the scenario headless; writes OUT/trace.csv, OUT/metrics.json, "
        "OUT/scenario.ini (every key as used) and OUT/plot.png.",
};

}  // namespace

int run_main(const std::vector<std::string>& args) {
  std::optional<ParsedRuns> parsed = parse_runs(kRun, runs_options(kRun), args);
  if (!parsed) return kExitOk;
  CliListener listener(parsed->options.quiet);
  const app::RunsResult result = app::run(parsed->options.request, listener);
  print_render(result.render);
  if (!parsed->options.quiet) print_summary(result.runs.front());
  return exit_code(result);
}

}  // namespace sliderlab::cli
