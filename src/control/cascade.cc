#include "control/cascade.h"

#include <stdexcept>

namespace sliderlab::control {

Cascade::Cascade(std::unique_ptr<LoopController> position, std::unique_ptr<LoopController> velocity)
    : position_(std::move(position)), velocity_(std::move(velocity)) {
  if (!velocity_) throw std::invalid_argument("Cascade: a velocity loop is required");
}

double Cascade::command(const Measurement& m) {
  position_command_ = position_ ? position_->step(m.r_p, m.p) : 0.0;
  v_ref_ = m.r_v + position_command_;
  return velocity_->step(v_ref_, m.v);
}

void Cascade::condition(double actual) {
  const double reference_change = velocity_->condition(actual);
  if (!position_ || reference_change == 0.0) return;
  position_command_ += reference_change;
  position_->condition(position_command_);
}

void Cascade::reset() {
  if (position_) position_->reset();
  velocity_->reset();
  v_ref_ = 0;
  position_command_ = 0;
}

}  // namespace sliderlab::control
