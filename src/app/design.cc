#include "app/design.h"

#include <complex>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "app/design_discrete.h"
#include "app/input_error.h"
#include "app/two_mass_note.h"
#include "control/design.h"
#include "scenario/loop_models.h"
#include "scenario/scenario.h"
#include "util/field_error.h"

namespace sliderlab::app {

using control::LoopDesign;
using control::LoopDesignSpec;
using control::TransferFunction;
using scenario::DesignedLoop;

namespace {

nlohmann::json tf_json(const TransferFunction& tf) {
  return {{"num", tf.num.descending()}, {"den", tf.den.descending()}};
}

nlohmann::json roots_json(const std::vector<std::complex<double>>& roots) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& r : roots) out.push_back({r.real(), r.imag()});
  return out;
}

std::string format_root(std::complex<double> r) {
  std::ostringstream out;
  out.precision(6);
  out << r.real();
  if (r.imag() != 0.0) out << (r.imag() < 0 ? " - " : " + ") << std::abs(r.imag()) << "j";
  return out.str();
}

void print_poles(std::ostream& out, const std::string& of,
                 const std::vector<std::complex<double>>& poles) {
  out << "  poles of " << of << ":";
  for (const auto& p : poles) out << "  " << format_root(p);
  out << "\n";
}

// ---- Smith designs ---------------------------------------------------------------------

// T0's denominator is (s+K)^2 denQ by construction (s+K for Q = 0): report its roots from
// the factors, since a numerical root finder splits the double pole by ~sqrt(eps)
std::vector<std::complex<double>> t0_poles(const LoopDesignSpec& spec, const LoopDesign& d) {
  std::vector<std::complex<double>> poles{-spec.K};
  if (d.Q.num.is_zero()) return poles;
  poles.push_back(-spec.K);
  for (const auto& r : d.Q.den.roots()) poles.push_back(r);
  return poles;
}

// a position design imposed through the velocity loop T0v rather than the integrator
bool designed_for_true_plant(const LoopDesign& d) {
  return d.inner.den.degree() > 0;
}

void print_smith_text(std::ostream& out, const DesignedLoop& loop) {
  const LoopDesignSpec& spec = loop.spec;
  const LoopDesign& d = loop.design;
  std::ostringstream delay;
  delay << spec.delay;
  const std::string e = "e^{-" + delay.str() + " s}";
  out << util::enum_name(loop.loop) << " loop: objective " << spec.objective.to_string();
  if (spec.objective.reject_sine_frequency)
    out << " (wd = " << *spec.objective.reject_sine_frequency << " rad/s)";
  out << ", K = " << spec.K << " 1/s, Td = " << spec.delay << " s";
  for (size_t i = 0; i < spec.q_denominator.size(); ++i)
    out << ", alpha" << i + 4 << " = " << spec.q_denominator[i];
  if (designed_for_true_plant(d)) out << ", plant T0v(s) " << e << " / s";
  out << "\n";
  out << "  Q(s)  = " << d.Q.to_string() << "\n";
  out << "  C0(s) = " << d.C0.to_string() << "\n";
  if (loop.loop == scenario::LoopRole::position) {
    out << "  C_p(s) = C0(s) / (1 + C0(s) (1 - T0v(s) " << e << ") / s)\n";
    out << "  T(s)  = " << d.T0.to_string() << " * T_v(s)\n";
  } else {
    out << "  C_v(s) = M C0(s) / (1 + C0(s) (1 - " << e << ") / s)\n";
    out << "  T(s)  = " << d.T0.to_string() << " " << e << "\n";
  }
  print_poles(out, "T0", t0_poles(spec, d));
  out << "  residuals:\n";
  for (const auto& r : d.residuals) out << "    " << r.condition << "  " << r.residual << "\n";
}

nlohmann::json smith_json(const DesignedLoop& loop) {
  const LoopDesignSpec& spec = loop.spec;
  const LoopDesign& d = loop.design;
  nlohmann::json residuals = nlohmann::json::array();
  nlohmann::json conditions = nlohmann::json::array();
  for (const auto& r : d.residuals) {
    residuals.push_back(r.residual);
    conditions.push_back(r.condition);
  }
  nlohmann::json j = {{"loop", util::enum_name(loop.loop)},
                      {"objective", spec.objective.to_string()},
                      {"K", spec.K},
                      {"delay", spec.delay},
                      {"q_denominator", spec.q_denominator},
                      {"Q", tf_json(d.Q)},
                      {"C0", tf_json(d.C0)},
                      {"T0", tf_json(d.T0)},
                      {"poles", roots_json(t0_poles(spec, d))},
                      {"residuals", residuals},
                      {"conditions", conditions}};
  if (spec.objective.reject_sine_frequency) j["wd"] = *spec.objective.reject_sine_frequency;
  if (designed_for_true_plant(d)) j["inner"] = tf_json(d.inner);
  return j;
}

nlohmann::json with_members(nlohmann::json j, const nlohmann::json& members) {
  j.update(members);
  return j;
}

// with_json: members added to each loop's JSON object (a two-mass rig's note)
void print_smith(std::ostream& out, const std::vector<DesignedLoop>& loops, bool json,
                 const nlohmann::json& with_json = nlohmann::json::object()) {
  for (const DesignedLoop& loop : loops) {
    if (json)
      out << with_members(smith_json(loop), with_json).dump() << "\n";
    else
      print_smith_text(out, loop);
  }
}

// ---- P-P and PI-PI baselines -------------------------------------------------------------

// One baseline loop as the run builds it: command = scale C(s) (reference - measured).
struct BaselineLoop {
  scenario::LoopRole loop;
  const scenario::LoopSpec* spec;
  TransferFunction C;
  double scale = 1;    // kg for a mass-normalised velocity loop, else 1
  TransferFunction T;  // closed loop on the rig without the delay, monic denominator
  // PI rather than P: C has its integrator
  bool integral() const { return C.den.degree() > 0; }
};

TransferFunction unity_feedback(const TransferFunction& loop_gain) {
  return TransferFunction{loop_gain.num, loop_gain.den + loop_gain.num}.normalized();
}

// velocity: L = scale C / (M s) on the rig's mass; position: L = C T_v / s
std::vector<BaselineLoop> baseline_loops(const scenario::Scenario& s) {
  const control::Polynomial s_poly = control::Polynomial::monomial(1);
  std::vector<BaselineLoop> loops;
  const TransferFunction cv = scenario::baseline_controller(s, s.velocity_loop);
  const double scale = scenario::baseline_force_scale(s);
  const TransferFunction tv = unity_feedback({cv.num * scale, cv.den * s_poly * s.rigid_mass()});
  loops.push_back({scenario::LoopRole::velocity, &s.velocity_loop, cv, scale, tv});
  if (s.position_mode()) {
    const TransferFunction cp = scenario::baseline_controller(s, s.position_loop);
    loops.push_back({scenario::LoopRole::position, &s.position_loop, cp, 1.0,
                     unity_feedback({cp.num * tv.num, cp.den * tv.den * s_poly})});
  }
  return loops;
}

// P in 1/s and I in 1/s^2 on the mass-normalised plant 1/s, N s/m and N/m on 1/(M s)
std::pair<std::string, std::string> gain_units(const BaselineLoop& b) {
  if (b.loop == scenario::LoopRole::velocity && !b.spec->mass_normalised) return {"N s/m", "N/m"};
  return {"1/s", "1/s^2"};
}

void print_baseline_text(std::ostream& out, const scenario::Scenario& s, const BaselineLoop& b) {
  const auto [p_unit, i_unit] = gain_units(b);
  out << util::enum_name(b.loop) << " loop: " << util::enum_name(s.controller_type)
      << " baseline, P = " << b.spec->P << " " << p_unit;
  if (b.integral()) out << ", I = " << b.spec->I << " " << i_unit;
  out << "\n  C(s)  = " << b.C.to_string() << "\n";
  std::ostringstream delay;
  delay << s.delay;
  if (b.loop == scenario::LoopRole::velocity) {
    out << "  u = ";
    if (b.spec->mass_normalised) out << b.scale << " kg * ";
    out << "C(s) (v_ref - v), the rig's plant e^{-" << delay.str() << " s} / (" << s.rigid_mass()
        << " s)\n";
  } else {
    out << "  v_cmd = C(s) (r_p - p), around the velocity loop\n";
  }
  out << "  T0(s) = " << b.T.to_string() << "  ("
      << (b.loop == scenario::LoopRole::velocity ? "" : "cascade ")
      << "closed loop without the delay)\n";
  print_poles(out, "T0", b.T.poles());
}

nlohmann::json baseline_json(const scenario::Scenario& s, const BaselineLoop& b) {
  nlohmann::json j = {{"loop", util::enum_name(b.loop)},
                      {"controller", util::enum_name(s.controller_type)},
                      {"P", b.spec->P},
                      {"scale", b.scale},
                      {"C", tf_json(b.C)},
                      {"T0", tf_json(b.T)},
                      {"poles", roots_json(b.T.poles())}};
  if (b.integral()) j["I"] = b.spec->I;
  return j;
}

void print_scenario_design(std::ostream& out, const scenario::Scenario& s, bool json) {
  // a two-mass rig is designed as its rigid body: said ahead of the loops, and in each
  // loop's JSON as "two_mass"
  const std::optional<TwoMassNote> note = two_mass_note(s);
  nlohmann::json with_json = nlohmann::json::object();
  if (note) with_json["two_mass"] = two_mass_json(*note);
  if (note && !json && s.controller_type != scenario::ControllerType::open_loop)
    out << two_mass_text(*note);
  if (s.controller_type == scenario::ControllerType::smith) {
    print_smith(out, scenario::design_loops(s), json, with_json);
    return;
  }
  if (s.controller_type == scenario::ControllerType::open_loop) {
    if (!json)
      out << s.name << ": controller.type = open_loop drives the rig without feedback: there is "
          << "no controller to design\n";
    return;
  }
  for (const BaselineLoop& b : baseline_loops(s)) {
    if (json)
      out << with_members(baseline_json(s, b), with_json).dump() << "\n";
    else
      print_baseline_text(out, s, b);
  }
}

}  // namespace

std::string smith_design(const std::vector<DesignedLoop>& loops, bool json) {
  std::ostringstream out;
  print_smith(out, loops, json);
  return out.str();
}

std::string scenario_design(const scenario::Scenario& s, bool json) {
  std::ostringstream out;
  print_scenario_design(out, s, json);
  return out.str();
}

std::string discrete_design(const scenario::Scenario& s, bool json) {
  std::ostringstream out;
  print_discrete_design(out, s, json);
  return out.str();
}

DesignedLoop design_from_parameters(const LoopParameters& p) {
  try {
    LoopDesignSpec spec;
    spec.K = p.K;
    spec.delay = p.delay;
    spec.objective = control::DesignObjective::parse(p.objective, p.wd);
    if (p.wd && !spec.objective.reject_sine_frequency)
      throw InputError("--wd is only used with the sine_disturbance objective", "wd");
    spec.q_denominator = p.q_denominator;
    return {p.loop, spec, false, control::design_loop(spec)};
  } catch (const std::invalid_argument& e) {
    // the engine blames its parameters by these names; anything else is the objective's
    std::string field = "objective";
    if (const auto* blamed = dynamic_cast<const util::FieldError*>(&e))
      for (const char* known : kLoopParameterNames)
        if (blamed->field() == known) field = known;
    throw InputError("--" + field + ": " + e.what(), field);
  }
}

}  // namespace sliderlab::app
