// The position cascade under a force limit: where its extra overshoot comes from.
//
// Thesis 4.3's ramp designs, friction off, a 1 m position step, u_max = 5 N on the 5 kg
// body (a_max = 1 m/s^2). The linear design starts braking when the predicted error is
// about v/Kp, later than a body that can only brake at a_max needs; no anti-windup moves
// that moment. What conditioning must give is a loop without windup: once braking
// saturates it stays at -u_max until the body stops, so the peak is the kinematic stop
// from the state when braking reached the body, p + v^2/(2 a_max). The predictor fed the
// unlimited command instead never uses the braking budget and overshoots far more.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include "test_support.h"

namespace sliderlab {
namespace {

constexpr double kUMax = 5.0, kMass = 5.0;  // N, kg
constexpr double kAMax = kUMax / kMass;     // m/s^2
constexpr std::size_t kDelayTicks = 200;    // 0.2 s at 1 ms
// the semi-implicit Euler stop differs from v^2/(2a) by about v dt
constexpr double kKinematicTolerance = 2e-3;  // m

std::vector<sim::TraceRow> step_rows(const std::vector<std::string>& limits) {
  std::vector<std::string> flags{"--friction.model=none", "--observer.enabled=false",
                                 "--position_reference.shape=step", "--scenario.duration=30"};
  flags.insert(flags.end(), limits.begin(), limits.end());
  const auto result = testing::run_file("scenarios/thesis/4_3_ramp.ini", flags);
  EXPECT_FALSE(result.diverged);
  return result.trace.rows;
}

double overshoot(const std::vector<sim::TraceRow>& rows) {
  double peak = 0;
  for (const auto& row : rows) peak = std::max(peak, row.p);
  return peak - 1.0;
}

bool braking_saturated(double force) {
  return force <= -kUMax * (1 - 1e-12);
}

TEST(PositionWindup, ConditionedBrakingHoldsTheLimitToTheStop) {
  const auto rows = step_rows({"--actuator.u_max=5"});
  const auto first_brake = std::find_if(
      rows.begin(), rows.end(), [](const auto& row) { return braking_saturated(row.limiter_out); });
  ASSERT_NE(first_brake, rows.end());
  const auto reaches_body = static_cast<std::size_t>(first_brake - rows.begin()) + kDelayTicks;
  ASSERT_LT(reaches_body, rows.size());
  const sim::TraceRow& start = rows[reaches_body];
  ASSERT_GT(start.v, 0.0);
  std::size_t stop = reaches_body;
  for (; stop < rows.size() && rows[stop].v > 0; ++stop)
    ASSERT_TRUE(braking_saturated(rows[stop].u_delayed)) << rows[stop].t;
  ASSERT_LT(stop, rows.size());
  const double kinematic_peak = start.p + start.v * start.v / (2 * kAMax);
  EXPECT_NEAR(1.0 + overshoot(rows), kinematic_peak, kKinematicTolerance);
}

TEST(PositionWindup, TheUnlimitedCommandInThePredictorLeavesTheBrakingBudgetUnused) {
  const auto design = step_rows({});
  const auto conditioned = step_rows({"--actuator.u_max=5"});
  const auto windup = step_rows({"--actuator.u_max=5", "--actuator.anti_windup=false"});
  EXPECT_LT(overshoot(design), overshoot(conditioned));
  EXPECT_GT(overshoot(windup), overshoot(conditioned) + 0.1);
  EXPECT_TRUE(std::none_of(windup.begin(), windup.end(),
                           [](const auto& row) { return braking_saturated(row.limiter_out); }));
}

}  // namespace
}  // namespace sliderlab
