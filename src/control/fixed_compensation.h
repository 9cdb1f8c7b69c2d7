// Fixed friction compensation (section 4.10): a friction law identified off-line with a
// relative error, F_hat = (1 + error) F_law(v), sgn(0) = 0; nothing adapts.
#pragma once

#include <functional>

#include "control/friction_estimator.h"

namespace sliderlab::control {

class FixedCompensation final : public FrictionEstimator {
 public:
  // law(v, t): the identified kinetic friction at v != 0, N; error: e.g. 0.2 for +20 %
  FixedCompensation(std::function<double(double, double)> law, double error, double dt);
  void reset(double v0) override;
  void update(double v, double u_obs) override;
  double a_hat() const override { return f_hat_ == 0.0 ? 0.0 : (f_hat_ > 0 ? f_hat_ : -f_hat_); }
  double f_hat() const override { return f_hat_; }

 private:
  double estimate(double v) const;
  std::function<double(double, double)> law_;
  double scale_;
  double dt_;
  long ticks_ = 0;
  double f_hat_ = 0;
};

}  // namespace sliderlab::control
