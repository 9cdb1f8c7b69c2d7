// The Smith velocity controller alone, then in one loop with an exact discrete plant.
//
// Index convention (from smith_velocity.cc and delay_line.h): at tick k the controller
// reads v_k and returns u_k = M C0v(v_ref - v_k - w_k), with w_k = (dt/M)(u_{k-N} + ... +
// u_{k-1}) the window of its N previous outputs. The plant applies u_{k-N} over tick k:
// v_{k+1} = v_k + dt u_{k-N}/M (u_j = 0 for j < 0). Then y_k = v_k + w_k =
// (dt/M)(u_0 + ... + u_{k-1}) is the delay-free plant, and with C0v = K (the step
// design) y_{k+1} = y_k + K dt (1 - y_k), so y_k = 1 - (1 - K dt)^k and
// v_k = y_{k-N}: v_k = 1 - (1 - K dt)^{k-N} for k >= N, and v_k = 0 for k <= N.
#include "control/smith_velocity.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "control/delay_line.h"

namespace sliderlab::control {
namespace {

constexpr double kMass = 5.0;  // kg
constexpr double kDt = 1e-3;   // s
constexpr double kGain = 1.0;  // K of C0v = K, 1/s
// rounding of a few thousand ticks of sums of terms of order one
constexpr double kRounding = 1e-14;

SmithVelocityController step_design(int delay_ticks) {
  return SmithVelocityController(TransferFunction::gain(kGain), kMass, delay_ticks, kDt);
}

// v_0 .. v_{ticks-1} of the loop closed on the delay line and v += dt u / M, unit step
std::vector<double> closed_loop_velocity(int delay_ticks, int ticks) {
  SmithVelocityController controller = step_design(delay_ticks);
  DelayLine actuator(delay_ticks);
  std::vector<double> v(static_cast<size_t>(ticks));
  double velocity = 0;
  for (int k = 0; k < ticks; ++k) {
    v[static_cast<size_t>(k)] = velocity;
    const double u = controller.step(1.0, velocity);
    velocity += kDt * actuator.push(u) / kMass;
  }
  return v;
}

TEST(SmithVelocity, StartsAtRestWithAnEmptyWindow) {
  SmithVelocityController controller = step_design(200);
  EXPECT_EQ(controller.step(0.0, 0.0), 0.0);
}

TEST(SmithVelocity, FirstOutputIsMassTimesC0vOfTheError) {
  // nothing in the window yet: u_0 = M K (v_ref - v)
  SmithVelocityController controller = step_design(200);
  EXPECT_DOUBLE_EQ(controller.step(1.5, 0.25), kMass * kGain * 1.25);
}

TEST(SmithVelocity, UpdateSubtractsThePredictedVelocityOfTheWindow) {
  // u_1 = M K (e - dt u_0 / M): the window now holds u_0
  SmithVelocityController controller = step_design(200);
  const double u0 = controller.step(1.0, 0.0);
  EXPECT_DOUBLE_EQ(controller.step(1.0, 0.0), kMass * kGain * (1.0 - kDt * u0 / kMass));
}

TEST(SmithVelocity, WindowForgetsOutputsOlderThanTheModelDelay) {
  // with N = 2, u_0 leaves the window at tick 3
  SmithVelocityController controller = step_design(2);
  const double u0 = controller.step(1.0, 0.0);
  const double u1 = controller.step(0.0, 0.0);
  const double u2 = controller.step(0.0, 0.0);
  EXPECT_DOUBLE_EQ(u1, -kGain * kDt * u0);
  EXPECT_DOUBLE_EQ(u2, -kGain * kDt * (u0 + u1));
  // the running sum drops u_0 by subtraction: its rounding is that of u_0, scaled by K dt
  const double running_sum_rounding = 4 * std::numeric_limits<double>::epsilon() * u0 * kGain * kDt;
  EXPECT_NEAR(controller.step(0.0, 0.0), -kGain * kDt * (u1 + u2), running_sum_rounding);
}

TEST(SmithVelocity, ResetEmptiesTheWindow) {
  SmithVelocityController controller = step_design(200);
  const double first = controller.step(1.0, 0.0);
  controller.step(1.0, 0.0);
  controller.reset();
  EXPECT_EQ(controller.step(1.0, 0.0), first);
}

TEST(SmithVelocity, DelayedLoopIsTheDelayFreeFirstOrderShiftedByTheDelay) {
  const int ticks = 5000;
  for (int n : {0, 200}) {
    const std::vector<double> v = closed_loop_velocity(n, ticks);
    for (int k = 0; k < ticks; ++k) {
      const double expected = k >= n ? 1.0 - std::pow(1.0 - kGain * kDt, k - n) : 0.0;
      ASSERT_NEAR(v[static_cast<size_t>(k)], expected, kRounding) << "N = " << n << ", k = " << k;
    }
  }
}

}  // namespace
}  // namespace sliderlab::control
