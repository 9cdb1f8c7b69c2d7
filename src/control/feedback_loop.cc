#include "control/feedback_loop.h"

namespace sliderlab::control {

FeedbackLoop::FeedbackLoop(const TransferFunction& c, double scale, double dt)
    : c_(c, dt), scale_(scale) {}

double FeedbackLoop::condition(double actual) {
  const double change = actual - last_;
  last_ = actual;
  if (change == 0.0 || c_.feedthrough() == 0.0) return 0.0;
  const double error_change = change / (scale_ * c_.feedthrough());
  c_.correct_last_advance(error_change);
  return error_change;
}

TransferFunction FeedbackLoop::pi(double proportional, double integral) {
  if (integral == 0.0) return TransferFunction::gain(proportional);
  return TransferFunction::from_descending({proportional, integral}, {1.0, 0.0});
}

}  // namespace sliderlab::control
