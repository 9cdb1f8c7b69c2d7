// What the loop asks of a friction estimate: advance over each tick, give F_hat.
//
//   (v, u_obs) -> [estimator] -> F_hat
//
// The adaptive observer (friction_observer.h) and fixed model-based compensation
// (section 4.10) both fit.
#pragma once

namespace sliderlab::control {

class FrictionEstimator {
 public:
  virtual ~FrictionEstimator() = default;
  // starts at measured velocity v0
  virtual void reset(double v0) = 0;
  // v measured now; u_obs the observer's force input over the last tick, N
  virtual void update(double v, double u_obs) = 0;
  virtual double a_hat() const = 0;  // estimated Coulomb level, N
  virtual double f_hat() const = 0;  // estimated friction force, N
};

}  // namespace sliderlab::control
