#include "control/smith_position.h"

#include <cmath>
#include <stdexcept>

namespace sliderlab::control {

TransferFunction SmithPositionController::one_minus_over_s(const TransferFunction& t0v) {
  const TransferFunction monic = t0v.normalized();
  const Polynomial difference = monic.den - monic.num;
  const double scale = std::max(1.0, std::abs(monic.den.coefficient(0)));
  if (std::abs(difference.coefficient(0)) > 1e-9 * scale)
    throw std::invalid_argument("position predictor: T0v(0) must be 1, T0v = " + t0v.to_string());
  return {difference.shifted_down(1), monic.den};
}

SmithPositionController::SmithPositionController(const TransferFunction& c0p,
                                                 const TransferFunction& t0v, int model_delay_ticks,
                                                 double dt)
    : c0p_(c0p, dt),
      complement_(one_minus_over_s(t0v), dt),
      t0v_(t0v, dt),
      window_(model_delay_ticks),
      dt_(dt) {
  if (!t0v.is_strictly_proper())
    throw std::invalid_argument("position predictor: T0v must be strictly proper");
}

double SmithPositionController::step(double r_p, double p) {
  // both blocks are strictly proper: their output does not depend on this tick's input
  const double predicted_extra = complement_.output(0.0) + t0v_.output(0.0);
  const double v_cmd = c0p_.step(r_p - p - predicted_extra);
  complement_.advance(v_cmd);
  t0v_.advance(window_.sum() * dt_);
  window_.push(v_cmd);
  last_command_ = v_cmd;
  return v_cmd;
}

double SmithPositionController::condition(double actual) {
  const double change = actual - last_command_;
  window_.replace_newest(actual);
  complement_.correct_last_advance(change);
  last_command_ = actual;
  if (change == 0.0 || c0p_.feedthrough() == 0.0) return 0.0;
  const double error_change = change / c0p_.feedthrough();
  c0p_.correct_last_advance(error_change);
  return error_change;
}

void SmithPositionController::reset() {
  c0p_.reset();
  complement_.reset();
  t0v_.reset();
  window_.reset();
  last_command_ = 0;
}

}  // namespace sliderlab::control
