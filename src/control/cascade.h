// The hierarchical cascade of the thesis' Fig. 1.1.
//
//   (r_p, p) -> [C_p] -> v_cmd;  v_ref = r_v + v_cmd;  (v_ref, v) -> [C_v] -> u
//
// Without a position loop (velocity control) v_ref = r_v.
#pragma once

#include <memory>

#include "control/loop_controller.h"

namespace sliderlab::control {

struct Measurement {
  double t = 0;    // s
  double p = 0;    // m
  double v = 0;    // m/s
  double r_p = 0;  // m
  double r_v = 0;  // m/s
};

// Anything that turns measurements into a force command (N), once per tick.
class ForceController {
 public:
  virtual ~ForceController() = default;
  virtual double command(const Measurement& m) = 0;
  virtual void reset() = 0;
  // the velocity loop's reference at the last command, m/s (0 where there is none)
  virtual double velocity_reference() const { return 0.0; }
  // anti-windup: the last command took effect only as `actual` (N), see LoopController
  virtual void condition(double actual) { (void)actual; }
};

class Cascade final : public ForceController {
 public:
  // position may be null (velocity control)
  Cascade(std::unique_ptr<LoopController> position, std::unique_ptr<LoopController> velocity);
  double command(const Measurement& m) override;
  void reset() override;
  double velocity_reference() const override { return v_ref_; }
  // the velocity loop re-bases; the position loop takes the command that the velocity
  // loop's corrected reference implies
  void condition(double actual) override;

 private:
  // the loops are fixed at construction; their state is theirs to reset
  const std::unique_ptr<LoopController> position_;
  const std::unique_ptr<LoopController> velocity_;
  double v_ref_ = 0;             // m/s
  double position_command_ = 0;  // the position loop's last output, m/s
};

}  // namespace sliderlab::control
