// Smith-predictor internal controllers by controller parametrisation (thesis appendix A).
//
// Plant seen by the internal controller: the integrator 1/s (mass normalised), with the
// transport delay Td outside the predictor. With N = 1/(s+K), D = s/(s+K), X = K, Y = 1
// every stabilising internal controller gives the delay-free closed loop
//   T0(s) = (K (s+K) denQ + s numQ) / ((s+K)^2 denQ),   T(s) = T0(s) e^{-Td s},
//   C0(s) = s T0 / (1 - T0),
// for a proper stable Q = numQ/denQ. The objective fixes interpolation conditions:
//   step tracking               T(0) = 1 (always met)
//   ramp tracking               1 - T0 has a double zero at 0 (output tracks r(t - Td))
//   constant disturbance        1 - T has a double zero at 0
//   ramp disturbance            1 - T has a triple zero at 0
//   sinusoidal disturbance wd   T(j wd) = 1
// numQ has as many coefficients as there are conditions; denQ's roots are free.
// T0 is affine in numQ, so every condition is one (or, at j wd, two) linear equations:
// the derivative conditions come from the Taylor series of T0's basis functions times that
// of e^{-Td s}, the sinusoid from the exact value at j wd. Since 1 - T0 = s((s+K) denQ -
// numQ)/((s+K)^2 denQ), the root s = 0 cancels exactly: C0 = numT0 / ((s+K) denQ - numQ).
// With no condition (Q = 0) the factor s + K cancels too: T0 = K/(s+K), C0 = K (3.26).
// Ramp tracking (T0'(0) = 0) and constant rejection (T0'(0) = Td) conflict unless Td = 0,
// where they coincide; either way the system is singular and the design throws.
//
// Siblings: taylor_series.h (the series the conditions are written in),
// disturbance_response.h (what a pair of these designs does to a step force),
// state_space.h (the realisation the controller blocks and the responses share).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "control/transfer_function.h"

namespace sliderlab::control {

struct DesignObjective {
  bool ramp_tracking = false;
  bool reject_constant = false;
  bool reject_ramp = false;
  std::optional<double> reject_sine_frequency;  // wd, rad/s

  // '+'-joined terms: step | ramp | constant_disturbance | ramp_disturbance |
  // sine_disturbance (needs wd > 0); "step" alone is plain step tracking. "ramp" is ramp
  // tracking and implies nothing else; ramp_disturbance implies constant_disturbance (a
  // triple zero contains the double one). wd is ignored without sine_disturbance.
  // Throws util::FieldError blaming "objective" (naming the bad term) or "wd".
  static DesignObjective parse(const std::string& text, std::optional<double> wd);
  // canonical '+'-joined text that parse() reads back ("step" when nothing is set)
  std::string to_string() const;
  int condition_count() const;  // interpolation conditions beyond T(0) = 1
  bool operator==(const DesignObjective&) const = default;
};

struct LoopDesignSpec {
  double K = 1.0;      // double pole of T0 at s = -K, 1/s
  double delay = 0.0;  // Td the design accounts for, s
  DesignObjective objective;
  // free parameters of denQ = s^n + alpha[0] s^{n-1} + ... + alpha[n-1], n = conditions - 1
  // (the thesis' alpha4, alpha5)
  std::vector<double> q_denominator;
  bool operator==(const LoopDesignSpec&) const = default;  // every field: a design's inputs
};

struct InterpolationResidual {
  std::string condition;  // e.g. "d/ds (1 - T)(0) = 0"
  double residual = 0;
};

struct LoopDesign {
  TransferFunction Q;
  TransferFunction C0;  // internal controller
  TransferFunction T0;  // delay-free closed loop; T = T0 e^{-Td s}
  double delay = 0;
  std::vector<InterpolationResidual> residuals;
  // Delay-free inner loop the conditions were imposed through: 1 for the integrator plant,
  // T0v for design_position_loop_true_plant. The conditions hold for T0 * inner * e^{-Td s}.
  TransferFunction inner = TransferFunction::gain(1.0);
};

// Throws util::FieldError (a std::invalid_argument) naming the parameter it blames on an
// unsolvable or ill-posed spec: "K" (K <= 0), "delay" (Td < 0), "wd" (wd <= 0), "alpha4",
// "alpha5", ... (a missing or superfluous free pole, an unstable denQ), "objective"
// (conflicting or dependent conditions); any of them when not finite.
LoopDesign design_loop(const LoopDesignSpec& spec);

// Position loop designed against its true plant P(s) = T0v(s) e^{-Td s}/s instead of the
// ideal integrator (the thesis assumes T0v = 1 when it designs C0p).
//
// Derivation: factor T0v/s over stable functions as N = T0v/(s+K), D = s/(s+K). N(0) = 1/K,
// so X = K solves the Bezout identity at D's zero, and Y = (1 - N X)/D = 1 + K (1 - T0v)/s
// is stable and proper because T0v(0) = 1. All stabilising controllers of the delay-free
// plant give the closed loop
//   N (X + D Q) = T0v(s) * (K (s+K) denQ + s numQ) / ((s+K)^2 denQ) = T0v(s) * T0(s),
// i.e. the same T0 family as for the integrator, multiplied by T0v. So the true-plant design
// only changes which Q is chosen: the conditions are imposed on T = T0v T0 e^{-Td s}
// (e.g. constant disturbance: T0'(0) = Td - T0v'(0) instead of Td). The returned C0 =
// s T0/(1 - T0) plugs unchanged into C_p = C0/(1 + C0 (1 - T0v e^{-Td s})/s), whose closed
// loop is T0 T0v e^{-Td s}; the classical Smith predictor with model T0v/s and internal
// controller s T0/(1 - T0v T0) gives the same loop. Step-only (Q = 0) and ramp tracking
// with a ramp-designed velocity loop (T0v'(0) = 0) reproduce the thesis' design exactly.
// T0v must be proper, stable and have T0v(0) = 1 (else std::invalid_argument, blaming no
// field: T0v is designed, not given). The result's T0 is the position factor
// (inner = T0v); its residuals are those of the full loop T0 T0v e^{-Td s}.
LoopDesign design_position_loop_true_plant(const LoopDesignSpec& spec, const TransferFunction& T0v);

}  // namespace sliderlab::control
