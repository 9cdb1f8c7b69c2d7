#include "cli/friction_command.h"

#include <boost/program_options.hpp>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "cli/command_line.h"
#include "cli/exit_codes.h"
#include "friction/curve.h"
#include "report/curve_csv.h"
#include "report/plot.h"
#include "scenario/scenario.h"

namespace sliderlab::cli {
namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace {

struct Options {
  std::string rig;
  std::string out;
  double v_max = 2.0;
  int points = 401;
  bool plot = true;
  std::vector<std::string> keys;
};

void plot_friction(const fs::path& out, const std::string& title, bool hysteresis) {
  const auto quoted = report::gnuplot_quote;
  std::ostringstream g;
  g << "set datafile separator ','\nset grid\nset key off\n"
    << (hysteresis ? "set multiplot layout 2,1 title " : "set title ") << quoted(title) << "\n"
    << "set xlabel 'v (m/s)'\nset ylabel 'F (N)'\n"
    << "plot " << quoted((out / "curve.csv").string()) << " using 1:2 skip 1 with lines lw 2\n";
  if (hysteresis)
    g << "set xlabel 'x (m)'\nset ylabel 'F (N)'\nset title 'pre-sliding hysteresis'\n"
      << "plot " << quoted((out / "hysteresis.csv").string())
      << " using 1:2 skip 1 with lines lw 2\nunset multiplot\n";
  report::gnuplot_png(out / "friction.png", 1200, hysteresis ? 900 : 500, g.str());
}

}  // namespace

int friction_main(const std::vector<std::string>& args) {
  Options o;
  po::options_description d("friction options");
  d.add_options()("help,h", "this help")("out,o", po::value<std::string>(),
                                         "output folder (default out/<rig>-friction)")(
      "v-max", po::value<double>(&o.v_max)->default_value(2.0), "sweep |v| up to this, m/s")(
      "points", po::value<int>(&o.points)->default_value(401), "points of the sweep")(
      "no-plot", po::bool_switch(), "skip friction.png");
  scenario::Scenario rig;
  {
    const CommandLine line = parse_command_line(args, d);
    const po::variables_map& vm = line.options;
    if (vm.count("help")) {
      std::cout << "usage: sliderlab friction RIG.ini [options] [--friction.key=value ...]\n\n"
                   "Sweeps the rig's friction over constant speeds (OUT/curve.csv, v,F) and,\n"
                   "for dynamic models, its pre-sliding loop (OUT/hysteresis.csv, x,F).\n\n"
                << d;
      return kExitOk;
    }
    if (!line.file) throw UsageError("missing RIG.ini (see --help)");
    if (!(o.v_max > 0)) throw UsageError("command line: --v-max: must be > 0");
    if (o.points < 2) throw UsageError("command line: --points: must be >= 2");
    o.rig = *line.file;
    if (vm.count("out")) o.out = vm["out"].as<std::string>();
    o.plot = !vm["no-plot"].as<bool>();
    scenario::LoadOptions load;
    load.command_line = line.scenario_keys;
    rig = scenario::load(o.rig, load);
  }
  const fs::path out = o.out.empty()
                           ? fs::path("out") / (fs::path(o.rig).stem().string() + "-friction")
                           : fs::path(o.out);
  fs::create_directories(out);
  const auto model = scenario::make_friction_model(rig, friction::ZeroSpeedMode::naive);
  friction::CurveOptions curve_options;
  curve_options.v_max = o.v_max;
  curve_options.points = o.points;
  report::write_curve_csv(out / "curve.csv", friction::steady_state_curve(*model, curve_options));
  // a dynamic model has a pre-sliding regime to show
  const bool dynamic = model->presliding_length(0.0) > 0;
  if (dynamic)
    report::write_hysteresis_csv(out / "hysteresis.csv", friction::presliding_hysteresis(*model));
  if (o.plot && report::plotting_available())
    plot_friction(out, rig.friction_model + " friction of " + fs::path(o.rig).filename().string(),
                  dynamic);
  std::cout << rig.friction_model << " friction: " << o.points << " speeds up to " << o.v_max
            << " m/s" << (dynamic ? ", pre-sliding loop" : "") << " -> " << out.string() << "\n";
  return kExitOk;
}

}  // namespace sliderlab::cli
