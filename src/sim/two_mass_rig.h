// A two-mass rig: the actuator drives a motor body, a spring-damper couples it to a load
// body, each body has its own friction; the encoder reads one of them.
//
//   u -> [motor M_m, friction F_m] <-(k, c)-> [load M_l, friction F_l] -> (p, v) of the
//   encoder's side
//
// The coupling is an explicit force pair, F_c = k (x_l - x_m) + c (v_l - v_m) on the motor
// and -F_c on the load, from the state at the start of the tick, and not a Bullet spring
// constraint (btGeneric6DofSpring2Constraint): the friction hook needs every non-friction
// force on a body before the tick (its stick rule and the dynamic models' implicit tick
// balance exactly that force), and a constraint's force exists only inside Bullet's
// solver, after the hook has run. As an explicit pair under semi-implicit Euler the rig
// is a symplectic scheme per mode: the resonance w_r = sqrt(k (1/M_m + 1/M_l)) comes out
// at 2 asin(w_r dt/2)/dt, stable for w_r dt < 2. The bodies start together, the coupling
// relaxed, and do not collide with each other.
#pragma once

#include <array>

#include "util/enum_codec.h"

namespace sliderlab::sim {

enum class EncoderSide { motor, load };
constexpr std::array<util::EnumName<EncoderSide>, 2> enum_names(EncoderSide) {
  return {{{EncoderSide::motor, "motor"}, {EncoderSide::load, "load"}}};
}

struct TwoMassSpec {
  double load_mass = 0.0;  // M_l, kg; 0: a one-mass rig (no load body)
  double stiffness = 0.0;  // coupling k, N/m, > 0 with a load
  double damping = 0.0;    // coupling c, N s/m, >= 0
  EncoderSide encoder = EncoderSide::motor;
  bool active() const { return load_mass != 0.0; }
};

// Throws util::FieldError("mass" | "stiffness" | "damping") for a value out of range;
// with dt: a coupling too stiff for the tick (w_r dt >= 2, the scheme's stability limit).
void check_two_mass(const TwoMassSpec& spec, double motor_mass, double dt);

// the coupling's force on the motor over a tick, N (the load receives its negative)
double coupling_force(const TwoMassSpec& spec, double x_motor, double v_motor, double x_load,
                      double v_load);

// resonance sqrt(k (1/M_m + 1/M_l)) and anti-resonance sqrt(k/M_l) of the undamped
// coupling, rad/s: the motor's force-to-position response peaks and vanishes there
double resonance(const TwoMassSpec& spec, double motor_mass);
double anti_resonance(const TwoMassSpec& spec);

}  // namespace sliderlab::sim
