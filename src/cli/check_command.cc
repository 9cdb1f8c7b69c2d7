#include "cli/check_command.h"

#include <iostream>

#include "app/check.h"
#include "check/check_table.h"
#include "cli/cli_listener.h"
#include "cli/command_line.h"
#include "cli/exit_codes.h"
#include "util/work_limits.h"

namespace sliderlab::cli {
namespace po = boost::program_options;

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
  app::CheckRequest request;
  request.keys = take_scenario_keys(words);
  const CommandLine line = parse_command_line(words, options, Positionals::files_only);
  const po::variables_map& vm = line.options;
  if (vm.count("help")) {
    print_usage(options);
    return kExitOk;
  }
  if (line.files.empty()) throw UsageError("missing SCENARIO.ini or DIR (see --help)");
  if (vm["force"].as<bool>()) util::lift_work_limits();
  const bool quiet = vm["quiet"].as<bool>();
  request.inputs = line.files;
  if (vm.count("json")) request.json = vm["json"].as<std::string>();
  if (vm.count("cases")) request.cases = split_list(vm["cases"].as<std::string>());
  if (vm.count("out")) request.keep = vm["out"].as<std::string>();
  CliListener listener(quiet);
  const app::CheckResult result = app::check(request, listener);
  if (!quiet)
    std::cout << (vm["markdown"].as<bool>() ? check::claims_markdown(result.checks)
                                            : check::claims_table(result.checks));
  if (result.unexpected.empty()) return kExitOk;
  // one line on stderr, even with --quiet, so a CI log says which claims moved
  std::string unexpected;
  for (const std::string& name : result.unexpected) {
    unexpected += (unexpected.empty() ? "" : ", ") + name;
    if (unexpected.size() > 200) {
      unexpected.resize(200);
      break;
    }
  }
  const size_t count = result.unexpected.size();
  std::cerr << "sliderlab check: " << count << (count == 1 ? " claim" : " claims")
            << " not as expected: " << unexpected << "\n";
  return kExitUnexpected;
}

}  // namespace sliderlab::cli
