// The P and PI loop controllers alone, then each closed on an exact discrete plant.
//
// What the code realises: C(s) discretised by ZOH (lti_block.h) with the error held over
// each tick, so the PI integrator is x_{k+1} = x_k + dt e_k and u_k = scale (P e_k + I x_k).
// On the rig's plant v_{k+1} = v_k + dt u_k/M (the ZOH image of 1/(M s)) the loop is the
// closed form of the discrete loop, not the exact discretisation of the continuous loop:
//   P, scale M:   e_{k+1} = (1 - P dt) e_k,              v_k = 1 - (1 - P dt)^k
//   PI, scale M:  e_{k+1} = (1 - P dt) e_k - I dt x_k, x_{k+1} = x_k + dt e_k; its poles
//                 solve z^2 - (2 - P dt) z + 1 - P dt + I dt^2 = 0. For P = 4, I = 3 that
//                 is (z - 1 + dt)(z - 1 + 3 dt), and e_0 = 1, e_1 = 1 - 4 dt give
//                 e_k = -(1/2)(1 - dt)^k + (3/2)(1 - 3 dt)^k
// The continuous loops' e^{-P t} and -(1/2)e^{-t} + (3/2)e^{-3t} differ from these by O(dt).
#include "control/feedback_loop.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace sliderlab::control {
namespace {

constexpr double kMass = 5.0;  // kg
constexpr double kDt = 1e-3;   // s
constexpr int kTicks = 8000;
// rounding of a few thousand ticks of sums of terms of order one
constexpr double kRounding = 1e-13;

// v_0 .. v_{kTicks-1} of the loop closed on v += dt u/M, unit step reference
std::vector<double> closed_loop_velocity(FeedbackLoop loop) {
  std::vector<double> v_trace;
  double v = 0;
  for (int k = 0; k < kTicks; ++k) {
    v_trace.push_back(v);
    v += kDt * loop.step(1.0, v) / kMass;
  }
  return v_trace;
}

double max_deviation(const std::vector<double>& v, double (*expected)(int k)) {
  double worst = 0;
  for (int k = 0; k < static_cast<int>(v.size()); ++k)
    worst = std::max(worst, std::abs(v[static_cast<size_t>(k)] - expected(k)));
  return worst;
}

TEST(FeedbackLoop, ProportionalIsAPureGainAndProportionalIntegralHasAnIntegrator) {
  const TransferFunction p = FeedbackLoop::pi(4.0, 0.0);
  EXPECT_EQ(p.den.degree(), 0);
  EXPECT_DOUBLE_EQ(p.dc_gain(), 4.0);
  const TransferFunction pi = FeedbackLoop::pi(4.0, 3.0);
  EXPECT_EQ(pi.den.degree(), 1);
  EXPECT_EQ(pi.den.coefficient(0), 0.0);  // the pole at s = 0
  EXPECT_DOUBLE_EQ(pi.num.coefficient(1) / pi.den.coefficient(1), 4.0);
  EXPECT_DOUBLE_EQ(pi.num.coefficient(0) / pi.den.coefficient(1), 3.0);
}

TEST(FeedbackLoop, FirstOutputIsScaleTimesProportionalGainTimesTheError) {
  FeedbackLoop loop(FeedbackLoop::pi(4.0, 3.0), kMass, kDt);
  EXPECT_DOUBLE_EQ(loop.step(1.5, 0.25), kMass * 4.0 * 1.25);
}

TEST(FeedbackLoop, UpdateIntegratesTheHeldError) {
  // u_1 = scale (P e_1 + I dt e_0)
  FeedbackLoop loop(FeedbackLoop::pi(4.0, 3.0), kMass, kDt);
  loop.step(1.0, 0.0);
  EXPECT_NEAR(loop.step(1.0, 0.5), kMass * (4.0 * 0.5 + 3.0 * kDt * 1.0), kRounding);
}

TEST(FeedbackLoop, ResetClearsTheIntegrator) {
  FeedbackLoop loop(FeedbackLoop::pi(4.0, 3.0), kMass, kDt);
  const double first = loop.step(1.0, 0.0);
  for (int k = 0; k < 100; ++k) loop.step(1.0, 0.0);
  loop.reset();
  EXPECT_EQ(loop.step(1.0, 0.0), first);
}

TEST(FeedbackLoop, ProportionalLoopFollowsTheDiscreteFirstOrder) {
  const auto discrete = [](int k) { return 1.0 - std::pow(1.0 - 4.0 * kDt, k); };
  EXPECT_LT(
      max_deviation(closed_loop_velocity(FeedbackLoop(FeedbackLoop::pi(4.0, 0.0), kMass, kDt)),
                    discrete),
      kRounding);
}

TEST(FeedbackLoop, ProportionalLoopOnThePhysicalPlantHasThePoleOverM) {
  // scale 1: u = P e on 1/(M s), pole 1 - P dt/M
  const auto discrete = [](int k) { return 1.0 - std::pow(1.0 - 4.0 * kDt / kMass, k); };
  EXPECT_LT(max_deviation(closed_loop_velocity(FeedbackLoop(FeedbackLoop::pi(4.0, 0.0), 1.0, kDt)),
                          discrete),
            kRounding);
}

TEST(FeedbackLoop, ProportionalIntegralLoopFollowsItsDiscreteClosedForm) {
  const auto discrete = [](int k) {
    return 1.0 + 0.5 * std::pow(1.0 - kDt, k) - 1.5 * std::pow(1.0 - 3.0 * kDt, k);
  };
  EXPECT_LT(
      max_deviation(closed_loop_velocity(FeedbackLoop(FeedbackLoop::pi(4.0, 3.0), kMass, kDt)),
                    discrete),
      kRounding);
}

TEST(FeedbackLoop, DiscreteLoopIsOnlyFirstOrderCloseToTheContinuousOne) {
  // the sampled continuous response is not what the code realises: it is O(dt) away.
  // Each pole 1 - p dt against e^{-p dt}: |(1 - p dt)^k - e^{-p k dt}| <= p dt/(2e) to first
  // order (the maximum of p^2 t dt/2 e^{-p t}), so the gap is at most
  // (1/2 * 1 + 3/2 * 3) dt/(2e) = 5 dt/(2e)
  const auto continuous = [](int k) {
    const double t = k * kDt;
    return 1.0 + 0.5 * std::exp(-t) - 1.5 * std::exp(-3.0 * t);
  };
  const double first_order_bound = 5.0 * kDt / (2.0 * std::numbers::e);
  const double second_order_margin = 1.01;
  const double gap = max_deviation(
      closed_loop_velocity(FeedbackLoop(FeedbackLoop::pi(4.0, 3.0), kMass, kDt)), continuous);
  EXPECT_GT(gap, 1e3 * kRounding);
  EXPECT_LT(gap, second_order_margin * first_order_bound);
}

}  // namespace
}  // namespace sliderlab::control
