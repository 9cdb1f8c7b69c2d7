#include "control/friction_observer.h"

#include <cmath>

namespace sliderlab::control {

FrictionObserver::FrictionObserver(std::unique_ptr<ObserverFunction> g, double model_mass,
                                   double dt, double initial_estimate, double velocity_deadband)
    : g_(std::move(g)),
      mass_(model_mass),
      dt_(dt),
      initial_estimate_(initial_estimate),
      deadband_(velocity_deadband) {
  reset(0.0);
}

void FrictionObserver::reset(double v0) {
  v_ = v0;
  z_ = initial_estimate_ + g_->g(v0);
}

void FrictionObserver::update(double v, double u_obs) {
  // a body held at rest over the tick excites nothing: z stays (and g'(0) may be infinite)
  if (v == 0.0 && v_ == 0.0) return;
  const double dv = v - v_;
  // secant slope; the derivative where the velocity did not move
  const double slope = std::abs(dv) > 1e-12 ? (g_->g(v) - g_->g(v_)) / dv : g_->dg(v);
  z_ += slope * dt_ * u_obs / mass_;
  v_ = v;
}

double FrictionObserver::f_hat() const {
  if (v_ == 0.0 || std::abs(v_) < deadband_) return 0.0;
  return v_ > 0 ? a_hat() : -a_hat();
}

}  // namespace sliderlab::control
