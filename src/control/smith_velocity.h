// Smith-predictor velocity controller (thesis 3.24).
//
//   (v_ref, v) -> [C_v] -> u,   C_v = M C0v / (1 + C0v (1 - e^{-Td s})/s)
//
// Realised as a loop: u = M C0v(v_ref - v - w), w = (1/M) * integral of u over the last
// Td, kept as a window sum of the last Td/dt outputs (exact for a held force). The
// window holds the previous outputs only, so there is no algebraic loop. M and Td are
// the controller's model of the plant, which may differ from the rig.
#pragma once

#include "control/delay_line.h"
#include "control/loop_controller.h"
#include "control/lti_block.h"

namespace sliderlab::control {

class SmithVelocityController final : public LoopController {
 public:
  // model_delay_ticks = model Td / dt
  SmithVelocityController(const TransferFunction& c0v, double model_mass, int model_delay_ticks,
                          double dt);
  double step(double v_ref, double v) override;
  void reset() override;
  // the window (the model's input) holds `actual`; C0v's state follows the error that
  // gives it when C0v has a direct term
  double condition(double actual) override;

 private:
  LtiBlock c0v_;
  DelayLine window_;
  const double mass_;  // model M, kg
  const double dt_;    // s
  double last_u_ = 0;  // the last command, N
};

}  // namespace sliderlab::control
