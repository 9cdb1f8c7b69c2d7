#include "app/friction_curve.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "app/input_error.h"
#include "app/output_folder.h"
#include "friction/curve.h"
#include "friction/registry.h"
#include "report/curve_csv.h"
#include "report/plot.h"
#include "scenario/load.h"
#include "scenario/scenario.h"

namespace sliderlab::app {
namespace fs = std::filesystem;

namespace {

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

namespace {

void check_request(const FrictionCurveRequest& r) {
  if (!(r.v_max > 0 && std::isfinite(r.v_max)))
    throw InputError("command line: --v-max: must be finite and > 0", "v-max");
  if (r.points < 2) throw InputError("command line: --points: must be >= 2", "points");
  if (r.points > (r.force ? 100 : 1) * kMaxCurvePoints)
    throw InputError("command line: --points: at most " + std::to_string(kMaxCurvePoints) +
                         (r.force ? "00 with --force" : " (--force allows 100 times more)"),
                     "points");
  if (r.v_min && !(*r.v_min > 0 && *r.v_min < r.v_max))
    throw InputError("command line: --v-min: must be > 0 and below --v-max", "v-min");
}

}  // namespace

FrictionCurveResult friction_curve(const FrictionCurveRequest& request) {
  check_request(request);
  scenario::LoadOptions load;
  load.command_line = request.keys;
  const scenario::Scenario rig = scenario::load(request.rig, load);
  OutputFolder folder(
      request.out ? *request.out : default_output_folder(request.rig.stem().string(), "-friction"));
  FrictionCurveResult result{folder.path(), rig.friction_model, 2 * (request.points / 2)};
  const fs::path& out = result.out;
  const auto model = scenario::make_friction_model(rig, friction::ZeroSpeedMode::naive);
  friction::CurveOptions curve_options;
  curve_options.v_max = request.v_max;
  curve_options.points = request.points;
  curve_options.v_min = request.v_min.value_or(0.0);
  curve_options.velocity_scale = velocity_scale(rig);
  result.v_min = friction::curve_v_min(curve_options);
  const auto curve = friction::steady_state_curve(*model, curve_options);
  // a dynamic model has a pre-sliding regime to show
  result.dynamic = model->presliding_length(0.0) > 0;
  folder.open();
  report::write_curve_csv(out / "curve.csv", curve);
  if (result.dynamic)
    report::write_hysteresis_csv(out / "hysteresis.csv", friction::presliding_hysteresis(*model));
  if (request.plot && report::plotting_available())
    plot_friction(out, rig.friction_model + " friction of " + request.rig.filename().string(),
                  result.dynamic, request.log_v);
  folder.commit();
  return result;
}

}  // namespace sliderlab::app
