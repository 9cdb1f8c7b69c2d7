#include "cli/run_command.h"

#include "cli/exit_codes.h"
#include "cli/output_folder.h"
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
  OutputFolder folder(prepare_output(kRun, options, runs));
  const std::filesystem::path& out = folder.path();
  folder.open();
  write_run(runs.front(), out, {.plot = options.plot, .trace_every = options.trace_every});
  render_runs(runs, options);
  folder.commit();
  if (!options.quiet) print_summary(runs.front(), out);
  return exit_code(runs);
}

}  // namespace sliderlab::cli
