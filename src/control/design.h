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
  // sine_disturbance (needs wd); "step" alone is plain step tracking.
  // Throws std::invalid_argument naming the bad term.
  static DesignObjective parse(const std::string& text, std::optional<double> wd);
  std::string to_string() const;
  int condition_count() const;  // interpolation conditions beyond T(0) = 1
};

struct LoopDesignSpec {
  double K = 1.0;      // double pole of T0 at s = -K, 1/s
  double delay = 0.0;  // Td the design accounts for, s
  DesignObjective objective;
  // free parameters of denQ = s^n + alpha[0] s^{n-1} + ... + alpha[n-1], n = conditions - 1
  // (the thesis' alpha4, alpha5)
  std::vector<double> q_denominator;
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
};

// Throws std::invalid_argument on an unsolvable or ill-posed spec (K <= 0, wrong number
// of free poles, unstable denQ, ...).
LoopDesign design_loop(const LoopDesignSpec& spec);

}  // namespace sliderlab::control
