#include "control/lti_block.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sliderlab::control {
namespace {

// A zero-order-hold discretisation is exact for a step input at the sample instants.
TEST(LtiBlock, StepResponseOfSecondOrderIsExactAtSamples) {
  // G = 6/((s+1)(s+3)): step response 2 - 3 e^{-t} + e^{-3t}
  const TransferFunction g = TransferFunction::from_descending({6}, {1, 4, 3});
  const double dt = 0.01;
  LtiBlock block(g, dt);
  for (int k = 0; k <= 500; ++k) {
    const double t = k * dt;
    EXPECT_NEAR(block.step(1.0), 2 - 3 * std::exp(-t) + std::exp(-3 * t), 1e-12) << t;
  }
}

TEST(LtiBlock, FeedthroughAndIntegratorPole) {
  // C0 = (2s + 1)/s = 2 + 1/s: y_k = 2 + k dt for a unit step
  const double dt = 1e-3;
  LtiBlock block(TransferFunction::from_descending({2, 1}, {1, 0}), dt);
  EXPECT_FALSE(block.strictly_proper());
  for (int k = 0; k < 100; ++k) EXPECT_NEAR(block.step(1.0), 2 + k * dt, 1e-12);
}

TEST(LtiBlock, UnstablePoleGrowsAsItsExponential) {
  // 1/(s - 0.8): step response (e^{0.8 t} - 1)/0.8
  const double dt = 1e-3;
  LtiBlock block(TransferFunction::from_descending({1}, {1, -0.8}), dt);
  double y = 0;
  for (int k = 0; k <= 2000; ++k) y = block.step(1.0);
  EXPECT_NEAR(y, (std::exp(0.8 * 2.0) - 1) / 0.8, 1e-9);
}

TEST(LtiBlock, RejectsImproperFunctions) {
  EXPECT_THROW(LtiBlock(TransferFunction::from_descending({1, 0, 0}, {1, 1}), 1e-3),
               std::invalid_argument);
  EXPECT_THROW(LtiBlock(TransferFunction::gain(1), 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace sliderlab::control
