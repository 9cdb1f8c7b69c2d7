#include "cli/analyze_command.h"

#include <boost/program_options.hpp>
#include <iostream>

#include "app/analyze.h"
#include "app/output_folder.h"
#include "cli/command_line.h"
#include "cli/exit_codes.h"
#include "scenario/load.h"
#include "util/work_limits.h"

namespace sliderlab::cli {
namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace {

po::options_description command_options() {
  po::options_description d("analyze options");
  d.add_options()("help,h", "this help")("out,o", po::value<std::string>(),
                                         "output folder (default out/<scenario.name>-analysis)")(
      "no-plot", po::bool_switch(), "skip the gnuplot Nyquist and Bode figures")(
      "json", po::bool_switch(), "print one JSON object per loop instead of text")(
      "force", po::bool_switch(), "allow 100 times the usual ticks, delays and frequency points");
  return d;
}

void print_usage() {
  std::cout << "usage: sliderlab analyze SCENARIO.ini [options] [--section.key=value ...]\n\n"
               "Margins, Nyquist curves and a stability verdict for each loop of the scenario,\n"
               "from the linear model with its exact delays (no friction, no observer).\n"
               "On a two-mass rig the loops are the designs' rigid body, then the same\n"
               "controllers around the motor and load coupled by the spring-damper.\n"
               "Writes OUT/nyquist_<loop>.csv (omega,re,im), OUT/bode_<loop>.csv (omega,\n"
               "L_dB,phase_deg,S_dB,T_dB: |L|, arg L, |S| = |1/(1+L)|, |T| = |L/(1+L)|),\n"
               "OUT/margins.csv, OUT/analysis.json, OUT/nyquist.png and OUT/bode.png (the\n"
               "margins marked).\n\n"
            << command_options() << "\nexit codes: " << kExitOk << " ok, " << kExitFailure
            << " analysis failed, " << kExitBadInput << " bad input\n";
}

}  // namespace

int analyze_main(const std::vector<std::string>& args) {
  const CommandLine line = parse_command_line(args, command_options());
  const po::variables_map& vm = line.options;
  if (vm.count("help")) {
    print_usage();
    return kExitOk;
  }
  if (!line.file) throw UsageError("missing SCENARIO.ini (see --help)");
  if (vm["force"].as<bool>()) util::lift_work_limits();
  scenario::LoadOptions load;
  load.command_line = line.scenario_keys;
  const scenario::Scenario s = scenario::load(*line.file, load);
  app::OutputFolder folder(vm.count("out") ? fs::path(vm["out"].as<std::string>())
                                           : app::default_output_folder(s.name, "-analysis"));
  // computed before anything is written
  const app::Analysis analysis = app::analyze(s);
  const bool json = vm["json"].as<bool>();
  const std::string text = json ? app::analysis_json_lines(analysis) : app::analysis_text(analysis);
  folder.open();
  app::write_analysis(analysis, folder.path(), !vm["no-plot"].as<bool>());
  folder.commit();
  std::cout << text;
  if (!json) std::cout << "wrote " << folder.path().string() << "/\n";
  return kExitOk;
}

}  // namespace sliderlab::cli
