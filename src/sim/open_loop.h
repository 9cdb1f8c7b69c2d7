// Open-loop drive: a force signal of time instead of a controller, the way friction is
// identified on a real rig (break-away ramps, steady-speed Stribeck points).
//
//   t -> [drive] -> u     zero before start; from start on
//   constant  amplitude
//   ramp      amplitude + rate (t - start)
//   sine      amplitude sin(frequency (t - start))
// The force goes through the actuator's delay like any command.
#pragma once

#include <string>

#include "control/cascade.h"

namespace sliderlab::sim {

struct DriveSpec {
  std::string signal = "constant";  // constant | ramp | sine
  double amplitude = 0.0;           // N
  double rate = 0.0;                // N/s
  double frequency = 1.0;           // rad/s
  double start = 0.0;               // s
};

class OpenLoopDrive final : public control::ForceController {
 public:
  // Throws std::invalid_argument naming the signal when it is unknown.
  explicit OpenLoopDrive(DriveSpec spec);
  double force(double t) const;
  double command(const control::Measurement& m) override { return force(m.t); }
  void reset() override {}

  static std::string signals() { return "constant | ramp | sine"; }

 private:
  DriveSpec spec_;
};

}  // namespace sliderlab::sim
