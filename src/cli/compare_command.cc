#include "cli/compare_command.h"

#include <algorithm>
#include <iostream>

#include "cli/command_line.h"
#include "cli/exit_codes.h"
#include "cli/output_folder.h"
#include "cli/runs.h"
#include "report/plot.h"
#include "scenario/cases.h"
#include "util/progress.h"

namespace sliderlab::cli {
namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace {

const RunsCommand kCompare{
    .name = "compare",
    .folder_suffix = "-compare",
    .writes =
        "Runs the scenario once per case (the file's [case NAME] sections in file order) "
        "into OUT/<case>/ and writes OUT/comparison.csv and OUT/comparison.md.",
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
  const std::string cases =
      "comma-separated cases: the file's [case NAME] sections, all by "
      "default; a file without any has " +
      known_case_names() + " (default " + joined(scenario::default_case_names(), ",") + ")";
  options.add_options()("cases", po::value<std::string>(), cases.c_str());
  return options;
}

// the cases named by --cases among the file's, each checked before any is loaded
std::vector<const scenario::Case*> chosen_cases(const po::variables_map& values,
                                                const scenario::CaseSet& set) {
  const std::vector<std::string> names =
      values.count("cases") ? split_list(values["cases"].as<std::string>()) : set.defaults;
  std::vector<const scenario::Case*> cases;
  for (const std::string& name : names) {
    cases.push_back(set.find(name));
    if (!cases.back())
      throw UsageError("command line: --cases: unknown case '" +
                       (name.size() > 40 ? name.substr(0, 40) + "...(" +
                                               std::to_string(name.size()) + " characters)"
                                         : name) +
                       "' (" + set.names() + ")");
    if (std::find(cases.begin(), cases.end() - 1, cases.back()) != cases.end() - 1)
      throw UsageError("command line: --cases: '" + name + "' is given twice");
  }
  return cases;
}

// the overlaid figure, from each run's columns recorded as it ran
void plot_comparison(const std::vector<Run>& runs,
                     const std::vector<report::PlotRecorder>& overlays, const fs::path& out) {
  if (overlays.empty()) return;
  std::vector<const report::PlotRecorder*> cases;
  cases.reserve(overlays.size());
  for (const report::PlotRecorder& overlay : overlays) cases.push_back(&overlay);
  report::plot_recorded(cases, runs.front().scenario.name, out / "comparison.png");
}

}  // namespace

int compare_main(const std::vector<std::string>& args) {
  std::vector<ComparedCase> measured;
  return compare_cases(args, measured);
}

int compare_cases(const std::vector<std::string>& args, std::vector<ComparedCase>& measured) {
  std::optional<ParsedRuns> parsed = parse_runs(kCompare, compare_options(), args);
  if (!parsed) return kExitOk;
  RunsOptions& options = parsed->options;
  std::vector<Run> runs;
  const scenario::CaseSet set = scenario::cases_of(options.scenario);
  for (const scenario::Case* c : chosen_cases(parsed->values, set))
    runs.push_back(
        {c->name,
         scenario::load(options.scenario, scenario::with_case(load_options(options), *c)),
         {},
         {}});
  OutputFolder folder(prepare_output(kCompare, options, runs));
  const fs::path& out = folder.path();
  // each run keeps only its columns for the overlaid figure, on the span of them all
  std::vector<report::PlotRecorder> overlays;
  if (options.plot && report::plotting_available())
    for (const Run& run : runs)
      overlays.emplace_back(run.name, run.scenario.observer_enabled, tracked_signal(run.scenario),
                            plot_axis(runs));
  folder.open();
  util::Progress progress("compare", runs.size(), "cases", {.quiet = options.quiet});
  std::vector<std::vector<std::string>> labels;
  for (size_t i = 0; i < runs.size(); ++i) {
    Run& run = runs[i];
    write_run(run, out / run.name,
              {.plot = options.plot,
               .trace_every = options.trace_every,
               .overlay = overlays.empty() ? nullptr : &overlays[i]});
    if (!options.quiet) print_summary(run, out / run.name);
    labels.push_back({run.name});
    progress.advance(1, run.metrics.diverged ? 1 : 0);
  }
  progress.finish();
  const std::string markdown = write_table(out, "comparison", {"case"}, labels, runs);
  plot_comparison(runs, overlays, out);
  if (!options.quiet) std::cout << "\n" << markdown;
  render_runs(runs, options);
  folder.commit();
  for (const Run& run : runs) measured.push_back({run.name, run.metrics});
  return exit_code(runs);
}

}  // namespace sliderlab::cli
