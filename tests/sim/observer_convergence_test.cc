// Lemma 1: under Coulomb friction with sgn(v) fixed, the estimation error obeys
// e' = -g'(v) sgn(v) e / M, so for g = k|v| it decays as e0 exp(-k t / M).
#include <gtest/gtest.h>

#include <cmath>

#include "control/observer_function.h"
#include "test_support.h"

namespace sliderlab {
namespace {

const char* kVelocityRun = R"(
[scenario]
duration = 8
[plant]
mass = 5
delay = 0.2
[friction]
model = coulomb
a_c = 5
[controller]
mode = velocity
[velocity_loop]
K = 1
[velocity_reference]
shape = step
amplitude = 1
[initial]
velocity = 1
[observer]
enabled = true
function = power
k = 5
mu = 1
)";

TEST(ObserverConvergence, ErrorDecaysAtLemmaOneRateWhenCompensatingAtTheActuator) {
  const auto result =
      testing::run(testing::load_scenario(kVelocityRun, {"--observer.compensation=actuator"}));
  ASSERT_FALSE(result.diverged);
  const double beta = 5.0 / 5.0;  // k / M, 1/s
  for (const auto& row : result.trace.rows) {
    ASSERT_GT(row.v, 0.0) << "the lemma needs sgn(v) fixed; t = " << row.t;
    const double expected = 5.0 * std::exp(-beta * row.t);
    EXPECT_NEAR(5.0 - row.a_hat, expected, 5.0 * 2e-3) << row.t;
  }
}

// Any g of the family: G(t) = g'(v) sgn(v) / M varies with v; e(t) = e0 exp(-int G dt)
class ObserverFamilyConvergence : public ::testing::TestWithParam<std::string> {};

TEST_P(ObserverFamilyConvergence, ErrorFollowsTheIntegralOfItsGain) {
  const std::string function = GetParam();
  const auto result = testing::run(testing::load_scenario(
      kVelocityRun, {"--observer.compensation=actuator", "--observer.function=" + function,
                     "--observer.mu=1.2", "--observer.n=0.75", "--observer.k=8"}));
  ASSERT_FALSE(result.diverged);
  const auto g = control::find_observer_function(function)->make({8.0, 1.2, 0.75});
  double integral = 0;
  const auto& rows = result.trace.rows;
  for (size_t i = 0; i + 1 < rows.size(); ++i) {
    const double expected = 5.0 * std::exp(-integral);
    EXPECT_NEAR(5.0 - rows[i].a_hat, expected, 5.0 * 3e-3) << function << " t = " << rows[i].t;
    const double dt = rows[i + 1].t - rows[i].t;
    integral += g->dg(0.5 * (rows[i].v + rows[i + 1].v)) / 5.0 * dt;
  }
  EXPECT_LT(5.0 - rows.back().a_hat, 0.05) << function << ": the estimate converged";
}

INSTANTIATE_TEST_SUITE_P(Family, ObserverFamilyConvergence,
                         ::testing::Values("power", "logcosh", "atan", "even_power"));

// With F_hat passing through the delay (the thesis' placement) the error obeys the
// delay equation e'(t) = -beta e(t - Td): its rate is the real root of
// lambda + beta e^{-lambda Td} = 0 (for beta Td < 1/e real, and faster than -beta).
double delayed_decay_rate(double beta, double delay) {
  double lambda = -beta;
  for (int i = 0; i < 50; ++i) {
    const double f = lambda + beta * std::exp(-lambda * delay);
    const double df = 1 - beta * delay * std::exp(-lambda * delay);
    lambda -= f / df;
  }
  return lambda;
}

TEST(ObserverConvergence, ThroughTheDelayTheErrorDecaysAtTheDelayEquationsRoot) {
  const auto result = testing::run(testing::load_scenario(kVelocityRun));
  ASSERT_FALSE(result.diverged);
  const double lambda = delayed_decay_rate(1.0, 0.2);
  ASSERT_LT(lambda, -1.0);  // the dominant root is real: beta Td = 0.2 < 1/e
  const auto error_at = [&](double t) {
    for (const auto& row : result.trace.rows)
      if (row.t >= t - 1e-12) return 5.0 - row.a_hat;
    return 0.0;
  };
  const double measured = std::log(error_at(6.0) / error_at(3.0)) / 3.0;
  EXPECT_NEAR(measured, lambda, 0.01 * std::abs(lambda));
}

}  // namespace
}  // namespace sliderlab
