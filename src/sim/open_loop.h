// Open-loop drive: a force signal of time instead of a controller, the way friction is
// identified on a real rig (break-away ramps, steady-speed Stribeck points).
//
//   t -> [drive] -> u     zero before start; from start on
//   constant  amplitude
//   ramp      amplitude + rate (t - start)
//   sine      amplitude sin(frequency (t - start))
// The force goes through the actuator's delay like any command.
#pragma once

#include <array>

#include "control/cascade.h"
#include "util/enum_codec.h"

namespace sliderlab::sim {

enum class DriveSignal { constant, ramp, sine };
constexpr std::array<util::EnumName<DriveSignal>, 3> enum_names(DriveSignal) {
  return {{{DriveSignal::constant, "constant"},
           {DriveSignal::ramp, "ramp"},
           {DriveSignal::sine, "sine"}}};
}

struct DriveSpec {
  DriveSignal signal = DriveSignal::constant;
  double amplitude = 0.0;  // N
  double rate = 0.0;       // N/s
  double frequency = 1.0;  // rad/s
  double start = 0.0;      // s
};

class OpenLoopDrive final : public control::ForceController {
 public:
  explicit OpenLoopDrive(DriveSpec spec) : spec_(spec) {}
  double force(double t) const;
  double command(const control::Measurement& m) override { return force(m.t); }
  void reset() override {}

 private:
  DriveSpec spec_;
};

}  // namespace sliderlab::sim
