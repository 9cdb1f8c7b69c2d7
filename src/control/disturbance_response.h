// What a pair of loop designs does to a step force: the position's exact response.
//
//   d (N) -> [cascade] -> p (m),   M v' = u(t - Td) + d,   p' = v
//   p/d = (1 - T0v e^{-Td s}) (1 - T0p T0v e^{-Td s}) / (M s^2)
//
// with C_v and C_p in the Smith structures of design.h. Computed exactly at the grid points
// t_k = k dt (matrix exponential of each rational term, realised by state_space.h; dt is
// rounded so that Td is a whole number of steps), so the thesis' integrator design and the
// true-plant design can be compared without simulating the rig: the true-plant design gives
// 1 - T its double zero and the position error integrates to zero.
//
// Siblings: design.h (the designs compared), taylor_series.h (the sensitivity's zero and
// the integral, read from series at s = 0).
#pragma once

#include <vector>

#include "control/design.h"

namespace sliderlab::control {

struct StepDisturbanceResponse {
  double dt = 0;                   // s
  std::vector<double> position;    // p(k dt), m
  double peak = 0;                 // max |p|, m
  double peak_time = 0;            // s
  double iae = 0;                  // integral of |p| over the horizon, m s
  double ise = 0;                  // integral of p^2 over the horizon, m^2 s
  double integral = 0;             // exact integral of p over [0, inf), m s; NaN if p does
                                   // not decay (zero of (1-T_v)(1-T) at 0 of order < 3)
  double final_value = 0;          // p at the horizon, m
  int sensitivity_zero_order = 0;  // order of the zero of 1 - T0p T0v e^{-Td s} at s = 0
};

// velocity.T0 is T0v and position.T0 is T0p (from design_loop or the true-plant design);
// both must carry the same delay. mass in kg, horizon and dt in s. Throws
// util::FieldError blaming "mass", "horizon" or "dt" when one is not finite and > 0, and
// std::invalid_argument for designs with different delays.
StepDisturbanceResponse step_disturbance_response(const LoopDesign& velocity,
                                                  const LoopDesign& position, double mass,
                                                  double horizon, double dt);

// The thesis' position design (ideal inner loop) against the true-plant one for the same
// specs, with the step-disturbance response of each.
struct PositionDesignComparison {
  LoopDesign velocity;
  LoopDesign ideal;       // design_loop(position)
  LoopDesign true_plant;  // design_position_loop_true_plant(position, velocity.T0)
  StepDisturbanceResponse ideal_response;
  StepDisturbanceResponse true_plant_response;
};

PositionDesignComparison compare_position_designs(const LoopDesignSpec& velocity,
                                                  const LoopDesignSpec& position, double mass,
                                                  double horizon = 20.0, double dt = 1e-3);

}  // namespace sliderlab::control
