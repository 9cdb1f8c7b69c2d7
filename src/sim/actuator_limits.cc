#include "sim/actuator_limits.h"

#include <algorithm>
#include <cmath>

namespace sliderlab::sim {

bool ActuatorLimitSpec::enabled() const {
  return std::isfinite(u_max) || std::isfinite(slew_rate);
}

ActuatorLimiter::ActuatorLimiter(const ActuatorLimitSpec& spec, double sample_time)
    : u_max_(spec.u_max), max_step_(spec.slew_rate * sample_time) {}

double ActuatorLimiter::limit(double asked) {
  const double saturated = std::clamp(asked, -u_max_, u_max_);
  const double change = saturated - last_;
  // within the slew bound the output is the saturated force itself, to the bit
  if (std::abs(change) <= max_step_)
    last_ = saturated;
  else
    last_ += change > 0 ? max_step_ : -max_step_;
  return last_;
}

}  // namespace sliderlab::sim
