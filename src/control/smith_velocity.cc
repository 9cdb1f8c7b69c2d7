#include "control/smith_velocity.h"

namespace sliderlab::control {

SmithVelocityController::SmithVelocityController(const TransferFunction& c0v, double model_mass,
                                                 int model_delay_ticks, double dt)
    : c0v_(c0v, dt), window_(model_delay_ticks), mass_(model_mass), dt_(dt) {}

double SmithVelocityController::step(double v_ref, double v) {
  const double predicted_extra = window_.sum() * dt_ / mass_;
  const double u = mass_ * c0v_.step(v_ref - v - predicted_extra);
  window_.push(u);
  return u;
}

void SmithVelocityController::reset() {
  c0v_.reset();
  window_.reset();
}

}  // namespace sliderlab::control
