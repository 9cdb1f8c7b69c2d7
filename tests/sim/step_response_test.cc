// Friction off, the cascade of section 4.1 must follow its exact closed loop
// T(s) = 3/(s+3) * 1/(s+1) * e^{-0.2 s}, up to the O(dt) of sampling.
#include <gtest/gtest.h>

#include <cmath>

#include "test_support.h"

namespace sliderlab {
namespace {

// unit step response of 3/((s+1)(s+3)) e^{-Td s} by partial fractions:
// 3/(s (s+1)(s+3)) = 1/s - (3/2)/(s+1) + (1/2)/(s+3)
double exact_position(double t, double delay) {
  const double tau = t - delay;
  return tau < 0 ? 0.0 : 1.0 - 1.5 * std::exp(-tau) + 0.5 * std::exp(-3.0 * tau);
}

// unit step response of 1/(s+1) e^{-Td s}
double exact_velocity(double t, double delay) {
  const double tau = t - delay;
  return tau < 0 ? 0.0 : 1.0 - std::exp(-tau);
}

const char* kCascade = R"(
[scenario]
duration = 10
[plant]
mass = 5
delay = 0.2
[friction]
model = none
[observer]
enabled = false
[velocity_loop]
K = 1
[position_loop]
K = 3
[position_reference]
shape = step
)";

double max_position_error(double dt) {
  const auto s = testing::load_scenario(kCascade, {"--scenario.dt=" + std::to_string(dt)});
  const auto result = testing::run(s);
  EXPECT_FALSE(result.diverged);
  double worst = 0;
  for (const auto& row : result.trace.rows)
    worst = std::max(worst, std::abs(row.p - exact_position(row.t, 0.2)));
  return worst;
}

TEST(StepResponse, PositionCascadeMatchesExactClosedLoopWithErrorLinearInDt) {
  const double coarse = max_position_error(1e-3);
  const double fine = max_position_error(5e-4);
  // the bound shrinks linearly with dt: the error is first order in the tick
  EXPECT_LT(coarse, 5.0 * 1e-3) << "coarse " << coarse;
  EXPECT_LT(fine, 5.0 * 5e-4) << "fine " << fine;
  EXPECT_NEAR(coarse / fine, 2.0, 0.3) << coarse << " vs " << fine;
}

TEST(StepResponse, VelocityLoopMatchesFirstOrderWithDelay) {
  const auto s = testing::load_scenario(
      kCascade, {"--controller.mode=velocity", "--velocity_reference.shape=step"});
  const auto result = testing::run(s);
  double worst = 0;
  for (const auto& row : result.trace.rows)
    worst = std::max(worst, std::abs(row.v - exact_velocity(row.t, 0.2)));
  EXPECT_LT(worst, 2e-3);
}

TEST(StepResponse, ModelMismatchBreaksTheExactResponse) {
  // the predictor's model of Td is wrong: the response must differ visibly
  const auto s = testing::load_scenario(kCascade, {"--controller.model_delay=0.1"});
  const auto result = testing::run(s);
  double worst = 0;
  for (const auto& row : result.trace.rows)
    worst = std::max(worst, std::abs(row.p - exact_position(row.t, 0.2)));
  EXPECT_GT(worst, 0.02);
}

}  // namespace
}  // namespace sliderlab
