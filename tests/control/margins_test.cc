// Margins of the delayed integrator K e^{-Td s}/s, all known on paper:
// |L(j w)| = K/w, arg L = -pi/2 - w Td.
#include "control/margins.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <utility>

namespace sliderlab {
namespace {

using control::Polynomial;
using control::QuasiPolynomial;
constexpr double kPi = std::numbers::pi;
constexpr double kMarginTolerance = 1e-6;  // the paper values, rad, s or ratio

control::QuasiRational delayed_integrator(double K, double Td) {
  return {QuasiPolynomial(Polynomial{K}, Td), QuasiPolynomial(Polynomial{0.0, 1.0})};
}

TEST(Margins, DelayedIntegratorMatchesThePaper) {
  for (const auto& [K, Td] : {std::pair{1.0, 0.2}, {4.0, 0.2}, {2.0, 0.5}, {0.3, 1.0}}) {
    SCOPED_TRACE("K = " + std::to_string(K) + ", Td = " + std::to_string(Td));
    const control::Margins m = control::margins(delayed_integrator(K, Td));
    EXPECT_NEAR(m.gain_crossover_omega, K, kMarginTolerance);
    EXPECT_NEAR(m.phase_margin, kPi / 2 - K * Td, kMarginTolerance);
    // extra delay PM/wc; the total delay the loop tolerates is Td + that = pi/(2K)
    EXPECT_NEAR(m.delay_margin, (kPi / 2 - K * Td) / K, kMarginTolerance);
    EXPECT_NEAR(Td + m.delay_margin, kPi / (2 * K), kMarginTolerance);
    EXPECT_NEAR(m.phase_crossover_omega, kPi / (2 * Td), kMarginTolerance);
    EXPECT_NEAR(m.gain_margin, kPi / (2 * K * Td), kMarginTolerance);
  }
  // without delay: no phase crossover, delay margin pi/(2K)
  const control::Margins m = control::margins(delayed_integrator(2.0, 0.0));
  EXPECT_TRUE(std::isinf(m.gain_margin));
  EXPECT_NEAR(m.delay_margin, kPi / 4, kMarginTolerance);
  EXPECT_NEAR(m.phase_margin, kPi / 2, kMarginTolerance);
}

// K Td = 2 > pi/2: the first phase crossover (w Td = pi/2) has |L| = 4/pi > 1, so the gain
// must drop to pi/4; the next (w Td = 5 pi/2) has |L| = 4/(5 pi), the upper margin 5 pi/4.
TEST(Margins, UnstableLoopHasALowerGainMargin) {
  const double K = 10.0, Td = 0.2;
  const control::Margins m = control::margins(delayed_integrator(K, Td));
  EXPECT_NEAR(m.lower_gain_margin, kPi / (2 * K * Td), kMarginTolerance);
  EXPECT_NEAR(m.lower_phase_crossover_omega, kPi / (2 * Td), kMarginTolerance);
  EXPECT_NEAR(m.gain_margin, 5 * kPi / (2 * K * Td), kMarginTolerance);
  EXPECT_NEAR(m.phase_crossover_omega, 5 * kPi / (2 * Td), kMarginTolerance);
  // arg L at the crossover w = K is -pi/2 - 2: a negative phase margin, wrapped to (-pi, pi]
  EXPECT_NEAR(m.phase_margin, kPi / 2 - K * Td, kMarginTolerance);
  // the delay that brings -1 onto the curve again is the phase margin taken in [0, 2 pi)
  EXPECT_NEAR(m.delay_margin, (5 * kPi / 2 - K * Td) / K, kMarginTolerance);
}

TEST(Margins, CrossoversAreOnTheCurve) {
  const control::QuasiRational loop = delayed_integrator(4.0, 0.2);
  const control::Margins m = control::margins(loop);
  ASSERT_EQ(m.gain_crossovers.size(), 1u);
  EXPECT_NEAR(std::abs(loop({0.0, m.gain_crossovers.front().omega})), 1.0, 1e-12);
  ASSERT_FALSE(m.phase_crossovers.empty());
  for (const control::Crossing& c : m.phase_crossovers) {
    EXPECT_LT(c.value.real(), 0.0);
    EXPECT_NEAR(c.value.imag(), 0.0, 1e-12 * std::abs(c.value));
  }
}

}  // namespace
}  // namespace sliderlab
