#include "control/smith_velocity.h"

namespace sliderlab::control {

SmithVelocityController::SmithVelocityController(const TransferFunction& c0v, double model_mass,
                                                 int model_delay_ticks, double dt)
    : c0v_(c0v, dt), window_(model_delay_ticks), mass_(model_mass), dt_(dt) {}

double SmithVelocityController::step(double v_ref, double v) {
  const double predicted_extra = window_.sum() * dt_ / mass_;
  const double u = mass_ * c0v_.step(v_ref - v - predicted_extra);
  window_.push(u);
  last_u_ = u;
  return u;
}

double SmithVelocityController::condition(double actual) {
  const double change = actual - last_u_;
  window_.replace_newest(actual);
  last_u_ = actual;
  if (change == 0.0 || c0v_.feedthrough() == 0.0) return 0.0;
  const double error_change = change / (mass_ * c0v_.feedthrough());
  c0v_.correct_last_advance(error_change);
  return error_change;  // e = v_ref - v - w: v_ref moves with e
}

void SmithVelocityController::reset() {
  c0v_.reset();
  window_.reset();
  last_u_ = 0;
}

}  // namespace sliderlab::control
