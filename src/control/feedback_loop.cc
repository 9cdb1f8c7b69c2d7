#include "control/feedback_loop.h"

namespace sliderlab::control {

FeedbackLoop::FeedbackLoop(const TransferFunction& c, double scale, double dt)
    : c_(c, dt), scale_(scale) {}

TransferFunction FeedbackLoop::pi(double proportional, double integral) {
  if (integral == 0.0) return TransferFunction::gain(proportional);
  return TransferFunction::from_descending({proportional, integral}, {1.0, 0.0});
}

}  // namespace sliderlab::control
