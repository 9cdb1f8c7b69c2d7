#include "control/cascade.h"

#include <stdexcept>

namespace sliderlab::control {

Cascade::Cascade(std::unique_ptr<LoopController> position, std::unique_ptr<LoopController> velocity)
    : position_(std::move(position)), velocity_(std::move(velocity)) {
  if (!velocity_) throw std::invalid_argument("Cascade: a velocity loop is required");
}

double Cascade::command(const Measurement& m) {
  v_ref_ = m.r_v + (position_ ? position_->step(m.r_p, m.p) : 0.0);
  return velocity_->step(v_ref_, m.v);
}

void Cascade::reset() {
  if (position_) position_->reset();
  velocity_->reset();
  v_ref_ = 0;
}

}  // namespace sliderlab::control
