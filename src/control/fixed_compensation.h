// Fixed friction compensation (section 4.10): a friction law identified off-line with a
// relative error, nothing adapts.
//
//   (v, u_obs) -> [fixed compensation] -> F_hat,   F_hat_k = (1 + error) F_law(v_k, k dt)
//
// v_k is the velocity the observer would be given at tick k (the same FrictionEstimator
// calls), F_law the static law's kinetic force with sgn(0) = 0, so F_hat = 0 at rest; u_obs
// is ignored. The block owns the identified model, so the law lives exactly as long as the
// compensation that evaluates it.
#pragma once

#include <memory>

#include "control/friction_estimator.h"
#include "friction/friction_model.h"

namespace sliderlab::control {

class FixedCompensation final : public FrictionEstimator {
 public:
  // identified: a static law (friction::StaticFriction; a dynamic model has no law of v to
  // identify), else std::invalid_argument; error: e.g. 0.2 for +20 %; dt: tick, s
  FixedCompensation(std::unique_ptr<const friction::FrictionModel> identified, double error,
                    double dt);
  void reset(double v0) override;
  void update(double v, double u_obs) override;
  double a_hat() const override { return f_hat_ == 0.0 ? 0.0 : (f_hat_ > 0 ? f_hat_ : -f_hat_); }
  double f_hat() const override { return f_hat_; }

 private:
  double estimate(double v) const;

  const std::unique_ptr<const friction::FrictionModel> identified_;
  const friction::StaticFrictionLaw& law_;  // identified_'s law
  const double scale_;                      // 1 + error
  const double dt_;                         // s
  long ticks_ = 0;
  double f_hat_ = 0;  // N
};

}  // namespace sliderlab::control
