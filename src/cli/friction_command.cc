#include "cli/friction_command.h"

#include <boost/program_options.hpp>
#include <iostream>

#include "app/friction_curve.h"
#include "cli/command_line.h"
#include "cli/exit_codes.h"
#include "util/work_limits.h"

namespace sliderlab::cli {
namespace po = boost::program_options;

int friction_main(const std::vector<std::string>& args) {
  app::FrictionCurveRequest request;
  po::options_description d("friction options");
  d.add_options()("help,h", "this help")("out,o", po::value<std::string>(),
                                         "output folder (default out/<rig>-friction)")(
      "v-max", po::value<double>(&request.v_max)->default_value(2.0), "sweep |v| up to this, m/s")(
      "v-min", po::value<double>(),
      "smallest |v|, m/s (default 1e-3 v_s, or 1e-5 without a Stribeck velocity)")(
      "points", po::value<int>(&request.points)->default_value(401),
      "speeds of the sweep, half of each sign, log-spaced in |v|")(
      "log-v", po::bool_switch(), "plot against a log |v| axis, one line per sign")(
      "no-plot", po::bool_switch(), "skip friction.png")("force", po::bool_switch(),
                                                         "allow more --points than the limit");
  const CommandLine line = parse_command_line(args, d);
  const po::variables_map& vm = line.options;
  if (vm.count("help")) {
    std::cout << "usage: sliderlab friction RIG.ini [options] [--friction.key=value ...]\n\n"
                 "Sweeps the rig's friction over constant speeds (OUT/curve.csv, v,F), log-spaced\n"
                 "in |v| so a Stribeck peak is resolved, and,\n"
                 "for dynamic models, its pre-sliding loop (OUT/hysteresis.csv, x,F).\n\n"
              << d;
    return kExitOk;
  }
  if (!line.file) throw UsageError("missing RIG.ini (see --help)");
  request.rig = *line.file;
  request.keys = line.scenario_keys;
  request.force = vm["force"].as<bool>();
  if (vm.count("v-min")) request.v_min = vm["v-min"].as<double>();
  if (vm.count("out")) request.out = vm["out"].as<std::string>();
  request.plot = !vm["no-plot"].as<bool>();
  request.log_v = vm["log-v"].as<bool>();
  if (request.force) util::lift_work_limits();
  const app::FrictionCurveResult result = app::friction_curve(request);
  std::cout << result.model << " friction: " << result.speeds << " speeds, |v| from "
            << result.v_min << " to " << request.v_max << " m/s (log-spaced)"
            << (result.dynamic ? ", pre-sliding loop" : "") << " -> " << result.out.string()
            << "\n";
  return kExitOk;
}

}  // namespace sliderlab::cli
