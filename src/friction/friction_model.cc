#include "friction/friction_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace sliderlab::friction {

StaticFriction::StaticFriction(std::unique_ptr<StaticFrictionLaw> law, ZeroSpeedMode mode,
                               double rest_band)
    : law_(std::move(law)), mode_(mode), rest_band_(rest_band) {}

double StaticFriction::force(const FrictionInput& in) {
  holding_ = false;
  if (mode_ == ZeroSpeedMode::naive) {
    return in.v == 0.0 ? law_->at_zero(in.t) : law_->kinetic(in.v, in.t);
  }
  const double breakaway = law_->breakaway(in.t);
  if (!std::isfinite(in.mass)) {
    if (in.v != 0.0) return law_->kinetic(in.v, in.t);
    return std::clamp(in.applied_force, -breakaway, breakaway);
  }
  const double f_stick = in.mass * in.v / in.dt + in.applied_force;
  const bool in_band = std::abs(in.v) < rest_band_;
  if (!in_band) {
    const double f_kinetic = law_->kinetic(in.v, in.t);
    const double v_next = in.v + in.dt * (in.applied_force - f_kinetic) / in.mass;
    // no zero crossing within the tick: plain sliding
    if (std::signbit(v_next) == std::signbit(in.v) && v_next != 0.0) return f_kinetic;
  }
  if (std::abs(f_stick) <= breakaway) {
    holding_ = true;
    return f_stick;
  }
  // break-away: slide off in the direction the net force pushes
  const double direction = f_stick > 0 ? 1.0 : -1.0;
  return law_->kinetic(direction * std::numeric_limits<double>::min(), in.t);
}

}  // namespace sliderlab::friction
