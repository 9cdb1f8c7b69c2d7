// Smith-predictor position controller (thesis section 3.4).
//
//   (r_p, p) -> [C_p] -> v_cmd,   C_p = C0p / (1 + C0p (1 - T0v(s) e^{-Td s})/s)
//
// T0v is the delay-free velocity loop. This internal model makes the whole loop
// T(s) = C0p/(s + C0p) T0v(s) e^{-Td s}, as the thesis states. The predictor term is
// realised drift-free as (1 - T0v(s))/s (proper and stable since T0v(0) = 1) plus
// T0v(s) applied to the window sum (1 - e^{-Td s})/s of the command.
#pragma once

#include "control/delay_line.h"
#include "control/loop_controller.h"
#include "control/lti_block.h"

namespace sliderlab::control {

class SmithPositionController final : public LoopController {
 public:
  // Throws std::invalid_argument unless T0v is strictly proper with T0v(0) = 1.
  SmithPositionController(const TransferFunction& c0p, const TransferFunction& t0v,
                          int model_delay_ticks, double dt);
  double step(double r_p, double p) override;
  void reset() override;
  // the predictor's models take `actual` as the command they were given
  double condition(double actual) override;

  // (1 - T0v(s))/s with the common root at s = 0 removed
  static TransferFunction one_minus_over_s(const TransferFunction& t0v);

 private:
  LtiBlock c0p_;
  LtiBlock complement_;  // (1 - T0v)/s
  LtiBlock t0v_;         // T0v on the window sum
  DelayLine window_;
  const double dt_;          // s
  double last_command_ = 0;  // m/s
};

}  // namespace sliderlab::control
