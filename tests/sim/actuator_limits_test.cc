// The actuator limiter alone: the clamp and the slew bound hold for any input, and within
// both bounds the force passes to the bit. In the loop: the force at the body never leaves
// the limit, and anti-windup (the predictor's model fed the limited command) keeps a
// saturated step within the overshoot of the unsaturated design, where the unlimited
// command in the model winds up.
#include "sim/actuator_limits.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "test_support.h"

namespace sliderlab::sim {
namespace {

TEST(ActuatorLimits, SaturationAndSlewBoundHoldForAnyInput) {
  constexpr double kUMax = 2.5, kSlew = 40.0, kSample = 1e-3;
  ActuatorLimiter limiter({.u_max = kUMax, .slew_rate = kSlew}, kSample);
  std::mt19937_64 engine(7);
  std::uniform_real_distribution<double> asked(-50.0, 50.0);
  double last = 0;
  for (int k = 0; k < 100000; ++k) {
    const double out = limiter.limit(asked(engine));
    ASSERT_LE(std::abs(out), kUMax) << k;
    // the step bound, up to the rounding of one addition
    ASSERT_LE(std::abs(out - last), kSlew * kSample * (1 + 1e-12)) << k;
    last = out;
  }
}

TEST(ActuatorLimits, SlewLimitedStepRampsAtTheRateThenHolds) {
  ActuatorLimiter limiter({.slew_rate = 100.0}, 1e-3);  // 0.1 N per sample
  double out = 0;
  for (int k = 1; k <= 10; ++k) {
    out = limiter.limit(0.95);
    if (k < 10) {
      EXPECT_NEAR(out, 0.1 * k, 1e-12) << k;
    }
  }
  EXPECT_EQ(out, 0.95);  // the last step is the remainder, exactly the asked force
}

TEST(ActuatorLimits, WithinTheBoundsTheForcePassesToTheBit) {
  ActuatorLimiter limiter({.u_max = 10.0}, 1e-3);
  for (double asked : {0.1, -3.3, 9.999999, 0.30000000000000004})
    EXPECT_EQ(limiter.limit(asked), asked);
  EXPECT_EQ(limiter.limit(12.0), 10.0);
  EXPECT_EQ(limiter.limit(-1e9), -10.0);
  EXPECT_FALSE(ActuatorLimitSpec{}.enabled());
}

// the velocity loop alone, friction-free, a unit velocity step
const char* kVelocityStep = R"(
[scenario]
duration = 20
[plant]
mass = 5
delay = 0.2
[friction]
model = none
[controller]
mode = velocity
[observer]
enabled = false
[velocity_reference]
shape = step
)";

double velocity_overshoot(std::vector<std::string> flags) {
  const auto result = testing::run(testing::load_scenario(kVelocityStep, std::move(flags)));
  EXPECT_FALSE(result.diverged);
  double peak = 0;
  for (const auto& row : result.trace.rows) peak = std::max(peak, row.v);
  EXPECT_NEAR(result.trace.rows.back().v, 1.0, 1e-3);
  return peak - 1.0;
}

struct WindupCase {
  std::string objective;
  double K;
  double design_overshoot;  // of T0v's step response, derived by hand below
};

// ramp, K = 1: T0v = (2s+1)/(s+1)^2, y = 1 - e^-t + t e^-t, peak at t = 2: 1 + e^-2.
// constant_disturbance, K = 2: T0v = (4.8s+4)/(s+2)^2, y = 1 - e^-2t + 2.8 t e^-2t,
// peak at t = 4.8/5.6: 1 + 1.4 e^(-2 * 4.8/5.6).
TEST(ActuatorLimits, SaturatedSmithVelocityStepStaysWithinTheDesignOvershoot) {
  for (const WindupCase& c :
       {WindupCase{"ramp", 1.0, std::exp(-2.0)},
        WindupCase{"constant_disturbance", 2.0, 1.4 * std::exp(-2.0 * 4.8 / 5.6)}}) {
    const std::vector<std::string> design{"--velocity_loop.objective=" + c.objective,
                                          "--velocity_loop.K=" + std::to_string(c.K)};
    auto with = [&](std::vector<std::string> more) {
      more.insert(more.begin(), design.begin(), design.end());
      return velocity_overshoot(more);
    };
    const double unlimited = with({});
    // the unsaturated run is the design, up to O(dt)
    EXPECT_NEAR(unlimited, c.design_overshoot, 2e-3) << c.objective;
    const double anti_windup = with({"--actuator.u_max=2"});
    const double windup = with({"--actuator.u_max=2", "--actuator.anti_windup=false"});
    EXPECT_LE(anti_windup, c.design_overshoot) << c.objective;
    EXPECT_GT(windup, 2.0 * c.design_overshoot) << c.objective;
  }
}

// the PI baseline's back-calculation: the saturated step overshoots less than the
// unsaturated loop (whose integrator fills while the delay hides the response), and much
// less than the integrator left to wind up
TEST(ActuatorLimits, PiBaselineBackCalculationCutsTheSaturatedOvershoot) {
  const auto overshoot = [](std::vector<std::string> more) {
    std::vector<std::string> flags{"--friction.model=none", "--observer.enabled=false",
                                   "--controller.mode=velocity", "--velocity_reference.shape=step",
                                   "--disturbance.shape=zero"};
    flags.insert(flags.end(), more.begin(), more.end());
    const auto result = testing::run_file("scenarios/thesis/4_4_pipi.ini", flags);
    double peak = 0;
    for (const auto& row : result.trace.rows) peak = std::max(peak, row.v);
    return peak - 1.0;
  };
  const double unlimited = overshoot({});
  const double anti_windup = overshoot({"--actuator.u_max=3"});
  const double windup = overshoot({"--actuator.u_max=3", "--actuator.anti_windup=false"});
  EXPECT_LT(anti_windup, unlimited);
  EXPECT_LT(anti_windup, 0.7 * windup) << anti_windup << " vs " << windup;
}

TEST(ActuatorLimits, ForceAtTheBodyNeverLeavesTheLimitWithTheObserverOn) {
  constexpr double kUMax = 4.0, kSlew = 50.0;
  const auto result = testing::run_file("scenarios/thesis/4_1_step.ini",
                                        {"--actuator.u_max=4", "--actuator.slew_rate=50",
                                         "--disturbance.shape=sine", "--disturbance.amplitude=3"});
  ASSERT_FALSE(result.diverged);
  EXPECT_EQ(result.trace.extras, sim::kTraceLimiter);
  double last = 0, widest = 0;
  for (const auto& row : result.trace.rows) {
    ASSERT_LE(std::abs(row.limiter_out), kUMax) << row.t;
    // u + F_hat, both through the delay: the limited force, up to one rounding
    ASSERT_LE(std::abs(row.u_delayed + row.F_comp), kUMax * (1 + 1e-12)) << row.t;
    ASSERT_LE(std::abs(row.limiter_out - last), kSlew * 1e-3 * (1 + 1e-12)) << row.t;
    EXPECT_EQ(row.limiter_out, std::clamp(row.limiter_out, -kUMax, kUMax));
    widest = std::max(widest, std::abs(row.limiter_in));
    last = row.limiter_out;
  }
  EXPECT_GT(widest, kUMax);  // the limit was reached: the test saw it act
}

}  // namespace
}  // namespace sliderlab::sim
