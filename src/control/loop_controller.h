// One loop of the cascade: a reference and a measurement in, a command out.
//
//   (reference, measured) -> [loop controller] -> command
//
// The velocity loop commands force (N); the position loop commands velocity (m/s).
#pragma once

namespace sliderlab::control {

class LoopController {
 public:
  virtual ~LoopController() = default;
  // called once per tick, in tick order
  virtual double step(double reference, double measured) = 0;
  virtual void reset() = 0;
  // Anti-windup: the last step's command took effect only as `actual` (an actuator
  // limit). The loop re-bases its state as if its input had been the one that gives
  // `actual` and returns how much its reference would have had to change for that (the
  // outer loop's own correction); 0 where its command does not depend on the input now.
  virtual double condition(double actual) {
    (void)actual;
    return 0.0;
  }
};

}  // namespace sliderlab::control
