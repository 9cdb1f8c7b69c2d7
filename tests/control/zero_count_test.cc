// Zero counts on polynomials whose roots are known, on the imaginary axis, and on the
// delayed integrator against Lambert W.
#include "control/zero_count.h"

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
constexpr double kRootTolerance = 1e-8;  // Newton converged to 1e-14; the count confirms

// principal branch of Lambert W by Halley's iteration (start near the branch point)
cd lambert_w0(cd z) {
  cd w = std::abs(z) < 0.3 ? z : -1.0 + std::sqrt(2.0 * (std::exp(1.0) * z + 1.0));
  for (int i = 0; i < 100; ++i) {
    const cd e = std::exp(w);
    const cd f = w * e - z;
    const cd step = f / (e * (w + 1.0) - (w + 2.0) * f / (2.0 * w + 2.0));
    w -= step;
    if (std::abs(step) < 1e-15 * (1.0 + std::abs(w))) break;
  }
  return w;
}

TEST(RootCount, PolynomialsAndAxisRoots) {
  // (s - 1)(s + 2)(s^2 + s + 1): one zero on the right
  const Polynomial p = Polynomial{-1.0, 1.0} * Polynomial{2.0, 1.0} * Polynomial{1.0, 1.0, 1.0};
  EXPECT_EQ(control::count_zeros_right_of(p).right, 1);
  EXPECT_EQ(control::count_zeros_right_of(p, 1.5).right, 0);
  EXPECT_EQ(control::count_zeros_right_of(p, -1.5).right, 3);
  // (s^2 + 4)(s + 1): zeros at +-2j on the axis, none to the right
  const control::ZeroCount axis =
      control::count_zeros_right_of(Polynomial{4.0, 0.0, 1.0} * Polynomial{1.0, 1.0});
  EXPECT_EQ(axis.right, 0);
  ASSERT_EQ(axis.on_line.size(), 1u);
  EXPECT_NEAR(axis.on_line.front(), 2.0, 1e-6);
  // s (s + e^{-0.2 s}): the zero at the origin is on the axis, the rest on the left
  const QuasiPolynomial origin =
      QuasiPolynomial(Polynomial{0.0, 0.0, 1.0}) + QuasiPolynomial(Polynomial{0.0, 1.0}, 0.2);
  const control::ZeroCount at_origin = control::count_zeros_right_of(origin);
  EXPECT_EQ(at_origin.right, 0);
  ASSERT_EQ(at_origin.on_line.size(), 1u);
  EXPECT_NEAR(at_origin.on_line.front(), 0.0, 1e-9);
}

TEST(RootCount, NeutralQuasiPolynomialIsRefused) {
  const QuasiPolynomial neutral =
      QuasiPolynomial(Polynomial{1.0, 1.0}) + QuasiPolynomial(Polynomial{0.0, 0.5}, 0.1);
  EXPECT_THROW(control::count_zeros_right_of(neutral), std::invalid_argument);
}

// s + P e^{-Td s}: the rightmost root is W0(-P Td)/Td; stable iff P Td < pi/2
TEST(RootCount, DelayedIntegratorMatchesLambertW) {
  const double Td = 0.2;
  for (double P : {1.0, 4.0, 7.0, 7.8, 7.9, 9.0, 15.0}) {
    SCOPED_TRACE("P = " + std::to_string(P));
    const QuasiPolynomial q =
        QuasiPolynomial(Polynomial{0.0, 1.0}) + QuasiPolynomial(Polynomial{P}, Td);
    const cd expected = lambert_w0(cd(-P * Td, 0.0)) / Td;
    ASSERT_LT(std::abs(expected * std::exp(expected * Td) + P), 1e-9);
    const control::RightmostRoots rightmost = control::rightmost_roots(q);
    ASSERT_FALSE(rightmost.roots.empty());
    EXPECT_TRUE(rightmost.verified);
    EXPECT_NEAR(rightmost.roots.front().real(), expected.real(), kRootTolerance);
    EXPECT_NEAR(rightmost.roots.front().imag(), std::abs(expected.imag()), kRootTolerance);
    // P Td < pi/2 stable, else one conjugate pair per crossing: two zeros
    EXPECT_EQ(control::count_zeros_right_of(q).right, P * Td < kPi / 2 ? 0 : 2);
  }
}

// a delay-free quasi-polynomial takes the polynomial's roots, with their multiplicity
TEST(RootCount, DelayFreeRightmostRootsKeepMultiplicity) {
  // (s + 2)^2 (s + 5)
  const Polynomial p = Polynomial{2.0, 1.0} * Polynomial{2.0, 1.0} * Polynomial{5.0, 1.0};
  const control::RightmostRoots r = control::rightmost_roots(p);
  ASSERT_EQ(r.roots.size(), 2u);
  EXPECT_TRUE(r.verified);
  EXPECT_NEAR(r.roots[0].real(), -2.0, 1e-6);
  EXPECT_EQ(r.multiplicity[0], 2);
  EXPECT_NEAR(r.roots[1].real(), -5.0, kRootTolerance);
  EXPECT_EQ(r.multiplicity[1], 1);
}

}  // namespace
}  // namespace sliderlab
