// Polynomial and TransferFunction basics the design engine relies on.
#include "control/polynomial.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "control/transfer_function.h"

namespace sliderlab::control {
namespace {

constexpr double kTight = 1e-12;

TEST(Polynomial, StorageIsAscendingAndTrimmed) {
  const Polynomial p{2.0, 3.0, 0.0, 0.0};  // 3 s + 2
  EXPECT_EQ(p.degree(), 1);
  EXPECT_EQ(p.ascending(), (std::vector<double>{2.0, 3.0}));
  EXPECT_EQ(p.descending(), (std::vector<double>{3.0, 2.0}));
  EXPECT_EQ(Polynomial::from_descending({1.0, -0.41, -0.1}).ascending(),
            (std::vector<double>{-0.1, -0.41, 1.0}));
  EXPECT_TRUE(Polynomial().is_zero());
  EXPECT_EQ(Polynomial().degree(), -1);
  EXPECT_EQ(Polynomial().descending(), (std::vector<double>{0.0}));
  EXPECT_EQ(Polynomial::monomial(3, 2.0).ascending(), (std::vector<double>{0, 0, 0, 2.0}));
  EXPECT_EQ(p.coefficient(5), 0.0);
  EXPECT_EQ(p.coefficient(-1), 0.0);
}

TEST(Polynomial, EvaluationAndDerivative) {
  const Polynomial p = Polynomial::from_descending({1.0, 2.0, 3.0});  // s^2 + 2s + 3
  EXPECT_DOUBLE_EQ(p(2.0), 11.0);
  const std::complex<double> v = p(std::complex<double>(0.0, 1.0));  // -1 + 2j + 3
  EXPECT_NEAR(v.real(), 2.0, kTight);
  EXPECT_NEAR(v.imag(), 2.0, kTight);
  EXPECT_EQ(p.derivative().descending(), (std::vector<double>{2.0, 2.0}));
  EXPECT_EQ(Polynomial::from_descending({1.0, 2.0, 0.0, 0.0}).shifted_down(2).descending(),
            (std::vector<double>{1.0, 2.0}));
  EXPECT_TRUE(p.shifted_down(5).is_zero());
}

TEST(Polynomial, Arithmetic) {
  const Polynomial a{1.0, 1.0};  // s + 1
  const Polynomial b{2.0, 1.0};  // s + 2
  EXPECT_EQ((a * b).descending(), (std::vector<double>{1.0, 3.0, 2.0}));
  EXPECT_EQ((a + b).descending(), (std::vector<double>{2.0, 3.0}));
  EXPECT_EQ((a - a).degree(), -1);
  EXPECT_EQ((2.0 * a).descending(), (std::vector<double>{2.0, 2.0}));
  EXPECT_TRUE((a * Polynomial()).is_zero());
}

TEST(Polynomial, RootsAreSortedByRealPartDescending) {
  const auto r = Polynomial::from_descending({1.0, 3.0, 2.0}).roots();  // -1, -2
  ASSERT_EQ(r.size(), 2u);
  EXPECT_NEAR(r[0].real(), -1.0, kTight);
  EXPECT_NEAR(r[1].real(), -2.0, kTight);
  const auto c = Polynomial::from_descending({1.0, 2.0, 5.0}).roots();  // -1 +- 2j
  ASSERT_EQ(c.size(), 2u);
  EXPECT_NEAR(c[0].real(), -1.0, kTight);
  EXPECT_NEAR(c[0].imag(), 2.0, kTight);
  EXPECT_NEAR(c[1].imag(), -2.0, kTight);
  EXPECT_TRUE(Polynomial{4.0}.roots().empty());
}

TEST(Polynomial, Hurwitz) {
  EXPECT_TRUE(Polynomial::from_descending({1.0, 2.0, 3.0}).is_hurwitz());
  EXPECT_TRUE(Polynomial{1.0}.is_hurwitz());
  EXPECT_FALSE(Polynomial().is_hurwitz());
  EXPECT_FALSE(Polynomial::from_descending({1.0, 0.0}).is_hurwitz());       // root at 0
  EXPECT_FALSE(Polynomial::from_descending({1.0, 0.0, 1.0}).is_hurwitz());  // +-j
  EXPECT_FALSE(Polynomial::from_descending({1.0, -1.0}).is_hurwitz());
}

TEST(Polynomial, ToStringHighestPowerFirst) {
  EXPECT_EQ(Polynomial::from_descending({2.5, 0.0, 1.0, -0.5}).to_string(), "2.5 s^3 + s - 0.5");
  EXPECT_EQ(Polynomial::from_descending({-1.0, 0.0}).to_string(), "-s");
  EXPECT_EQ(Polynomial().to_string(), "0");
}

TEST(TransferFunction, TaylorSeriesAtZero) {
  // 1/(1+s) = 1 - s + s^2 - ...
  const TransferFunction g{Polynomial{1.0}, Polynomial{1.0, 1.0}};
  const auto c = g.taylor(4);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_DOUBLE_EQ(c[0], 1.0);
  EXPECT_DOUBLE_EQ(c[1], -1.0);
  EXPECT_DOUBLE_EQ(c[2], 1.0);
  EXPECT_DOUBLE_EQ(c[3], -1.0);
  // (4.8s+4)/(s+2)^2: value 1, slope 4.8/4 - 4*4/16 = 0.2
  const auto t = TransferFunction::from_descending({4.8, 4.0}, {1.0, 4.0, 4.0}).taylor(2);
  EXPECT_NEAR(t[0], 1.0, kTight);
  EXPECT_NEAR(t[1], 0.2, kTight);
  EXPECT_THROW((TransferFunction{Polynomial{1.0}, Polynomial{0.0, 1.0}}.taylor(2)),
               std::domain_error);
}

TEST(TransferFunction, Basics) {
  const auto g = TransferFunction::from_descending({2.0, 4.0}, {2.0, 2.0, 8.0});
  EXPECT_DOUBLE_EQ(g.dc_gain(), 0.5);
  EXPECT_EQ(g.relative_degree(), 1);
  EXPECT_TRUE(g.is_strictly_proper());
  const auto n = g.normalized();
  EXPECT_EQ(n.den.descending(), (std::vector<double>{1.0, 1.0, 4.0}));
  EXPECT_EQ(n.num.descending(), (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(g.to_string(), "(2 s + 4) / (2 s^2 + 2 s + 8)");
}

}  // namespace
}  // namespace sliderlab::control
