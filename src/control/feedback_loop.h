// A classical loop controller on the error: the P and PI baselines of sections 4.2, 4.4.
//
//   (reference, measured) -> [scale * C(s)] -> command,   C = P (4.2) or (P s + I)/s (4.8)
//
// scale is M for a velocity loop on the mass-normalised plant (so Pv = 4 gives the poles
// of Kv = 4 on 1/s), 1 on the physical plant 1/(M s) and for the position loop.
#pragma once

#include "control/loop_controller.h"
#include "control/lti_block.h"

namespace sliderlab::control {

class FeedbackLoop final : public LoopController {
 public:
  FeedbackLoop(const TransferFunction& c, double scale, double dt);
  // P (integral = 0) or PI
  static TransferFunction pi(double proportional, double integral);

  double step(double reference, double measured) override {
    last_ = scale_ * c_.step(reference - measured);
    return last_;
  }
  void reset() override {
    c_.reset();
    last_ = 0;
  }
  // back-calculation at the gain that makes it exact: the integrator's state becomes what
  // the error giving `actual` would have left (tracking time constant P/I)
  double condition(double actual) override;

 private:
  LtiBlock c_;
  const double scale_;  // kg on the mass-normalised velocity plant, else 1
  double last_ = 0;     // the last command
};

}  // namespace sliderlab::control
