// The Nyquist curve against L(j w) evaluated directly, the band that holds the crossovers,
// and the encirclements against Z = P + N where Z and P are known on paper.
#include "control/frequency_response.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <string>

namespace sliderlab {
namespace {

using control::Polynomial;
using control::QuasiPolynomial;
using cd = std::complex<double>;
constexpr double kPi = std::numbers::pi;

// K e^{-Td s}/s
control::QuasiRational delayed_integrator(double K, double Td) {
  return {QuasiPolynomial(Polynomial{K}, Td), QuasiPolynomial(Polynomial{0.0, 1.0})};
}

TEST(NyquistCurve, FollowsTheLoopWithCloseConsecutivePoints) {
  const double K = 4.0, Td = 0.2;
  const auto curve = control::nyquist_curve(delayed_integrator(K, Td), 1e-2, 1e2);
  ASSERT_GE(curve.size(), 401u);  // 4 decades at 100 points each, plus refinement
  EXPECT_DOUBLE_EQ(curve.front().omega, 1e-2);
  EXPECT_NEAR(curve.back().omega, 1e2, 1e-10);
  for (size_t i = 0; i < curve.size(); ++i) {
    const double w = curve[i].omega;
    const cd expected = K * std::exp(cd(0.0, -w * Td)) / cd(0.0, w);
    EXPECT_NEAR(std::abs(curve[i].value - expected), 0.0, 1e-12 * std::abs(expected));
    if (i == 0) continue;
    EXPECT_GT(w, curve[i - 1].omega);
    // the refinement's promise: a step is short against the curve's size there
    const double small = std::min(std::abs(curve[i].value), std::abs(curve[i - 1].value));
    EXPECT_LE(std::abs(curve[i].value - curve[i - 1].value), 0.02 * (1.0 + small));
  }
  EXPECT_THROW(control::nyquist_curve(delayed_integrator(K, Td), 0.0, 1.0), std::invalid_argument);
}

TEST(FrequencyRange, TopHasALoopGainBelowOneThousandth) {
  for (const double K : {0.5, 4.0, 40.0}) {
    SCOPED_TRACE("K = " + std::to_string(K));
    const control::FrequencyRange range = control::frequency_range(delayed_integrator(K, 0.2));
    // |L(j w)| = K/w
    EXPECT_LT(K / range.omega_max, 1e-3);
    EXPECT_GT(K / range.omega_max, 1e-3 / 1.5 / 2);  // grown in steps of 1.5 from the bound
  }
  // a loop that is not strictly proper has no such band
  const control::QuasiRational biproper{QuasiPolynomial(Polynomial{1.0, 1.0}, 0.2),
                                        QuasiPolynomial(Polynomial{0.0, 1.0})};
  EXPECT_THROW(control::frequency_range(biproper), std::invalid_argument);
}

// K e^{-Td s}/s: no open-loop pole right of the indented axis (P = 0); the closed loop has
// Z = 0 below K Td = pi/2 and one pair (Z = 2) just above it, so N = Z.
TEST(Encirclements, DelayedIntegratorOnBothSidesOfTheCriticalGain) {
  const double Td = 0.2, critical = kPi / (2 * Td);
  for (const double factor : {0.5, 0.99, 1.01, 2.0}) {
    SCOPED_TRACE("factor = " + std::to_string(factor));
    const control::QuasiRational loop = delayed_integrator(factor * critical, Td);
    EXPECT_EQ(control::clockwise_encirclements(loop, 1, control::frequency_range(loop)),
              factor < 1 ? 0 : 2);
  }
}

// k/(s - 1): P = 1; the closed loop s - 1 + k is stable (Z = 0) for k > 1, so N = -1 (one
// counterclockwise turn), and unstable (Z = 1) for k < 1, so N = 0.
TEST(Encirclements, OpenLoopUnstablePoleTurnsCounterclockwise) {
  for (const double k : {0.5, 2.0, 10.0}) {
    SCOPED_TRACE("k = " + std::to_string(k));
    const control::QuasiRational loop{QuasiPolynomial(Polynomial{k}),
                                      QuasiPolynomial(Polynomial{-1.0, 1.0})};
    EXPECT_EQ(control::clockwise_encirclements(loop, 0, control::frequency_range(loop)),
              k > 1 ? -1 : 0);
  }
}

}  // namespace
}  // namespace sliderlab
