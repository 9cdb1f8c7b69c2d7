#include "control/fixed_compensation.h"

#include <stdexcept>

namespace sliderlab::control {

namespace {

const friction::StaticFrictionLaw& static_law(const friction::FrictionModel* identified) {
  const auto* model = dynamic_cast<const friction::StaticFriction*>(identified);
  if (!model)
    throw std::invalid_argument("fixed compensation needs a static friction law to identify");
  return model->law();
}

}  // namespace

FixedCompensation::FixedCompensation(std::unique_ptr<const friction::FrictionModel> identified,
                                     double error, double dt)
    : identified_(std::move(identified)),
      law_(static_law(identified_.get())),
      scale_(1.0 + error),
      dt_(dt) {}

double FixedCompensation::estimate(double v) const {
  return v == 0.0 ? 0.0 : scale_ * law_.kinetic(v, static_cast<double>(ticks_) * dt_);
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
