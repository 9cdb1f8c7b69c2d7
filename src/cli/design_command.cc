#include "cli/design_command.h"

#include <algorithm>
#include <boost/program_options.hpp>
#include <iostream>
#include <optional>
#include <sstream>

#include "app/design.h"
#include "cli/command_line.h"
#include "cli/exit_codes.h"
#include "scenario/load.h"

namespace sliderlab::cli {
namespace po = boost::program_options;
using scenario::DesignedLoop;

namespace {

po::options_description design_options() {
  po::options_description desc("sliderlab design options");
  // clang-format off
  desc.add_options()
      ("help", "print this help")
      ("objective", po::value<std::string>(),
       "'+'-joined: step | ramp | constant_disturbance | ramp_disturbance | sine_disturbance")
      ("K", po::value<double>(), "double pole of T0 at -K, 1/s")
      ("delay", po::value<double>(), "transport delay Td, s")
      ("alpha4", po::value<double>(), "first free coefficient of Q's denominator")
      ("alpha5", po::value<double>(), "second free coefficient of Q's denominator")
      ("wd", po::value<double>(), "sinusoidal disturbance frequency, rad/s")
      ("loop", po::value<std::string>()->default_value("velocity"), util::enum_choices<scenario::LoopRole>().c_str())
      ("json", "one JSON object per loop")
      ("discrete", "with a scenario: each loop's difference equations at controller.sample_time");
  // clang-format on
  return desc;
}

DesignedLoop design_from_flags(const po::variables_map& vm) {
  if (!vm.count("objective") && !vm.count("K") && !vm.count("delay"))
    throw UsageError("missing SCENARIO.ini, or a design from --objective, --K and --delay");
  for (const char* required : {"objective", "K", "delay"})
    if (!vm.count(required)) throw UsageError(std::string("--") + required + " is required");
  if (vm.count("alpha5") && !vm.count("alpha4")) throw UsageError("--alpha5 needs --alpha4");
  const std::string loop_text = vm["loop"].as<std::string>();
  const auto loop = util::parse_enum<scenario::LoopRole>(loop_text);
  if (!loop)
    throw UsageError("--loop must be " + util::enum_choices<scenario::LoopRole>() + ", not '" +
                     loop_text + "'");
  app::LoopParameters parameters{.loop = *loop,
                                 .objective = vm["objective"].as<std::string>(),
                                 .K = vm["K"].as<double>(),
                                 .delay = vm["delay"].as<double>()};
  if (vm.count("wd")) parameters.wd = vm["wd"].as<double>();
  for (const char* alpha : {"alpha4", "alpha5"})
    if (vm.count(alpha)) parameters.q_denominator.push_back(vm[alpha].as<double>());
  return app::design_from_parameters(parameters);
}

}  // namespace

int design_main(const std::vector<std::string>& args) {
  const po::options_description options = design_options();
  const CommandLine line = parse_command_line(args, options);
  const po::variables_map& vm = line.options;
  if (vm.count("help")) {
    std::cout << "usage: sliderlab design SCENARIO.ini [--json] [--section.key=value ...]\n"
                 "       sliderlab design --objective TEXT --K X --delay X [--alpha4 X] "
                 "[--alpha5 X] [--wd X] [--loop velocity|position] [--json]\n"
              << options << "\nexit codes: 0 ok, 1 failure, 2 bad input\n";
    return kExitOk;
  }
  const bool json = vm.count("json") > 0;
  std::ostringstream out;
  // a design flag means a design from flags: every other word is then out of place
  std::optional<std::string> flag;
  for (const char* name : app::kLoopParameterNames)
    if (!flag && vm.count(name)) flag = name;
  if (!flag && !vm["loop"].defaulted()) flag = "loop";
  if (flag || !line.file) {
    // the scenario words hold the file too (the scenario parser skips it)
    std::vector<std::string> extra = line.scenario_keys;
    if (const auto it = std::find(extra.begin(), extra.end(), line.file.value_or(""));
        it != extra.end())
      extra.erase(it);
    if (!extra.empty()) throw UsageError("unexpected argument '" + extra.front() + "'");
    if (line.file)
      throw UsageError("'" + *line.file + "': a design from flags (--" + *flag +
                       ") takes no scenario; a scenario takes loop keys, e.g. --velocity_loop.K");
    if (vm.count("discrete")) throw UsageError("--discrete needs a scenario (its sample time)");
    out << app::smith_design({design_from_flags(vm)}, json);
  } else {
    scenario::LoadOptions load;
    load.command_line = line.scenario_keys;
    const scenario::Scenario s = scenario::load(*line.file, load);
    out << (vm.count("discrete") ? app::discrete_design(s, json) : app::scenario_design(s, json));
  }
  std::cout << out.str();
  return kExitOk;
}

}  // namespace sliderlab::cli
