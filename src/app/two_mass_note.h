// What `design` and `analyze` assume on a two-mass rig, and where that stops holding.
//
//   Scenario (load.*) -> the rigid-body model M = M_m + M_l the designs and analyze's
//     plant use -> resonance w_r = sqrt(k (M_m + M_l) / (M_m M_l)) and anti-resonance
//     w_ar = sqrt(k / M_l) of the coupling, which that model leaves out
//   a loop's L(s) on the rigid model -> |L(j w_ar)|, |L(j w_r)| and crossover / w_ar
//
// The designs know one body: below w_ar the two masses move as one and the model holds;
// near w_ar (the motor's response vanishes: the load swings against a still motor) and w_r
// (it peaks) it does not. A loop whose gain is small there barely sees the compliance; one
// whose crossover reaches w_ar is designed on a plant it does not have.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "control/quasi_polynomial.h"
#include "scenario/scenario.h"

namespace sliderlab::app {

struct TwoMassNote {
  double motor_mass = 0;      // M_m, kg
  double load_mass = 0;       // M_l, kg
  double rigid_mass = 0;      // M_m + M_l, kg
  double stiffness = 0;       // k, N/m
  double resonance = 0;       // w_r, rad/s
  double anti_resonance = 0;  // w_ar, rad/s
  std::string encoder;        // "motor" or "load"
};

// nullopt on a one-mass rig
std::optional<TwoMassNote> two_mass_note(const scenario::Scenario& s);
// the lines printed ahead of the loops, each ending in '\n'
std::string two_mass_text(const TwoMassNote& note);
nlohmann::json two_mass_json(const TwoMassNote& note);

// one loop of the rigid model at the coupling's frequencies; crossover in rad/s (NaN: none)
struct LoopAtCompliance {
  double gain_at_anti_resonance = 0;  // |L(j w_ar)|
  double gain_at_resonance = 0;       // |L(j w_r)|
  double crossover_ratio = 0;         // crossover / w_ar (NaN without a crossover)
};
LoopAtCompliance loop_at_compliance(const TwoMassNote& note, const control::QuasiRational& loop,
                                    double crossover);
// analyze's line for it, ending in '\n'
std::string loop_compliance_text(const LoopAtCompliance& at);
nlohmann::json loop_compliance_json(const LoopAtCompliance& at);

}  // namespace sliderlab::app
