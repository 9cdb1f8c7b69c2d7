// The rig-level friction experiments: open-loop break-away, quasi-steady Stribeck
// identification, coefficient-form friction, a time-varying Coulomb level (section 4.9).
#include <gtest/gtest.h>

#include <cmath>

#include "test_support.h"

namespace sliderlab {
namespace {

TEST(FrictionScenarios, BreakAwayRampStartsMotionWithinOneTickOfTheBreakAwayForce) {
  const auto r = testing::run_file("scenarios/friction/breakaway.ini");
  ASSERT_FALSE(r.diverged);
  const double increment = 0.5 * 1e-3;  // drive.rate * dt, N per tick
  const sim::TraceRow* first = nullptr;
  for (size_t i = 0; i + 1 < r.trace.rows.size(); ++i)
    if (r.trace.rows[i + 1].v != 0.0) {
      first = &r.trace.rows[i];  // the tick whose force set the body moving
      break;
    }
  ASSERT_NE(first, nullptr);
  EXPECT_GT(first->u_delayed, 6.0);
  EXPECT_LE(first->u_delayed, 6.0 + increment + 1e-12);
  // the force reaches the body Td late: 6 N / 0.5 N/s + 0.2 s
  EXPECT_NEAR(first->t, 12.2, 2e-3);
  for (const auto& row : r.trace.rows) {
    if (&row == first) break;
    ASSERT_EQ(row.p, 0.0) << "crept at t = " << row.t;
  }
}

TEST(FrictionScenarios, QuasiSteadyVelocityRampTracesTheStribeckCurve) {
  const auto r = testing::run_file("scenarios/friction/stribeck_identification.ini");
  ASSERT_FALSE(r.diverged);
  const double inertia = 5.0 * 0.0198;  // M dv/dt, N
  double worst = 0;
  for (const auto& row : r.trace.rows) {
    if (row.t < 20) continue;  // past the start-up transient (double pole at -2 1/s)
    const double v = row.v;
    const double model = 5 + std::exp(-std::abs(v)) + std::abs(v);  // (4.1)
    worst = std::max(worst, std::abs(row.u_delayed - inertia - model));
  }
  EXPECT_LT(worst, 5e-4);
}

TEST(FrictionScenarios, CoefficientFormScalesForcesByTheNormalLoad) {
  const auto s = scenario::load(testing::kSourceDir + "/models/coefficient_rig.ini");
  auto model = scenario::make_friction_model(s, friction::ZeroSpeedMode::naive);
  const double normal = 5.0 * 9.81;
  EXPECT_NEAR(model->force({0, 1.0, 0, 5, 1e-3}), 0.1 * normal, 1e-12);
  // at rest in stick mode it holds up to F_s = 0.12 N
  auto stick = scenario::make_friction_model(s, friction::ZeroSpeedMode::stick);
  EXPECT_NEAR(stick->force({0, 0.0, 0.119 * normal, 5, 1e-3}), 0.119 * normal, 1e-12);
  EXPECT_NEAR(stick->force({0, 0.0, 0.121 * normal, 5, 1e-3}), 0.1 * normal, 1e-12);
}

// The file's square case: the reference flips every 5 s; each move re-excites the observer. Late in
// each move (2 s after the flip, still sliding) a_hat is within 0.45 N of 6 + sin(0.05 t), which
// itself drifts over 2 N in the run: the estimate follows the drift.
TEST(FrictionScenarios, ObserverFollowsATimeVaryingCoulombLevel) {
  const auto r =
      testing::run_file("scenarios/thesis/4_9_time_varying.ini",
                        {"--position_reference.shape=square", "--position_reference.period=10"});
  ASSERT_FALSE(r.diverged);
  size_t checked = 0;
  double lowest = 1e9, highest = -1e9;
  for (const auto& row : r.trace.rows) {
    if (row.t < 10 || std::abs(row.v) < 0.05 || std::fmod(row.t, 5.0) < 2.0) continue;
    const double truth = 6 + std::sin(0.05 * row.t);
    EXPECT_NEAR(row.a_hat, truth, 0.45) << row.t;
    lowest = std::min(lowest, row.a_hat);
    highest = std::max(highest, row.a_hat);
    ++checked;
  }
  EXPECT_GT(checked, 10000u);
  EXPECT_GT(highest - lowest, 1.5);  // it moved with the drift, it did not sit at 6 N
}

}  // namespace
}  // namespace sliderlab
