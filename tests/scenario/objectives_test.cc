// Each design objective, friction off: the promised steady state holds, and a design
// without that objective leaves the error its transfer function predicts.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "control/design.h"
#include "test_support.h"

namespace sliderlab {
namespace {

const std::string kVelocityLoop = R"(
[scenario]
duration = 40
[plant]
mass = 5
delay = 0.2
[friction]
model = none
[observer]
enabled = false
[controller]
mode = velocity
[velocity_reference]
shape = step
)";

sim::RunResult run_velocity(std::vector<std::string> keys) {
  return testing::run(testing::load_scenario(kVelocityLoop, std::move(keys)));
}

// With C0v = K the predictor loop holds u (1 + K Td) = M K (r - v) at rest, and a
// constant disturbance d needs u = -d: the velocity settles d (1 + K Td)/(M K) above r.
TEST(Objectives, StepDesignLeavesTheConstantDisturbanceErrorTheLoopPredicts) {
  const auto r = run_velocity({"--velocity_loop.K=1", "--disturbance.shape=step"});
  const double expected = 1.0 * (1 + 1.0 * 0.2) / (5.0 * 1.0);
  EXPECT_NEAR(testing::velocity_metrics(r).steady_state_error, expected, 1e-4);
}

TEST(Objectives, ConstantDisturbanceDesignRejectsIt) {
  const auto r = run_velocity({"--velocity_loop.K=1", "--disturbance.shape=step",
                               "--velocity_loop.objective=constant_disturbance"});
  EXPECT_LT(testing::velocity_metrics(r).max_tail_error, 1e-6);
}

// Ramp reference r_v = t: a delay-free design can only track r(t - Td). T0 = K/(s+K)
// lags a unit ramp by 1/K; the ramp design (3.28) does not lag at all.
TEST(Objectives, RampDesignTracksTheDelayedRampWhereTheStepDesignLags) {
  const std::vector<std::string> ramp = {"--velocity_reference.shape=ramp",
                                         "--velocity_reference.slope=1", "--velocity_loop.K=2"};
  auto step_keys = ramp;
  const auto step = run_velocity(step_keys);
  EXPECT_NEAR(testing::velocity_metrics(step).steady_state_error_delayed, 1.0 / 2.0, 1e-3);
  auto ramp_keys = ramp;
  ramp_keys.push_back("--velocity_loop.objective=ramp");
  const auto tracked = run_velocity(ramp_keys);
  EXPECT_LT(testing::velocity_metrics(tracked).steady_state_error_delayed, 1e-3);
}

TEST(Objectives, RampDisturbanceNeedsTheTripleZero) {
  const std::vector<std::string> ramp_d = {"--disturbance.shape=ramp", "--disturbance.slope=0.5",
                                           "--velocity_reference.shape=zero"};
  auto constant = ramp_d;
  constant.push_back("--velocity_loop.objective=constant_disturbance");
  const double left = testing::velocity_metrics(run_velocity(constant)).steady_state_error;
  auto both = ramp_d;
  for (const char* k : {"--velocity_loop.objective=constant_disturbance+ramp_disturbance",
                        "--velocity_loop.alpha4=0.5"})
    both.push_back(k);
  const double rejected = testing::velocity_metrics(run_velocity(both)).max_tail_error;
  EXPECT_GT(left, 0.01);
  EXPECT_LT(rejected, 1e-4);
}

// d = sin(1.5 t): a constant-disturbance design leaves a sinusoidal velocity error of
// amplitude |P(j wd) (1 - T(j wd))| with P = e^{-Td s}/(M s); the sine design nulls it.
TEST(Objectives, SineDisturbanceIsRejectedOnlyByTheSineDesign) {
  const double wd = 1.5;
  const std::vector<std::string> sine = {"--disturbance.shape=sine", "--disturbance.frequency=1.5",
                                         "--velocity_reference.shape=zero"};
  control::LoopDesignSpec spec;
  spec.K = 1;
  spec.delay = 0.2;
  spec.objective = control::DesignObjective::parse("constant_disturbance", {});
  const control::LoopDesign design = control::design_loop(spec);
  const std::complex<double> s(0, wd);
  const std::complex<double> T = design.T0(s) * std::exp(-s * 0.2);
  const double amplitude = std::abs(std::exp(-s * 0.2) / (5.0 * s) * (1.0 - T));

  auto constant = sine;
  constant.push_back("--velocity_loop.objective=constant_disturbance");
  EXPECT_NEAR(testing::velocity_metrics(run_velocity(constant)).max_tail_error, amplitude,
              0.02 * amplitude);

  auto rejecting = sine;
  for (const char* k :
       {"--velocity_loop.objective=constant_disturbance+sine_disturbance", "--velocity_loop.wd=1.5",
        "--velocity_loop.alpha4=2", "--velocity_loop.alpha5=3"})
    rejecting.push_back(k);
  EXPECT_LT(testing::velocity_metrics(run_velocity(rejecting)).max_tail_error, 1e-3 * amplitude);
}

TEST(Objectives, PositionLoopRejectsAConstantDisturbanceWithTheThesisDesigns) {
  // section 4.5 without friction: both loops designed by (3.30)
  const auto r = testing::run_file("scenarios/thesis/4_5_step_disturbance.ini",
                                   {"--friction.model=none", "--observer.enabled=false"});
  EXPECT_LT(testing::position_metrics(r).max_tail_error, 1e-6);
  // the step designs of 4.1 leave an offset under the same disturbance
  const auto offset = testing::run_file(
      "scenarios/thesis/4_1_step.ini",
      {"--friction.model=none", "--observer.enabled=false", "--disturbance.shape=step"});
  EXPECT_GT(testing::position_metrics(offset).steady_state_error, 0.01);
}

TEST(Objectives, PositionRampDesignTracksTheDelayedTriangle) {
  // section 4.3 without friction: away from the reversals the ramp is tracked with Td lag
  const auto r = testing::run_file(
      "scenarios/thesis/4_3_ramp.ini",
      {"--friction.model=none", "--observer.enabled=false", "--position_reference.period=80"});
  // the last 10 % of 40 s lies on the falling flank, 16 s after the reversal at 20 s
  EXPECT_LT(testing::position_metrics(r).steady_state_error_delayed, 1e-4);
}

}  // namespace
}  // namespace sliderlab
