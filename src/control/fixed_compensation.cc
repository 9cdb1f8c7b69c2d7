#include "control/fixed_compensation.h"

namespace sliderlab::control {

FixedCompensation::FixedCompensation(std::function<double(double, double)> law, double error,
                                     double dt)
    : law_(std::move(law)), scale_(1.0 + error), dt_(dt) {}

double FixedCompensation::estimate(double v) const {
  return v == 0.0 ? 0.0 : scale_ * law_(v, static_cast<double>(ticks_) * dt_);
}

void FixedCompensation::reset(double v0) {
  ticks_ = 0;
  f_hat_ = estimate(v0);
}

void FixedCompensation::update(double v, double /*u_obs*/) {
  ++ticks_;
  f_hat_ = estimate(v);
}

}  // namespace sliderlab::control
