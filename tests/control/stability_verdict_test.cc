// The verdict against root counts known on paper, Nyquist against the count, the Smith
// predictor stabilising an unstable internal controller, and the critical gain of the
// delayed integrator (pi/(2 Td) on K).
#include "control/stability_verdict.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <string>

namespace sliderlab {
namespace {

using control::LoopModel;
using control::PlantModel;
using control::Polynomial;
using control::QuasiPolynomial;
using control::TransferFunction;
using cd = std::complex<double>;
constexpr double kPi = std::numbers::pi;
constexpr double kMarginTolerance = 1e-6;  // the paper values, ratio or rad/s

// L = K e^{-Td s}/s as a loop with the integrator as its open-loop mode
LoopModel delayed_integrator(double K, double Td) {
  return {"test", QuasiPolynomial(Polynomial{K}, Td), QuasiPolynomial(Polynomial{0.0, 1.0}),
          Polynomial{1.0}, "K e^{-Td s}/s"};
}

TEST(Verdict, NyquistAgreesWithTheRootCountOnBothSidesOfTheCriticalGain) {
  const double Td = 0.2, critical = kPi / (2 * Td);
  for (double factor : {0.5, 0.99, 1.01, 2.0, 4.0}) {
    SCOPED_TRACE("factor = " + std::to_string(factor));
    const control::Verdict v = control::stability(delayed_integrator(factor * critical, Td));
    EXPECT_EQ(v.stable, factor < 1);
    EXPECT_TRUE(v.nyquist_agrees);
    EXPECT_EQ(v.origin_poles, 1);
  }
}

// C0v = (4.8 s + 4)/(s - 0.8) (section 4.5) is unstable; the predictor must stabilise it
TEST(Verdict, SmithPredictorStabilisesAnUnstableInternalController) {
  const TransferFunction c0v = TransferFunction::from_descending({4.8, 4}, {1, -0.8});
  const TransferFunction t0v = TransferFunction::from_descending({4.8, 4}, {1, 4, 4});
  const TransferFunction c0p = TransferFunction::from_descending({7.8, 9}, {1, -1.8});
  const PlantModel plant{5.0, 0.2, 5.0, 0.2};
  const LoopModel velocity = control::smith_velocity_loop(c0v, plant);
  const control::Verdict v = control::stability(velocity);
  EXPECT_TRUE(v.stable);
  EXPECT_TRUE(v.nyquist_agrees);
  EXPECT_EQ(v.origin_poles, 2);  // the window term cancels C0v's pole: integral action
  // matched models: the closed loop is T0v's (s + 2)^2, delay-free
  EXPECT_FALSE(velocity.characteristic().has_delays());
  ASSERT_FALSE(v.rightmost.roots.empty());
  EXPECT_NEAR(v.rightmost.roots.front().real(), -2.0, 1e-6);
  EXPECT_EQ(v.rightmost.multiplicity.front(), 2);

  const LoopModel position = control::smith_position_loop(c0p, c0v, t0v, plant);
  const control::Verdict p = control::stability(position);
  EXPECT_TRUE(p.stable);
  EXPECT_TRUE(p.nyquist_agrees);
  EXPECT_EQ(p.open_loop_unstable, 1);  // C_p itself is unstable: one counterclockwise turn
  EXPECT_EQ(p.encirclements, -1);

  // Clearing the denominators of 1 + C_p T_v/s blindly keeps C0p's denominator s - 1.8 as a
  // factor of the "characteristic": a root at 1.8 that is no mode of the realisation.
  const control::QuasiRational one{Polynomial{1.0}, Polynomial{1.0}};
  const control::QuasiRational c0 = control::QuasiRational::from(c0p);
  const control::QuasiRational predictor{QuasiPolynomial(t0v.den) - QuasiPolynomial(t0v.num, 0.2),
                                         t0v.den * Polynomial{0.0, 1.0}};
  const control::QuasiRational inner = one + c0 * predictor;
  const control::QuasiRational naive_cp{c0.num * inner.den, c0.den * inner.num};
  const control::QuasiRational tv{QuasiPolynomial(c0v.num, 0.2), velocity.characteristic()};
  const control::QuasiRational naive_loop =
      naive_cp * tv * control::QuasiRational{Polynomial{1.0}, Polynomial{0.0, 1.0}};
  const QuasiPolynomial naive = naive_loop.den + naive_loop.num;
  EXPECT_LT(std::abs(naive(cd(1.8, 0.0))), 1e-9 * naive.magnitude(cd(1.8, 0.0)));
  EXPECT_GE(control::count_zeros_right_of(naive, 1e-6).right, 1);
}

// a hidden mode in the right half plane makes the loop unstable though L looks stable
TEST(Verdict, HiddenModesCount) {
  LoopModel m = delayed_integrator(1.0, 0.2);
  m.hidden_modes = Polynomial{-0.5, 1.0};  // s - 0.5
  const control::Verdict v = control::stability(m);
  EXPECT_FALSE(v.stable);
  EXPECT_EQ(v.unstable_roots, 1);
  ASSERT_FALSE(v.rightmost.roots.empty());
  EXPECT_NEAR(v.rightmost.roots.front().real(), 0.5, 1e-12);
}

// K e^{-Td s}/s loses stability at K Td = pi/2: from below the gain may grow by the gain
// margin, from above it must drop by the lower one; either way to the same gain.
TEST(CriticalGain, DelayedIntegratorReachesPiOverTwoTd) {
  const double Td = 0.2, critical = kPi / (2 * Td);
  for (const double K : {2.0, 4.0, 10.0}) {
    SCOPED_TRACE("K = " + std::to_string(K));
    const auto c = control::critical_gain(delayed_integrator(K, Td));
    ASSERT_TRUE(c.has_value());
    EXPECT_NEAR(K * c->factor, critical, kMarginTolerance);
    EXPECT_TRUE(c->below_stable);
    EXPECT_FALSE(c->above_stable);
  }
  // without delay the loop stays stable for every gain
  EXPECT_FALSE(control::critical_gain(delayed_integrator(4.0, 0.0)).has_value());
}

TEST(Analyze, NyquistCurveIsSortedAndHoldsTheExactCrossovers) {
  const control::LoopAnalysis a = control::analyze(delayed_integrator(4.0, 0.2));
  ASSERT_FALSE(a.nyquist.empty());
  EXPECT_DOUBLE_EQ(a.nyquist.front().omega, 1e-3);
  EXPECT_TRUE(std::is_sorted(a.nyquist.begin(), a.nyquist.end(),
                             [](const control::NyquistPoint& x, const control::NyquistPoint& y) {
                               return x.omega < y.omega;
                             }));
  for (const double w : {a.margins.gain_crossover_omega, a.margins.phase_crossover_omega})
    EXPECT_TRUE(std::any_of(a.nyquist.begin(), a.nyquist.end(),
                            [&](const control::NyquistPoint& p) { return p.omega == w; }))
        << "w = " << w;
  EXPECT_TRUE(a.verdict.stable);
}

}  // namespace
}  // namespace sliderlab
