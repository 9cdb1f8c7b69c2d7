// Adaptive Coulomb friction observer (thesis 3.4-3.5), modified for the delay (Fig. 3.6).
//
//   (v, u_obs) -> [observer] -> (a_hat, F_hat)
//   z' = g'(v) u_obs / M,   a_hat = z - g(v),   F_hat = a_hat sgn(v)  (0 for |v| < dead band)
//
// u_obs is the controller's force command without F_hat: delayed by Td as it reaches
// the body (the modified observer) or undelayed (the original, Fig. 3.5). In discrete
// time z advances with the secant slope (g(v_k) - g(v_{k-1}))/(v_k - v_{k-1}) instead
// of g'(v): then e_k = e_{k-1} (1 - slope sgn(v) dt/M) holds exactly for Coulomb
// friction, the discrete image of (3.7), and g'(0) = infinity (mu < 1) is harmless.
#pragma once

#include <memory>

#include "control/friction_estimator.h"
#include "control/observer_function.h"

namespace sliderlab::control {

class FrictionObserver final : public FrictionEstimator {
 public:
  // velocity_deadband (m/s): F_hat = 0 while |v| < it (sgn with a dead band, against the
  // chatter of a quantised velocity); 0 is the thesis' sgn(v)
  FrictionObserver(std::unique_ptr<ObserverFunction> g, double model_mass, double dt,
                   double initial_estimate = 0.0, double velocity_deadband = 0.0);

  // Starts at measured velocity v0 with a_hat = the initial estimate.
  void reset(double v0) override;
  // Advances over the last tick: v is measured now, u_obs is the observer's force input
  // that acted over the last tick.
  void update(double v, double u_obs) override;

  double a_hat() const override { return z_ - g_->g(v_); }
  double f_hat() const override;  // a_hat sgn(v)

 private:
  const std::unique_ptr<const ObserverFunction> g_;
  const double mass_;              // model M, kg
  const double dt_;                // s
  const double initial_estimate_;  // a_hat at reset, N
  const double deadband_;          // m/s
  double z_ = 0;                   // N
  double v_ = 0;                   // last measured velocity, m/s
};

}  // namespace sliderlab::control
