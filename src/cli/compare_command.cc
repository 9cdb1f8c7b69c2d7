#include "cli/compare_command.h"

#include <iostream>

#include "cli/command_line.h"
#include "cli/exit_codes.h"
#include "cli/runs.h"
#include "report/plot.h"
#include "scenario/cases.h"

namespace sliderlab::cli {
namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace {

const RunsCommand kCompare{
    .name = "compare",
    .folder_suffix = "-compare",
    .writes =
        "Runs the scenario once per case into OUT/<case>/ and writes OUT/comparison.csv "
        "and OUT/comparison.md.",
};

std::string joined(const std::vector<std::string>& names, const std::string& separator) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : separator) + name;
  return text;
}

std::string known_case_names() {
  std::vector<std::string> names;
  for (const scenario::Case& c : scenario::known_cases()) names.push_back(c.name);
  return joined(names, ", ");
}

po::options_description compare_options() {
  po::options_description options = runs_options(kCompare);
  const std::string cases = "comma-separated cases (default " +
                            joined(scenario::default_case_names(), ",") +
                            "); known: " + known_case_names();
  options.add_options()("cases", po::value<std::string>(), cases.c_str());
  return options;
}

// the cases named by --cases, each checked before any is loaded
std::vector<const scenario::Case*> chosen_cases(const po::variables_map& values) {
  const std::vector<std::string> names = values.count("cases")
                                             ? split_list(values["cases"].as<std::string>())
                                             : scenario::default_case_names();
  std::vector<const scenario::Case*> cases;
  for (const std::string& name : names) {
    cases.push_back(scenario::find_case(name));
    if (!cases.back())
      throw UsageError("command line: --cases: unknown case '" + name + "' (" + known_case_names() +
                       ")");
  }
  return cases;
}

void plot_comparison(const std::vector<Run>& runs, const fs::path& out) {
  if (!report::plotting_available()) return;
  std::vector<report::PlotCase> plots;
  plots.reserve(runs.size());
  for (const Run& run : runs)
    plots.push_back(
        {run.name, out / run.name / "trace.csv", run.scenario.observer_enabled, &run.result.trace});
  const scenario::Scenario& first = runs.front().scenario;
  report::plot_cases(plots, first.name, tracked_signal(first), out / "comparison.png");
}

}  // namespace

int compare_main(const std::vector<std::string>& args) {
  std::optional<ParsedRuns> parsed = parse_runs(kCompare, compare_options(), args);
  if (!parsed) return kExitOk;
  RunsOptions& options = parsed->options;
  std::vector<Run> runs;
  for (const scenario::Case* c : chosen_cases(parsed->values))
    runs.push_back(
        {c->name,
         scenario::load(options.scenario, scenario::with_case(load_options(options), *c)),
         {},
         {}});
  const fs::path out = prepare_output(kCompare, options, runs);
  simulate_all(runs);
  std::vector<std::vector<std::string>> labels;
  for (const Run& run : runs) {
    write_run(run, out / run.name, options.plot);
    if (!options.quiet) print_summary(run, out / run.name);
    labels.push_back({run.name});
  }
  const std::string markdown = write_table(out, "comparison", {"case"}, labels, runs);
  if (options.plot) plot_comparison(runs, out);
  if (!options.quiet) std::cout << "\n" << markdown;
  render_runs(runs, options);
  return exit_code(runs);
}

}  // namespace sliderlab::cli
