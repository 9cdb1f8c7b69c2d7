// The actuator's limits: force saturation and slew rate, at the controller's sample.
//
//   force asked (u + F_hat) -> [clamp to +-u_max] -> [|change| <= slew_rate Ts] -> force out
//
// A drive limits the force it is asked for, compensation included: the limiter sees the
// sum u + F_hat (F_hat where it joins the command) and the controller's share of what left
// it is that force less F_hat. It runs once per controller sample, so the slew bound is a
// step of at most slew_rate Ts between held samples; the clamp first, then the slew step
// from the last output (itself within +-u_max), so both bounds hold at once.
#pragma once

#include <limits>

namespace sliderlab::sim {

struct ActuatorLimitSpec {
  double u_max = std::numeric_limits<double>::infinity();      // N, > 0
  double slew_rate = std::numeric_limits<double>::infinity();  // N/s, > 0
  // feed the loops' internal models the command that left the limiter (off: the unlimited
  // command, as a loop that does not know of the limit)
  bool anti_windup = true;
  bool enabled() const;
};

class ActuatorLimiter {
 public:
  // sample_time: the controller's, s
  ActuatorLimiter(const ActuatorLimitSpec& spec, double sample_time);
  // the force that leaves the actuator for the force asked, N; advances the slew state
  double limit(double asked);
  void reset() { last_ = 0.0; }

 private:
  double u_max_;     // N
  double max_step_;  // N per sample
  double last_ = 0;  // the actuator starts at zero force, N
};

}  // namespace sliderlab::sim
