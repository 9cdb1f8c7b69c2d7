// Fixed compensation (section 4.10) alone: the estimate is (1 + e) times the identified
// law's kinetic force at the velocity and tick time the observer would be given, zero at
// rest, whatever the force input; it owns the model it was given.
#include "control/fixed_compensation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include "friction/registry.h"

namespace sliderlab::control {
namespace {

// a product and a sum of exact inputs, and one exp: rounding only
constexpr double kRounding = 1e-12;
constexpr double kDt = 1e-3;  // s

// the thesis law (4.1) with a time-varying Coulomb level b1 = 5 + t, evaluated here
// independently of the friction library: F = (b1 + b2 e^{-lambda |v|} + b3 |v|) sgn(v),
// sgn(0) = 0
double thesis_law(double v, double t) {
  if (v == 0.0) return 0.0;
  const double b1 = 5.0 + t, b2 = 1.0, b3 = 1.0, lambda = 1.0;
  const double speed = std::abs(v);
  return std::copysign(b1 + b2 * std::exp(-lambda * speed) + b3 * speed, v);
}

std::unique_ptr<const friction::FrictionModel> identified_thesis_model() {
  friction::ParameterValues values;
  values.set("b1", friction::Coefficient::parse("5 + t"));
  return friction::make_model(*friction::find_model("thesis"), values,
                              friction::ZeroSpeedMode::naive);
}

TEST(FixedCompensation, InitialEstimateIsTheScaledLawAtTheInitialVelocity) {
  FixedCompensation exact(identified_thesis_model(), 0.0, kDt);
  exact.reset(0.4);
  EXPECT_NEAR(exact.f_hat(), thesis_law(0.4, 0.0), kRounding);
  EXPECT_NEAR(exact.a_hat(), std::abs(thesis_law(0.4, 0.0)), kRounding);
  // at rest sgn(0) = 0: nothing to compensate
  exact.reset(0.0);
  EXPECT_EQ(exact.f_hat(), 0.0);
  EXPECT_EQ(exact.a_hat(), 0.0);
}

// Driven as the loop drives an observer (reset at tick 0, one update per tick with the
// velocity measured then), with a 20 % identification error: tick k gives
// 1.2 F(v_k, k dt), for either sign of v, and the force input changes nothing.
TEST(FixedCompensation, EstimateFollowsTheLawScaledByTheErrorTickByTick) {
  const double error = 0.2;
  FixedCompensation fixed(identified_thesis_model(), error, kDt);
  const std::vector<double> velocities = {0.3, 0.25, 0.0, -0.1, -0.7, 1.5, 2.0, -2.0};
  fixed.reset(velocities.front());
  for (int pass = 0; pass < 2; ++pass) {
    // a second pass after reset starts the time base again
    if (pass == 1) fixed.reset(velocities.front());
    for (size_t k = 1; k < velocities.size(); ++k) {
      const double v = velocities[k];
      fixed.update(v, 1e3 * static_cast<double>(k));  // u_obs is not used
      const double expected = (1.0 + error) * thesis_law(v, static_cast<double>(k) * kDt);
      EXPECT_NEAR(fixed.f_hat(), expected, kRounding) << "tick " << k;
      EXPECT_NEAR(fixed.a_hat(), std::abs(expected), kRounding) << "tick " << k;
    }
  }
}

// The time argument is the tick count times dt: after 1000 ticks of 1 ms the Coulomb level
// has grown by exactly 1 N.
TEST(FixedCompensation, TimeBaseIsTicksTimesDt) {
  FixedCompensation fixed(identified_thesis_model(), -0.5, kDt);
  fixed.reset(1.0);
  for (int k = 1; k <= 1000; ++k) fixed.update(1.0, 0.0);
  // (1 - 0.5) (b1(1 s) + b2 e^{-1} + b3 * 1) with b1(1 s) = 6 N
  EXPECT_NEAR(fixed.f_hat(), 0.5 * (6.0 + std::exp(-1.0) + 1.0), kRounding);
}

TEST(FixedCompensation, RejectsModelsWithoutAStaticLaw) {
  EXPECT_THROW(FixedCompensation(friction::make_model(*friction::find_model("dahl"), {},
                                                      friction::ZeroSpeedMode::naive),
                                 0.0, kDt),
               std::invalid_argument);
  EXPECT_THROW(FixedCompensation(nullptr, 0.0, kDt), std::invalid_argument);
}

}  // namespace
}  // namespace sliderlab::control
