#include "cli/run_command.h"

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
  RunsOptions& options = parsed->options;
  std::vector<Run> runs = {{"", scenario::load(options.scenario, load_options(options)), {}, {}}};
  const std::filesystem::path out = prepare_output(kRun, options, runs);
  write_run(runs.front(), out, {.plot = options.plot, .trace_every = options.trace_every});
  if (!options.quiet) print_summary(runs.front(), out);
  render_runs(runs, options);
  return exit_code(runs);
}

}  // namespace sliderlab::cli
