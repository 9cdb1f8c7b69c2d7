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
  return v_cmd;
}

void SmithPositionController::reset() {
  c0p_.reset();
  complement_.reset();
  t0v_.reset();
  window_.reset();
}

}  // namespace sliderlab::control
