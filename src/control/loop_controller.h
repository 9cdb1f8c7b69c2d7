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
};

}  // namespace sliderlab::control
