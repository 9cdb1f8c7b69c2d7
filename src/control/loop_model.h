// The loops of the cascade as the controllers realise them: L = num/den, with den the
// open-loop characteristic function (its zeros are the realisation's open-loop modes).
//
//   L(s) = num(s)/den(s),   closed loop: Delta(s) = den(s) + num(s)   (zeros: closed-loop modes)
//
// den is the product of every block's own characteristic function (controller states,
// predictor blocks, the plant's integrators), written as a quasi-polynomial. The builders
// below derive num and den from how the controllers are realised (smith_velocity.h,
// smith_position.h, feedback_loop.h) rather than by clearing the denominators of 1 + L:
// clearing them blindly keeps factors that are no modes (a factor s from (1 - e^{-Td s})/s,
// the controller denominator d_p inside C_p) and can invent unstable roots (C0v's pole at
// 0.8 in section 4.5) or hide real ones. A stable block that L cancels (the predictor's copy
// of T0v) is kept as hidden_modes.
//
// see also: stability_verdict.h (the verdict on these loops), margins.h,
// frequency_response.h, zero_count.h, quasi_polynomial.h
#pragma once

#include <string>

#include "control/polynomial.h"
#include "control/quasi_polynomial.h"
#include "control/transfer_function.h"

namespace sliderlab::control {

// One loop of the cascade, as realised.
struct LoopModel {
  std::string name;
  QuasiPolynomial num;           // L = num/den
  QuasiPolynomial den;           // open-loop characteristic function (zeros: modes)
  Polynomial hidden_modes{1.0};  // closed-loop modes that L cancels (stable blocks)
  std::string description;       // e.g. "L_v = C_v P"

  QuasiRational loop() const { return {num, den}; }
  QuasiPolynomial characteristic() const { return (den + num).pruned(); }
  // the same loop with its gain multiplied by k (num * k)
  LoopModel with_gain(double k) const;
};

// Plant and the controller's model of it; no defaults here (the scenario states them).
// The plant's velocity response to force is e^{-Td s} H(s) / (M s): H = 1 for a rigid
// body; a compliant one (two_mass_compliance) has H(0) = 1 and its resonance in H. The
// controllers' model is always the rigid e^{-Td^ s} / (M^ s).
struct PlantModel {
  double mass = 0;                 // M, kg
  double delay = 0;                // Td, s
  double model_mass = 0;           // M^, kg
  double model_delay = 0;          // Td^, s
  Polynomial compliance_num{1.0};  // H = compliance_num / compliance_den
  Polynomial compliance_den{1.0};
};

// H(s) of a motor M_m and a load M_l coupled by a spring k and damper c, force on the
// motor, velocity read on the motor (collocated) or on the load: with the reduced mass
// m = M_m M_l / (M_m + M_l), H = (M_l s^2 + c s + k) / (m s^2 + c s + k) on the motor,
// (c s + k) / (m s^2 + c s + k) on the load; both tend to 1 as k grows.
void set_two_mass_compliance(PlantModel& plant, double motor_mass, double load_mass,
                             double stiffness, double damping, bool encoder_on_load);

// Smith velocity loop: u = M^ C0v (v_ref - v - w), w = (1 - e^{-Td^ s})/(M^ s) u, plant
// e^{-Td s}/(M s). With C0v = n/d: den = d s + n (1 - e^{-Td^ s}) (plant integrator times
// the controller's d + n (1 - e^{-Td^ s})/s), num = (M^/M) n e^{-Td s}.
LoopModel smith_velocity_loop(const TransferFunction& c0v, const PlantModel& plant);
// Smith position loop around the closed Smith velocity loop: v_cmd = C0p (r - p - w_p),
// w_p = (1 - T0v)/s v_cmd + T0v (1 - e^{-Td^ s})/s v_cmd, p = v/s. With C0p = n_p/d_p,
// T0v = t_n/t_d and Delta_v the velocity loop's characteristic:
// den = (d_p t_d s + n_p (t_d - t_n e^{-Td^ s})) Delta_v, num = (M^/M) n_p t_d n_v e^{-Td s};
// the predictor's second copy of T0v's dynamics, t_d, is a hidden mode.
LoopModel smith_position_loop(const TransferFunction& c0p, const TransferFunction& c0v,
                              const TransferFunction& t0v, const PlantModel& plant);
// Classical velocity loop: u = scale C_v(v_ref - v); den = d_v M s, num = scale n_v e^{-Td s}.
LoopModel classical_velocity_loop(const TransferFunction& cv, double scale,
                                  const PlantModel& plant);
// Classical position loop around the closed velocity loop: L_p = C_p T_v / s.
LoopModel classical_position_loop(const TransferFunction& cp, const TransferFunction& cv,
                                  double scale, const PlantModel& plant);
// The cascade broken at the force command (position loop closed): L_u = C_v P (1 + C_p/s).
// Its gain margin is the factor on the velocity gain at which the cascade loses stability.
LoopModel classical_actuator_loop(const TransferFunction& cp, const TransferFunction& cv,
                                  double scale, const PlantModel& plant);

}  // namespace sliderlab::control
