// The Smith position predictor alone, then in the cascade on an exact discrete plant.
//
// Plant (the rig's semi-implicit Euler, no Bullet): the actuator's delay line of N ticks,
// v_{k+1} = v_k + dt u_{k-N}/M, p_{k+1} = p_k + dt v_{k+1}. The inner loop is the Smith
// velocity controller with C0v = K, the outer the predictor with C0p = Kp and the
// delay-free velocity loop T0v = K/(s + K).
//
// Why the delayed response is not the delay-free one shifted by N ticks: the predictor
// works with the ZOH image of T0v, Tz(z) = (1 - e^{-K dt})/(z - e^{-K dt}), while the
// real inner loop read through the semi-implicit position is z Te(z) with the Euler image
// Te(z) = K dt/(z - 1 + K dt). In z, p + predictor = (L0 + z^{-N} Delta) v_cmd with
// L0 independent of N and Delta = dt (z Te - Tz)/(z - 1) ~ dt K (2s + 3K)/(2 (s + K)^2)
// (Delta(1) = 3 dt/2: the real loop ends 1.5 dt ahead per unit velocity command). To
// first order in Delta the gap between the response with N and the N = 0 response
// shifted by N is dt [g(t - Td) - g(t - 2 Td)] with g the impulse response of
//   H(s) = T0v(s) Kp^2/(s + Kp)^2 * K (2s + 3K)/(2 (s + K)^2),
// so the gap is c dt with c = max |g(t - Td) - g(t - 2 Td)| = 0.0754 m/s for K = 1,
// Kp = 3, Td = 0.2 s (at t = 1.07 s): 7.5e-5 m at dt = 1 ms, halving with dt.
#include "control/smith_position.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "control/delay_line.h"
#include "control/lti_block.h"
#include "control/smith_velocity.h"

namespace sliderlab::control {
namespace {

constexpr double kMass = 5.0;          // kg
constexpr double kDelay = 0.2;         // s
constexpr double kVelocityGain = 1.0;  // K, 1/s
constexpr double kPositionGain = 3.0;  // Kp, 1/s
constexpr double kDuration = 10.0;     // s, the gap peaks near 1 s
// the gap per tick, m/s: c = 0.0754 (derived above) rounded up past its O(dt) remainder
constexpr double kGapPerTick = 0.076;
// first-order theory against the measured gap: the remainder is O(dt) relative
constexpr double kFirstOrderAgreement = 0.01;
// halving dt halves the gap, to within the O(dt) relative remainder
constexpr double kHalvingTolerance = 0.02;

TransferFunction delay_free_velocity_loop() {
  return TransferFunction::from_descending({kVelocityGain}, {1.0, kVelocityGain});
}

SmithPositionController step_design(int delay_ticks, double dt) {
  return SmithPositionController(TransferFunction::gain(kPositionGain), delay_free_velocity_loop(),
                                 delay_ticks, dt);
}

// p_0 .. p_{ticks-1} of the cascade on the exact discrete plant, unit position step
std::vector<double> closed_loop_position(int delay_ticks, double dt) {
  SmithPositionController position = step_design(delay_ticks, dt);
  SmithVelocityController velocity(TransferFunction::gain(kVelocityGain), kMass, delay_ticks, dt);
  DelayLine actuator(delay_ticks);
  const int ticks = static_cast<int>(std::lround(kDuration / dt));
  std::vector<double> p_trace(static_cast<size_t>(ticks));
  double p = 0;
  double v = 0;
  for (int k = 0; k < ticks; ++k) {
    p_trace[static_cast<size_t>(k)] = p;
    const double u = velocity.step(position.step(1.0, p), v);
    v += dt * actuator.push(u) / kMass;
    p += dt * v;
  }
  return p_trace;
}

// max over k of |p^{(N)}_k - p^{(0)}_{k-N}|, N = Td/dt
double shifted_gap(double dt) {
  const int n = static_cast<int>(std::lround(kDelay / dt));
  const std::vector<double> delayed = closed_loop_position(n, dt);
  const std::vector<double> delay_free = closed_loop_position(0, dt);
  double gap = 0;
  for (size_t k = 0; k < delayed.size(); ++k) {
    const double shifted = k >= static_cast<size_t>(n) ? delay_free[k - static_cast<size_t>(n)] : 0;
    gap = std::max(gap, std::abs(delayed[k] - shifted));
  }
  return gap;
}

// c = max |g(t - Td) - g(t - 2 Td)|, g the impulse response of H (see the top), sampled
// as the step response of s H: exact at the samples for a held step
double first_order_gap_per_tick() {
  const double k = kVelocityGain;
  const double kp = kPositionGain;
  const TransferFunction s_times_numerator{
      Polynomial{0.0, 1.0} * Polynomial{3.0 * k, 2.0} * Polynomial{0.5 * kp * kp * k * k},
      Polynomial{1.0}};
  const TransferFunction first_order = TransferFunction::from_descending({1.0}, {1.0, k});
  const TransferFunction position_pole = TransferFunction::from_descending({1.0}, {1.0, kp});
  const double h = 1e-4;  // s, fine enough for the maximum to 1e-5 relative
  LtiBlock g(
      s_times_numerator * first_order * first_order * first_order * position_pole * position_pole,
      h);
  const int n = static_cast<int>(std::lround(kDelay / h));
  std::vector<double> samples(static_cast<size_t>(std::lround(kDuration / h)));
  for (double& sample : samples) sample = g.step(1.0);
  double c = 0;
  for (size_t i = 2 * static_cast<size_t>(n); i < samples.size(); ++i)
    c = std::max(
        c, std::abs(samples[i - static_cast<size_t>(n)] - samples[i - 2 * static_cast<size_t>(n)]));
  return c;
}

TEST(SmithPosition, OneMinusOverSRemovesTheCommonRootAtZero) {
  // (1 - K/(s + K))/s = 1/(s + K)
  const TransferFunction complement =
      SmithPositionController::one_minus_over_s(delay_free_velocity_loop());
  EXPECT_EQ(complement.num.degree(), 0);
  EXPECT_EQ(complement.den.degree(), 1);
  EXPECT_DOUBLE_EQ(complement.dc_gain(), 1.0 / kVelocityGain);
}

TEST(SmithPosition, RejectsAVelocityLoopWithoutUnitDcGainOrFeedthrough) {
  EXPECT_THROW(SmithPositionController::one_minus_over_s(
                   TransferFunction::from_descending({0.5}, {1.0, 1.0})),
               std::invalid_argument);
  EXPECT_THROW(SmithPositionController(TransferFunction::gain(kPositionGain),
                                       TransferFunction::gain(1.0), 200, 1e-3),
               std::invalid_argument);
}

TEST(SmithPosition, FirstOutputIsC0pOfTheError) {
  // both predictor blocks are strictly proper and start at zero
  SmithPositionController controller = step_design(200, 1e-3);
  EXPECT_DOUBLE_EQ(controller.step(1.0, 0.25), kPositionGain * 0.75);
}

TEST(SmithPosition, UpdateSubtractsTheModelsPositionGain) {
  // after v_0, the complement 1/(s + K) holds (1 - e^{-K dt})/K v_0 (ZOH) and the window
  // term is still zero (T0v is strictly proper)
  const double dt = 1e-3;
  SmithPositionController controller = step_design(200, dt);
  const double v0 = controller.step(1.0, 0.0);
  const double complement = (1.0 - std::exp(-kVelocityGain * dt)) / kVelocityGain * v0;
  const double matrix_exponential_rounding = 1e-15;  // Eigen's exp against std::exp
  EXPECT_NEAR(controller.step(1.0, 0.0), kPositionGain * (1.0 - complement),
              matrix_exponential_rounding);
}

TEST(SmithPosition, ResetReturnsToTheInitialState) {
  SmithPositionController controller = step_design(200, 1e-3);
  const double first = controller.step(1.0, 0.0);
  for (int k = 0; k < 300; ++k) controller.step(1.0, 0.0);
  controller.reset();
  EXPECT_EQ(controller.step(1.0, 0.0), first);
}

TEST(SmithPosition, DelayedResponseIsTheDelayFreeOneShiftedUpToCDt) {
  const double coarse = shifted_gap(1e-3);
  const double fine = shifted_gap(5e-4);
  EXPECT_LE(coarse, kGapPerTick * 1e-3);
  EXPECT_LE(fine, kGapPerTick * 5e-4);
  EXPECT_NEAR(coarse / fine, 2.0, 2.0 * kHalvingTolerance) << coarse << " vs " << fine;
}

TEST(SmithPosition, GapPerTickIsTheFirstOrderModelMismatch) {
  const double c = first_order_gap_per_tick();
  EXPECT_LT(c, kGapPerTick);
  EXPECT_NEAR(shifted_gap(1e-3) / 1e-3, c, kFirstOrderAgreement * c);
}

}  // namespace
}  // namespace sliderlab::control
