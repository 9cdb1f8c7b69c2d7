#include "app/design_discrete.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "control/difference_equation.h"
#include "control/smith_position.h"
#include "scenario/build.h"
#include "scenario/loop_models.h"

namespace sliderlab::app {

namespace {

using control::DifferenceEquation;
using control::TransferFunction;

// one named equation of a loop: its output, its input, the equation
struct Equation {
  std::string y, u;
  DifferenceEquation eq;
};

struct DiscreteLoop {
  std::string loop;
  std::string structure;         // the lines that are not difference equations
  std::vector<Equation> blocks;  // in the order the loop evaluates them
  double window_gain = 0;        // of the window sum, 0 without one
};

DifferenceEquation scaled(DifferenceEquation eq, double scale) {
  for (double& b : eq.b) b *= scale;
  return eq;
}

std::vector<DiscreteLoop> discrete_loops(const scenario::Scenario& s) {
  const double ts = s.controller_sample_time();
  const int n = static_cast<int>(std::lround(s.controller_delay() / ts));
  // "g (x[k-1] + ... + x[k-N])", the window sum of the model delay
  const auto window = [n](double gain, const std::string& x) {
    std::ostringstream out;
    out.precision(12);
    out << gain << " (" << x << "[k-1] + ... + " << x << "[k-" << n << "])";
    return n == 0 ? std::string("0") : out.str();
  };
  std::vector<DiscreteLoop> loops;
  if (s.controller_type == scenario::ControllerType::smith) {
    const auto designs = scenario::design_loops(s);
    const double mass = s.controller_mass();
    const TransferFunction& c0v = designs.front().design.C0;
    loops.push_back({"velocity",
                     "w[k] = " + window(ts / mass, "u") + "\ne[k] = v_ref[k] - v[k] - w[k]",
                     {{"u", "e", scaled(control::difference_equation(c0v, ts), mass)}},
                     ts / mass});
    if (s.position_mode()) {
      const TransferFunction& t0v = designs.front().design.T0;
      const TransferFunction complement = control::SmithPositionController::one_minus_over_s(t0v);
      loops.push_back({"position",
                       "s[k] = " + window(ts, "v_cmd") +
                           "\ne[k] = r_p[k] - p[k] - q[k] - w[k]\nv_ref[k] = r_v[k] + v_cmd[k]",
                       {{"q", "v_cmd", control::difference_equation(complement, ts)},
                        {"w", "s", control::difference_equation(t0v, ts)},
                        {"v_cmd", "e", control::difference_equation(designs.back().design.C0, ts)}},
                       ts});
    }
  } else if (s.controller_type != scenario::ControllerType::open_loop) {
    const TransferFunction cv = scenario::baseline_controller(s, s.velocity_loop);
    loops.push_back(
        {"velocity",
         "e[k] = v_ref[k] - v[k]",
         {{"u", "e",
           scaled(control::difference_equation(cv, ts), scenario::baseline_force_scale(s))}},
         0});
    if (s.position_mode())
      loops.push_back(
          {"position",
           "e[k] = r_p[k] - p[k]\nv_ref[k] = r_v[k] + v_cmd[k]",
           {{"v_cmd", "e",
             control::difference_equation(scenario::baseline_controller(s, s.position_loop), ts)}},
           0});
  }
  return loops;
}

}  // namespace

void print_discrete_design(std::ostream& out, const scenario::Scenario& s, bool json) {
  const double ts = s.controller_sample_time();
  const int n = static_cast<int>(std::lround(s.controller_delay() / ts));
  for (const DiscreteLoop& loop : discrete_loops(s)) {
    if (json) {
      nlohmann::json blocks = nlohmann::json::object();
      for (const Equation& e : loop.blocks)
        blocks[e.y] = {{"input", e.u}, {"b", e.eq.b}, {"a", e.eq.a}};
      nlohmann::json j = {{"loop", loop.loop},
                          {"controller", util::enum_name(s.controller_type)},
                          {"sample_time", ts},
                          {"equations", blocks}};
      if (loop.window_gain != 0) {
        j["window_samples"] = n;
        j["window_gain"] = loop.window_gain;
      }
      out << j.dump() << "\n";
      continue;
    }
    out << loop.loop << " loop (" << util::enum_name(s.controller_type) << ") at Ts = " << ts
        << " s";
    if (loop.window_gain != 0)
      out << ", N = " << n << " samples of the model delay, window gain " << loop.window_gain;
    out << ":\n";
    std::string structure = loop.structure;
    for (size_t at = 0; (at = structure.find('\n', at)) != std::string::npos; at += 3)
      structure.replace(at, 1, "\n  ");
    out << "  " << structure << "\n";
    for (const Equation& e : loop.blocks) out << "  " << e.eq.to_string(e.y, e.u) << "\n";
  }
}

}  // namespace sliderlab::app
