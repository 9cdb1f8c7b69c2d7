#include "cli/check_command.h"

#include <iostream>

#include "check/check.h"
#include "check/check_table.h"
#include "cli/command_line.h"
#include "cli/exit_codes.h"
#include "cli/output_folder.h"
#include "cli/runs.h"
#include "util/atomic_file.h"
#include "util/progress.h"
#include "util/work_limits.h"

namespace sliderlab::cli {
namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace {

po::options_description check_options() {
  po::options_description d("check options");
  d.add_options()("help,h", "this help")("json", po::value<std::string>(),
                                         "FILE: also write the result as JSON")(
      "markdown", po::bool_switch(),
      "print the README's table (thesis, command, what you see, verdict) instead")(
      "out,o", po::value<std::string>(),
      "DIR: keep each case's trace.csv, metrics.json, scenario.ini in DIR/<scenario>/<case>")(
      "cases", po::value<std::string>(),
      "comma-separated cases of each file to run (all by default); claims naming another "
      "case are skipped")("quiet,q", po::bool_switch(), "print nothing but errors")(
      "force", po::bool_switch(), "allow 100 times the usual ticks and delay slots");
  return d;
}

void print_usage(const po::options_description& options) {
  std::cout << "usage: sliderlab check SCENARIO.ini...|DIR [options] [--section.key=value ...]\n\n"
               "Runs each scenario's cases ([case NAME] sections, else no_friction,\n"
               "uncompensated, compensated) and evaluates its [claim NAME] sections; prints\n"
               "claim, thesis reference, expected and observed verdict and the margin (b - a\n"
               "for a < b or a <= b, a - b for a > b or a >= b; none for a flag). A folder\n"
               "stands for its *.ini files. Scenario keys on the command line apply to every\n"
               "case and sweep point of every file (a case setting one otherwise is an error).\n\n"
            << options
            << "\nexit codes: 0 every claim as expected, 4 a claim's verdict differs, 2 bad "
               "input, 1 failure\n";
}

// a folder for the JSON that does not exist is bad input, found before any case runs
void check_json_path(const fs::path& json) {
  std::error_code error;
  const fs::path parent = json.has_parent_path() ? json.parent_path() : fs::path(".");
  if (json.empty() || !fs::is_directory(parent, error))
    throw UsageError("command line: --json: '" + json.string() + "': no such folder");
  if (fs::is_directory(json, error))
    throw UsageError("command line: --json: '" + json.string() + "' is a folder");
}

// "--observer.k=3": a scenario key, for every case; the rest is the command's own
std::vector<std::string> take_scenario_keys(std::vector<std::string>& args) {
  std::vector<std::string> keys, rest;
  for (const std::string& word : args) {
    const std::string name = word.substr(0, word.find('='));
    (word.rfind("--", 0) == 0 && name.find('.') != std::string::npos ? keys : rest).push_back(word);
  }
  args = rest;
  return keys;
}

}  // namespace

int check_main(const std::vector<std::string>& args) {
  const po::options_description options = check_options();
  std::vector<std::string> words = args;
  check::CheckOptions chosen;
  chosen.command_line = take_scenario_keys(words);
  const CommandLine line = parse_command_line(words, options, Positionals::files_only);
  const po::variables_map& vm = line.options;
  if (vm.count("help")) {
    print_usage(options);
    return kExitOk;
  }
  if (line.files.empty()) throw UsageError("missing SCENARIO.ini or DIR (see --help)");
  if (vm["force"].as<bool>()) util::lift_work_limits();
  const bool quiet = vm["quiet"].as<bool>();
  const std::optional<fs::path> json =
      vm.count("json") ? std::optional<fs::path>(vm["json"].as<std::string>()) : std::nullopt;
  if (json) check_json_path(*json);
  if (vm.count("cases")) chosen.cases = split_list(vm["cases"].as<std::string>());
  // every scenario prepared before any runs: bad input is reported with nothing done
  std::vector<check::PreparedCheck> prepared;
  size_t cases = 0;
  for (const std::string& given : line.files)
    for (const fs::path& file : check::scenario_files(given)) {
      prepared.push_back(check::prepare_check(file, chosen));
      cases += prepared.back().cases.size();
      for (const check::PreparedSweep& s : prepared.back().sweeps) cases += s.points.size();
    }
  std::optional<OutputFolder> folder;
  if (vm.count("out")) {
    folder.emplace(vm["out"].as<std::string>());
    folder->open();
  }
  util::Progress progress("check", cases, "runs", {.quiet = quiet});
  std::vector<check::ScenarioCheck> checks;
  for (const check::PreparedCheck& p : prepared) {
    check::CheckOptions run = chosen;
    const fs::path dir = folder ? folder->path() / safe_folder_name(p.path.stem().string()) : "";
    run.run_case = [&](const check::PreparedCase& c) {
      Run one{c.label, c.scenario, {}, {}};
      if (folder)
        write_run(one, dir / c.label, false);
      else
        one.metrics = simulate_metrics(c.scenario);
      progress.advance(1, one.metrics.diverged ? 1 : 0);
      return one.metrics;
    };
    run.point_done = [&] { progress.advance(); };
    checks.push_back(check::run_check(p, run));
  }
  progress.finish();
  if (json) util::write_file_atomically(*json, check::claims_json(checks));
  if (!quiet)
    std::cout << (vm["markdown"].as<bool>() ? check::claims_markdown(checks)
                                            : check::claims_table(checks));
  if (folder) folder->commit();
  // one line on stderr, even with --quiet, so a CI log says which claims moved
  std::string unexpected;
  size_t count = 0;
  for (const check::ScenarioCheck& c : checks)
    for (const check::ClaimResult& claim : c.claims)
      if (!claim.as_expected()) {
        unexpected += (count++ ? ", " : "") + c.name + "/" + claim.name;
        if (unexpected.size() > 200) unexpected.resize(200);
      }
  if (count == 0) return kExitOk;
  std::cerr << "sliderlab check: " << count << (count == 1 ? " claim" : " claims")
            << " not as expected: " << unexpected << "\n";
  return kExitUnexpected;
}

}  // namespace sliderlab::cli
