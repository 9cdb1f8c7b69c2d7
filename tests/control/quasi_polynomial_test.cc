// Quasi-polynomial algebra against direct evaluation, orders of zeros at the origin, and
// the radius past which the principal term dominates.
#include "control/quasi_polynomial.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

namespace sliderlab {
namespace {

using control::Polynomial;
using control::QuasiPolynomial;
using cd = std::complex<double>;
constexpr double kRounding = 1e-14;  // a few ulps of the values compared

TEST(QuasiPolynomial, MergesEqualDelaysAndEvaluates) {
  const QuasiPolynomial a(Polynomial{1.0, 1.0});        // s + 1
  const QuasiPolynomial b(Polynomial{2.0}, 0.5);        // 2 e^{-0.5 s}
  const QuasiPolynomial sum = a + b + b - b * 2.0 + b;  // s + 1 + 2 e^{-0.5 s}
  ASSERT_EQ(sum.terms().size(), 2u);
  const cd s(0.3, 1.7);
  EXPECT_NEAR(std::abs(sum(s) - (s + 1.0 + 2.0 * std::exp(-0.5 * s))), 0.0, kRounding);
  const QuasiPolynomial product = a * b;  // (s + 1) 2 e^{-0.5 s}
  EXPECT_NEAR(std::abs(product(s) - (s + 1.0) * 2.0 * std::exp(-0.5 * s)), 0.0, kRounding);
  // derivative against a central difference
  const cd h(1e-6, 0.0);
  const cd numeric = (sum(s + h) - sum(s - h)) / (2.0 * h);
  EXPECT_NEAR(std::abs(sum.derivative(s) - numeric), 0.0, 1e-8);
  EXPECT_TRUE((a - a).is_zero());
}

TEST(QuasiPolynomial, OrderAtOriginSeesCancellingDelays) {
  // s (1 - e^{-s}) has a double zero at 0; s^2 - 0.8 s + (4.8 s + 4)(1 - e^{-0.2 s}) too
  const QuasiPolynomial s_poly(Polynomial{0.0, 1.0});
  const QuasiPolynomial window = s_poly - s_poly.delayed(1.0);
  EXPECT_EQ(window.order_at_origin(), 2);
  const QuasiPolynomial n(Polynomial{4.0, 4.8});
  const QuasiPolynomial den = QuasiPolynomial(Polynomial{0.0, -0.8, 1.0}) + n - n.delayed(0.2);
  EXPECT_EQ(den.order_at_origin(), 2);
  EXPECT_EQ(QuasiPolynomial(Polynomial{1.0, 1.0}).order_at_origin(), 0);
}

TEST(QuasiPolynomial, NormalizedMovesTheLeastDelayToZeroAndKeepsTheZeros) {
  // e^{-0.3 s} (s + 2) + 3 e^{-0.5 s}: times e^{0.3 s} it is s + 2 + 3 e^{-0.2 s}
  const QuasiPolynomial q =
      QuasiPolynomial(Polynomial{2.0, 1.0}, 0.3) + QuasiPolynomial(Polynomial{3.0}, 0.5);
  const QuasiPolynomial n = q.normalized();
  ASSERT_EQ(n.terms().size(), 2u);
  EXPECT_EQ(n.terms().front().delay, 0.0);
  EXPECT_NEAR(n.terms().back().delay, 0.2, kRounding);
  EXPECT_TRUE(n.is_retarded());
  const cd s(-0.4, 2.5);
  EXPECT_NEAR(std::abs(n(s) - q(s) * std::exp(0.3 * s)), 0.0, 1e-13);
  // a delayed term of the principal degree makes it neutral
  EXPECT_FALSE((q + QuasiPolynomial(Polynomial{0.0, 0.5}, 0.9)).normalized().is_retarded());
}

TEST(QuasiPolynomial, SignificantDegreeIgnoresRoundingResidue) {
  EXPECT_EQ(control::significant_degree(Polynomial{1.0, 2.0, 1e-17}), 1);
  EXPECT_EQ(control::significant_degree(Polynomial{1.0, 2.0, 1e-10}), 2);
}

// Past the radius, |Q - lead s^n| <= fraction |lead s^n| on the half plane Re s >= sigma:
// checked on the circle |s| = r itself, where the bound is tightest.
TEST(QuasiPolynomial, DominanceRadiusBoundsTheLowerTerms) {
  // 2 s^3 + 5 s + 1 + (4 s^2 - 3) e^{-0.4 s}
  const QuasiPolynomial q = QuasiPolynomial(Polynomial{1.0, 5.0, 0.0, 2.0}) +
                            QuasiPolynomial(Polynomial{-3.0, 0.0, 4.0}, 0.4);
  for (const double sigma : {0.0, -1.0}) {
    for (const double fraction : {0.5, 1.0}) {
      SCOPED_TRACE("sigma = " + std::to_string(sigma) + ", fraction " + std::to_string(fraction));
      const double r = control::dominance_radius(q, sigma, fraction);
      ASSERT_GT(r, 0.0);
      for (int k = 0; k <= 200; ++k) {
        const double angle = std::numbers::pi * (k / 100.0 - 1.0);
        const cd s = std::polar(r, angle);
        if (s.real() < sigma) continue;
        const cd lead = 2.0 * s * s * s;
        EXPECT_LE(std::abs(q(s) - lead), fraction * std::abs(lead) * (1 + 1e-12));
      }
    }
  }
}

}  // namespace
}  // namespace sliderlab
