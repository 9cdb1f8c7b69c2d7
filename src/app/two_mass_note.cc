#include "app/two_mass_note.h"

#include <cmath>
#include <numbers>
#include <sstream>

#include "sim/two_mass_rig.h"

namespace sliderlab::app {
namespace {

std::string number(double x, int precision = 4) {
  std::ostringstream out;
  out.precision(precision);
  out << x;
  return out.str();
}

std::string frequency(double w) {
  return number(w) + " rad/s (" + number(w / (2 * std::numbers::pi), 3) + " Hz)";
}

}  // namespace

std::optional<TwoMassNote> two_mass_note(const scenario::Scenario& s) {
  if (!s.two_mass_rig()) return std::nullopt;
  return TwoMassNote{.motor_mass = s.mass,
                     .load_mass = s.two_mass.load_mass,
                     .rigid_mass = s.rigid_mass(),
                     .stiffness = s.two_mass.stiffness,
                     .resonance = sim::resonance(s.two_mass, s.mass),
                     .anti_resonance = sim::anti_resonance(s.two_mass),
                     .encoder = std::string(util::enum_name(s.two_mass.encoder))};
}

std::string two_mass_text(const TwoMassNote& n) {
  return "two-mass rig: the designs assume one rigid body of M_m + M_l = " + number(n.motor_mass) +
         " + " + number(n.load_mass) + " = " + number(n.rigid_mass) + " kg (the encoder on the " +
         n.encoder + ");\n  the " + number(n.stiffness) +
         " N/m coupling they leave out has its anti-resonance at w_ar = sqrt(k/M_l) = " +
         frequency(n.anti_resonance) +
         "\n  and resonance at w_r = sqrt(k (M_m + M_l)/(M_m M_l)) = " + frequency(n.resonance) +
         ": the rigid model holds well below w_ar\n";
}

nlohmann::json two_mass_json(const TwoMassNote& n) {
  return {{"motor_mass", n.motor_mass},
          {"load_mass", n.load_mass},
          {"rigid_mass", n.rigid_mass},
          {"stiffness", n.stiffness},
          {"resonance_omega", n.resonance},
          {"anti_resonance_omega", n.anti_resonance},
          {"encoder", n.encoder}};
}

LoopAtCompliance loop_at_compliance(const TwoMassNote& n, const control::QuasiRational& loop,
                                    double crossover) {
  return {.gain_at_anti_resonance = std::abs(loop({0.0, n.anti_resonance})),
          .gain_at_resonance = std::abs(loop({0.0, n.resonance})),
          .crossover_ratio = std::isfinite(crossover) ? crossover / n.anti_resonance : NAN};
}

std::string loop_compliance_text(const LoopAtCompliance& at) {
  std::string text = "  compliance       |L| = " + number(at.gain_at_anti_resonance, 3) +
                     " at w_ar, " + number(at.gain_at_resonance, 3) + " at w_r";
  if (std::isfinite(at.crossover_ratio))
    text += "; crossover at " + number(at.crossover_ratio, 3) + " w_ar";
  // |L| << 1 there: the loop barely sees the coupling; near 1: its design does not hold
  return text + " (rigid model)\n";
}

nlohmann::json loop_compliance_json(const LoopAtCompliance& at) {
  return {{"gain_at_anti_resonance", at.gain_at_anti_resonance},
          {"gain_at_resonance", at.gain_at_resonance},
          {"crossover_over_anti_resonance", std::isfinite(at.crossover_ratio)
                                                ? nlohmann::json(at.crossover_ratio)
                                                : nlohmann::json(nullptr)}};
}

}  // namespace sliderlab::app
