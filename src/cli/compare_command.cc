#include "cli/compare_command.h"

#include <iostream>

#include "cli/cli_listener.h"
#include "cli/command_line.h"
#include "cli/exit_codes.h"
#include "cli/runs.h"
#include "scenario/cases.h"

namespace sliderlab::cli {
namespace po = boost::program_options;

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

}  // namespace

int compare_main(const std::vector<std::string>& args) {
  std::optional<ParsedRuns> parsed = parse_runs(kCompare, compare_options(), args);
  if (!parsed) return kExitOk;
  app::CompareRequest request;
  static_cast<app::RunsRequest&>(request) = parsed->options.request;
  if (parsed->values.count("cases"))
    request.cases = split_list(parsed->values["cases"].as<std::string>());
  const bool quiet = parsed->options.quiet;
  CliListener listener(quiet, true);
  const app::RunsResult result = app::compare(request, listener);
  if (!quiet) std::cout << "\n" << result.markdown;
  print_render(result.render);
  return exit_code(result);
}

}  // namespace sliderlab::cli
