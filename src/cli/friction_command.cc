#include "cli/friction_command.h"

#include <boost/program_options.hpp>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "cli/command_line.h"
#include "cli/exit_codes.h"
#include "cli/output_folder.h"
#include "friction/curve.h"
#include "friction/registry.h"
#include "report/curve_csv.h"
#include "report/plot.h"
#include "scenario/scenario.h"
#include "util/work_limits.h"

namespace sliderlab::cli {
namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace {

// a curve of this many speeds is far finer than any plot shows (16 bytes a point)
constexpr int kMaxCurvePoints = 100000;

struct Options {
  std::string rig;
  std::optional<std::string> out;  // --out, else the default folder
  double v_max = 2.0;
  double v_min = 0;  // 0: from the model's velocity scale
  int points = 401;
  bool plot = true;
  bool log_v = false;
  std::vector<std::string> keys;
};

// The rig's Stribeck velocity v_s at t = 0 (m/s; not a force, so never per newton of
// load), or 0 when its model has none.
double velocity_scale(const scenario::Scenario& rig) {
  for (const friction::ParameterSpec& spec : friction::find_model(rig.friction_model)->parameters) {
    if (spec.key != "v_s") continue;
    const auto given = rig.friction_parameters.find(spec.key);
    return given == rig.friction_parameters.end()
               ? spec.default_value
               : friction::Coefficient::parse(given->second)(0.0);
  }
  return 0.0;
}

// The steady-state curve on a linear v axis, or with log_v on a log |v| axis with one
// line per direction of motion (F sgn(v) against |v|, so an asymmetric law shows).
std::string curve_plot(const fs::path& csv, bool log_v) {
  const std::string file = report::gnuplot_quote(csv.string());
  if (!log_v)
    return "set xlabel 'v (m/s)'\nset ylabel 'F (N)'\nset key off\nplot " + file +
           " using 1:2 skip 1 with lines lw 2\n";
  return "set logscale x\nset format x '%g'\nset xlabel '|v| (m/s)'\n"
         "set ylabel 'F sgn(v) (N)'\nset key outside right top\nplot " +
         file + " using ($1 > 0 ? $1 : NaN):2 skip 1 with lines lw 2 title 'v > 0', " + file +
         " using ($1 < 0 ? -$1 : NaN):(-$2) skip 1 with lines lw 2 dt 2 title 'v < 0'\n"
         "unset logscale x\nset format x\n";
}

void plot_friction(const fs::path& out, const std::string& title, bool hysteresis, bool log_v) {
  const auto quoted = report::gnuplot_quote;
  std::ostringstream g;
  g << "set datafile separator ','\nset grid\n"
    << (hysteresis ? "set multiplot layout 2,1 title " : "set title ") << quoted(title) << "\n"
    << curve_plot(out / "curve.csv", log_v);
  if (hysteresis)
    g << "set key off\nset xlabel 'x (m)'\nset ylabel 'F (N)'\nset title 'pre-sliding hysteresis'\n"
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
      "v-min", po::value<double>(&o.v_min),
      "smallest |v|, m/s (default 1e-3 v_s, or 1e-5 without a Stribeck velocity)")(
      "points", po::value<int>(&o.points)->default_value(401),
      "speeds of the sweep, half of each sign, log-spaced in |v|")(
      "log-v", po::bool_switch(), "plot against a log |v| axis, one line per sign")(
      "no-plot", po::bool_switch(), "skip friction.png")("force", po::bool_switch(),
                                                         "allow more --points than the limit");
  scenario::Scenario rig;
  {
    const CommandLine line = parse_command_line(args, d);
    const po::variables_map& vm = line.options;
    if (vm.count("help")) {
      std::cout
          << "usage: sliderlab friction RIG.ini [options] [--friction.key=value ...]\n\n"
             "Sweeps the rig's friction over constant speeds (OUT/curve.csv, v,F), log-spaced\n"
             "in |v| so a Stribeck peak is resolved, and,\n"
             "for dynamic models, its pre-sliding loop (OUT/hysteresis.csv, x,F).\n\n"
          << d;
      return kExitOk;
    }
    if (!line.file) throw UsageError("missing RIG.ini (see --help)");
    if (!(o.v_max > 0 && std::isfinite(o.v_max)))
      throw UsageError("command line: --v-max: must be finite and > 0");
    if (o.points < 2) throw UsageError("command line: --points: must be >= 2");
    const bool forced = vm["force"].as<bool>();
    if (o.points > (forced ? 100 : 1) * kMaxCurvePoints)
      throw UsageError("command line: --points: at most " + std::to_string(kMaxCurvePoints) +
                       (forced ? "00 with --force" : " (--force allows 100 times more)"));
    if (vm.count("v-min") && !(o.v_min > 0 && o.v_min < o.v_max))
      throw UsageError("command line: --v-min: must be > 0 and below --v-max");
    if (vm["force"].as<bool>()) util::lift_work_limits();
    o.rig = *line.file;
    if (vm.count("out")) o.out = vm["out"].as<std::string>();
    o.plot = !vm["no-plot"].as<bool>();
    o.log_v = vm["log-v"].as<bool>();
    scenario::LoadOptions load;
    load.command_line = line.scenario_keys;
    rig = scenario::load(o.rig, load);
  }
  OutputFolder folder(o.out ? fs::path(*o.out)
                            : default_output_folder(fs::path(o.rig).stem().string(), "-friction"));
  const fs::path& out = folder.path();
  const auto model = scenario::make_friction_model(rig, friction::ZeroSpeedMode::naive);
  friction::CurveOptions curve_options;
  curve_options.v_max = o.v_max;
  curve_options.points = o.points;
  curve_options.v_min = o.v_min;
  curve_options.velocity_scale = velocity_scale(rig);
  const double v_min = friction::curve_v_min(curve_options);
  const auto curve = friction::steady_state_curve(*model, curve_options);
  // a dynamic model has a pre-sliding regime to show
  const bool dynamic = model->presliding_length(0.0) > 0;
  folder.open();
  report::write_curve_csv(out / "curve.csv", curve);
  if (dynamic)
    report::write_hysteresis_csv(out / "hysteresis.csv", friction::presliding_hysteresis(*model));
  if (o.plot && report::plotting_available())
    plot_friction(out, rig.friction_model + " friction of " + fs::path(o.rig).filename().string(),
                  dynamic, o.log_v);
  folder.commit();
  std::cout << rig.friction_model << " friction: " << 2 * (o.points / 2) << " speeds, |v| from "
            << v_min << " to " << o.v_max << " m/s (log-spaced)"
            << (dynamic ? ", pre-sliding loop" : "") << " -> " << out.string() << "\n";
  return kExitOk;
}

}  // namespace sliderlab::cli
