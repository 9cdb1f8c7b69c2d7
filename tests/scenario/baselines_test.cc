// The classical baselines of sections 4.2 and 4.4 in the same cascade.
#include <gtest/gtest.h>

#include <cmath>

#include "control/lti_block.h"
#include "test_support.h"

namespace sliderlab {
namespace {

const std::vector<std::string> kFrictionFree = {"--friction.model=none",
                                                "--observer.enabled=false"};

// Without delay, P-P with Pv = 4, Pp = 3/4 has T = 3/(s^2 + 4 s + 3) (4.5): the poles
// of the Smith design Kv = 1, Kp = 3, so the same step response 1 - 1.5 e^{-t} + 0.5 e^{-3t}.
TEST(Baselines, DelayFreePPHasTheSmithDesignsPoles) {
  auto keys = kFrictionFree;
  keys.push_back("--plant.delay=0");
  const auto r = testing::run_file("scenarios/thesis/4_2_pp.ini", keys);
  double worst = 0;
  for (const auto& row : r.trace.rows)
    worst = std::max(worst,
                     std::abs(row.p - (1 - 1.5 * std::exp(-row.t) + 0.5 * std::exp(-3 * row.t))));
  EXPECT_LT(worst, 2e-3);
}

// PI-PI on the physical plant without delay: the cascade is the rational closed loop
// (Pv s + Iv)(Pp s + Ip) / (M s^4 + Pv s^3 + (Iv + Pv Pp) s^2 + (Ip Pv + Iv Pp) s + Iv Ip)
// (4.11 with M and its errata), simulated here independently as one ZOH block.
TEST(Baselines, DelayFreePIPIMatchesItsClosedLoopTransferFunction) {
  auto keys = kFrictionFree;
  keys.push_back("--plant.delay=0");
  keys.push_back("--position_reference.shape=step");
  const auto r = testing::run_file("scenarios/thesis/4_4_pipi.ini", keys);
  const double M = 5, Pv = 25.212, Iv = 2.225, Pp = 0.842, Ip = 0.276;
  const control::TransferFunction closed = control::TransferFunction::from_descending(
      {Pv * Pp, Pv * Ip + Iv * Pp, Iv * Ip}, {M, Pv, Iv + Pv * Pp, Ip * Pv + Iv * Pp, Iv * Ip});
  control::LtiBlock reference(closed, 1e-3);
  double worst = 0;
  for (const auto& row : r.trace.rows) worst = std::max(worst, std::abs(row.p - reference.step(1)));
  EXPECT_LT(worst, 5e-3);
}

TEST(Baselines, PPUnderFrictionIsHelpedByTheObserver) {
  const auto off = testing::position_metrics(
      testing::run_file("scenarios/thesis/4_2_pp.ini", {"--observer.enabled=false"}));
  const auto on = testing::position_metrics(testing::run_file("scenarios/thesis/4_2_pp.ini"));
  EXPECT_LT(on.iae, 0.5 * off.iae);
  EXPECT_LT(on.steady_state_error, 0.01);
}

// Section 4.10: the exact law applied at the actuator cancels friction exactly (both
// use sgn(0) = 0); sent with the command it arrives Td late and leaves a residual; a
// +20 % identification error over-compensates: overshoot and a steady error, as the
// thesis reports.
TEST(Baselines, FixedCompensationIsExactWithoutErrorAndOvershootsWithPositiveError) {
  const auto none = testing::position_metrics(testing::run_file(
      "scenarios/thesis/4_10_fixed.ini", {"--friction.model=none", "--observer.enabled=false"}));
  const auto exact = testing::position_metrics(
      testing::run_file("scenarios/thesis/4_10_fixed.ini",
                        {"--observer.fixed_error=0", "--observer.compensation=actuator"}));
  const auto late = testing::position_metrics(
      testing::run_file("scenarios/thesis/4_10_fixed.ini", {"--observer.fixed_error=0"}));
  const auto over = testing::position_metrics(testing::run_file("scenarios/thesis/4_10_fixed.ini"));
  EXPECT_NEAR(exact.iae, none.iae, 1e-9);
  EXPECT_GT(late.iae, 1.1 * none.iae);
  ASSERT_TRUE(over.overshoot_pct.has_value());
  EXPECT_GT(*over.overshoot_pct, 5.0);
  EXPECT_GT(over.steady_state_error, 0.05);
}

}  // namespace
}  // namespace sliderlab
