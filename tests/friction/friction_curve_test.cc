// Friction curves: the steady-state sweep (Fig. 2.1) and the pre-sliding loop.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "friction/curve.h"
#include "friction/friction_test_util.h"

namespace sliderlab::friction {
namespace {

using testing::make;

class StaticCurve : public ::testing::TestWithParam<std::string> {};

TEST_P(StaticCurve, IsTheKineticLaw) {
  for (ZeroSpeedMode mode : {ZeroSpeedMode::stick, ZeroSpeedMode::naive}) {
    auto model = make(GetParam(), {}, mode);
    const auto& law = dynamic_cast<const StaticFriction&>(*model).law();
    CurveOptions options;
    options.v_max = 3;
    options.points = 61;  // odd: v = 0 is dropped
    const auto curve = steady_state_curve(*model, options);
    ASSERT_EQ(curve.size(), 60u);
    EXPECT_DOUBLE_EQ(curve.front().v, -3.0);
    EXPECT_DOUBLE_EQ(curve.back().v, 3.0);
    for (const CurvePoint& p : curve) {
      EXPECT_NE(p.v, 0.0);
      EXPECT_EQ(p.force, law.kinetic(p.v, 0));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(StaticLaws, StaticCurve,
                         ::testing::Values("coulomb", "coulomb_viscous", "stiction", "stribeck",
                                           "thesis"));

TEST(Curve, StribeckIsEquation2_5Corrected) {
  auto model = make("stribeck", {{"a_c", "5"}, {"F_s", "6"}, {"v_s", "0.5"}, {"F_v", "1"}});
  for (const CurvePoint& p : steady_state_curve(*model)) {
    const double expected =
        std::copysign(5 + (6 - 5) * std::exp(-std::abs(p.v / 0.5)), p.v) + 1 * p.v;
    EXPECT_NEAR(p.force, expected, 1e-14 * std::abs(expected));
  }
}

// The rig of the Stribeck-peak report: F_s = 15 N, v_s = 0.01 m/s. The model's own formula
// at v -> 0+ is F_s (2.5); an evenly spaced grid of 401 points over +-2 m/s starts at
// |v| = 0.01 = v_s and shows 5 + 10/e = 8.7 N there (with F_v v on top). The log grid
// from v_min = 1e-3 v_s must show the peak to 1 %.
TEST(Curve, DefaultGridResolvesTheStribeckPeak) {
  constexpr double kFs = 15, kVs = 0.01, kPeakTolerance = 0.01;  // relative
  auto model = make("stribeck", {{"a_c", "5"}, {"F_s", "15"}, {"v_s", "0.01"}});
  CurveOptions options;
  options.velocity_scale = kVs;
  const auto curve = steady_state_curve(*model, options);
  double peak = 0;
  for (const CurvePoint& p : curve) peak = std::max(peak, std::abs(p.force));
  EXPECT_NEAR(peak, kFs, kPeakTolerance * kFs);
  EXPECT_NEAR(curve_v_min(options), 1e-5, 1e-20);
  // the grid: 200 speeds a sign, strictly ascending, from -v_max to v_max, mirrored, no 0
  ASSERT_EQ(curve.size(), 400u);
  EXPECT_EQ(curve.front().v, -options.v_max);
  EXPECT_EQ(curve.back().v, options.v_max);
  for (std::size_t k = 1; k < curve.size(); ++k) EXPECT_LT(curve[k - 1].v, curve[k].v) << k;
  for (std::size_t k = 0; k < curve.size(); ++k) {
    EXPECT_NE(curve[k].v, 0.0);
    EXPECT_EQ(curve[k].v, -curve[curve.size() - 1 - k].v);
  }
  EXPECT_EQ(curve[200].v, 1e-5);
  // without the velocity scale the stated default 1e-5 m/s; an explicit v_min wins
  EXPECT_EQ(curve_v_min({2.0, 401, 0, 0, 0}), kDefaultCurveVMin);
  EXPECT_EQ(curve_v_min({2.0, 401, 0, 1e-4, kVs}), 1e-4);
  EXPECT_EQ(curve_v_min({1e-3, 401, 0, 0, 1.0}), 1e-4);  // at most v_max/10
}

TEST(Curve, DahlSettlesAtTheCoulombLevel) {
  for (const std::string name : {"dahl", "dahl_general"}) {
    auto model = make(name, {{"a_c", "4"}});
    for (const CurvePoint& p : steady_state_curve(*model, {1.0, 40, 0}))
      EXPECT_NEAR(p.force, std::copysign(4.0, p.v), 1e-12) << name << " " << p.v;
  }
}

TEST(Curve, NoFrictionIsZero) {
  auto model = make("none");
  for (const CurvePoint& p : steady_state_curve(*model)) EXPECT_EQ(p.force, 0.0);
}

TEST(Curve, CoefficientsAreTakenAtTheGivenTime) {
  auto model = make("coulomb", {{"a_c", "6 + sin(0.05*t)"}});
  CurveOptions options;
  options.time = 30;
  for (const CurvePoint& p : steady_state_curve(*model, options))
    EXPECT_NEAR(std::abs(p.force), 6 + std::sin(1.5), 1e-14);
}

TEST(Curve, RejectsBadOptions) {
  auto model = make("coulomb");
  EXPECT_THROW(steady_state_curve(*model, {0.0, 10, 0}), std::invalid_argument);
  EXPECT_THROW(steady_state_curve(*model, {1.0, 1, 0}), std::invalid_argument);
  EXPECT_THROW(steady_state_curve(*model, {1.0, 10, 0, -1}), std::invalid_argument);
}

// the loop's net work per cycle, N m (> 0: the contact dissipates)
double cycle_work(const std::vector<HysteresisPoint>& loop, std::size_t begin, std::size_t end) {
  double work = 0;
  for (std::size_t k = begin + 1; k < end; ++k)
    work += 0.5 * (loop[k].force + loop[k - 1].force) * (loop[k].x - loop[k - 1].x);
  return work;
}

TEST(Hysteresis, DahlLoopConvergesToTheAnalyticLoop) {
  // x = A sin(w t), A = L/2 (L = a_c/sigma0): each half cycle forgets the past by e^{-2A/L},
  // so the loop settles to the symmetric one with peak F* = a_c tanh(A/L), and on the way
  // down it crosses x = 0 at -a_c + (a_c + F*) e^{-A/L}
  auto model = make("dahl");
  const double a_c = 5, ratio = 0.5;
  HysteresisOptions options;
  options.cycles = 10;
  const auto loop = presliding_hysteresis(*model, options);
  const std::size_t per_cycle = 1000;  // 1 Hz at 1 ms
  ASSERT_EQ(loop.size(), 10 * per_cycle);
  const std::size_t last = 9 * per_cycle;
  const double peak = a_c * std::tanh(ratio);
  const double down_at_zero = -a_c + (a_c + peak) * std::exp(-ratio);
  EXPECT_NEAR(loop[last + 249].x, 0.5 * model->presliding_length(0), 1e-15);
  EXPECT_NEAR(loop[last + 249].force, peak, 1e-6);
  EXPECT_NEAR(loop[last + 749].force, -peak, 1e-6);
  EXPECT_NEAR(loop[last + 499].x, 0.0, 1e-15);
  EXPECT_NEAR(loop[last + 499].force, down_at_zero, 1e-6);
  EXPECT_NEAR(loop[last + 999].force, -down_at_zero, 1e-6);
  // the loop encloses area: the contact dissipates
  EXPECT_GT(cycle_work(loop, last - 1, last + per_cycle), 0.1 * peak * 2e-5);
  for (const auto& p : loop) EXPECT_LT(std::abs(p.force), a_c);
}

TEST(Hysteresis, LugreLoopHasTheRestStiffness) {
  auto model = make("lugre", {{"sigma0", "1e6"}});
  HysteresisOptions options;
  options.amplitude = 1e-3 * model->presliding_length(0);  // deep in pre-sliding
  options.frequency = 1;                                   // rad/s: the sigma1 term is negligible
  options.cycles = 1;
  const auto loop = presliding_hysteresis(*model, options);
  for (std::size_t k = 0; k < loop.size(); k += 97)
    EXPECT_NEAR(loop[k].force, 1e6 * loop[k].x, 2e-3 * 1e6 * options.amplitude) << k;
}

TEST(Hysteresis, NeedsAPreslidingRegimeOrAnAmplitude) {
  auto model = make("coulomb");
  EXPECT_THROW(presliding_hysteresis(*model), std::invalid_argument);
  HysteresisOptions options;
  options.amplitude = 1e-3;
  options.cycles = 1;
  EXPECT_EQ(presliding_hysteresis(*model, options).size(), 1000u);
}

}  // namespace
}  // namespace sliderlab::friction
