// The implicit tick solve against closed forms.
#include "friction/implicit_tick.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace sliderlab::friction {
namespace {

FrictionInput input(double v, double applied, double mass, double dt) {
  FrictionInput in;
  in.v = v;
  in.applied_force = applied;
  in.mass = mass;
  in.dt = dt;
  return in;
}

TEST(ImplicitTick, ForceIndependentOfVelocityGivesTheExplicitStep) {
  const FrictionInput in = input(0.3, 2.0, 5.0, 1e-3);
  const double v1 = implicit_end_velocity(in, [](double) { return 5.0; });
  EXPECT_DOUBLE_EQ(v1, 0.3 + 1e-3 * (2.0 - 5.0) / 5.0);
}

TEST(ImplicitTick, SpringDamperIsBackwardEuler) {
  // f(v1) = k (x + dt v1) + c v1: M (v1 - v) = dt (Fa - k x - (k dt + c) v1)
  for (double k : {1e3, 1e6, 1e9})
    for (double c : {0.0, 1e3}) {
      const double x = 1e-6, mass = 0.05;
      const FrictionInput in = input(-0.01, 4.0, mass, 1e-3);
      const double v1 =
          implicit_end_velocity(in, [&](double v) { return k * (x + in.dt * v) + c * v; });
      const double exact =
          (mass * in.v + in.dt * (in.applied_force - k * x)) / (mass + in.dt * (k * in.dt + c));
      EXPECT_NEAR(v1, exact, 1e-14 * std::max(1.0, std::abs(exact))) << k << " " << c;
    }
}

TEST(ImplicitTick, NonlinearForceBalances) {
  // a saturating force, steep near 0 (like a bristle) plus negative slope (like Stribeck)
  const FrictionInput in = input(1e-3, 5.5, 5.0, 1e-3);
  const auto f = [](double v) { return 6 * std::tanh(v / 1e-6) - 0.5 * v; };
  const double v1 = implicit_end_velocity(in, f);
  const double residual = in.mass * (v1 - in.v) - in.dt * (in.applied_force - f(v1));
  EXPECT_LT(std::abs(residual), 1e-15);
}

TEST(ImplicitTick, KinematicDriveKeepsTheVelocity) {
  const FrictionInput in = input(0.7, 3.0, std::numeric_limits<double>::infinity(), 1e-3);
  EXPECT_EQ(implicit_end_velocity(in, [](double v) { return 1e9 * v; }), 0.7);
}

}  // namespace
}  // namespace sliderlab::friction
