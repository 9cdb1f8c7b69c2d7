// The shared realisation: C (sI - A)^{-1} B + D reproduces the transfer function, the
// form is the controllable canonical one, and a series connection multiplies.
#include "control/state_space.h"

#include <gtest/gtest.h>

#include <complex>
#include <stdexcept>

namespace sliderlab::control {
namespace {

using Complex = std::complex<double>;

// relative agreement of a realisation's frequency response with the rational function
constexpr double kResponse = 1e-12;

Complex response(const StateSpace& ss, Complex s) {
  const auto n = ss.A.rows();
  const Eigen::MatrixXcd resolvent =
      (s * Eigen::MatrixXcd::Identity(n, n) - ss.A.cast<Complex>()).inverse();
  return (ss.C.cast<Complex>() * resolvent * ss.B.cast<Complex>())(0, 0) + ss.D;
}

const Complex kPoints[] = {{0.3, 0.7}, {-0.2, 2.0}, {1.5, -0.4}, {0.0, 1.5}};

TEST(StateSpace, RealisesProperFunctionsExactly) {
  // non-monic denominator, feedthrough, unstable pole, a pure gain
  for (const TransferFunction& g : {TransferFunction::from_descending({6}, {1, 4, 3}),
                                    TransferFunction::from_descending({4.8, 4}, {2, -1.6}),
                                    TransferFunction::from_descending({1, 2, 3}, {1, 0.5, 0.25}),
                                    TransferFunction::gain(2.5)}) {
    const StateSpace ss = realise(g);
    EXPECT_EQ(ss.order(), g.den.degree()) << g.to_string();
    for (const Complex s : kPoints)
      EXPECT_LT(std::abs(response(ss, s) - g(s)), kResponse * std::abs(g(s))) << g.to_string();
  }
}

TEST(StateSpace, ControllableCanonicalForm) {
  // (2 s^2 + 3 s + 1)/(s^2 + 4 s + 5): D = 2, remainder (3 - 8) s + (1 - 10)
  const StateSpace ss = realise(TransferFunction::from_descending({2, 3, 1}, {1, 4, 5}));
  EXPECT_EQ(ss.A(0, 0), 0.0);
  EXPECT_EQ(ss.A(0, 1), 1.0);
  EXPECT_EQ(ss.A(1, 0), -5.0);
  EXPECT_EQ(ss.A(1, 1), -4.0);
  EXPECT_EQ(ss.B(0), 0.0);
  EXPECT_EQ(ss.B(1), 1.0);
  EXPECT_EQ(ss.C(0), -9.0);
  EXPECT_EQ(ss.C(1), -5.0);
  EXPECT_EQ(ss.D, 2.0);
}

TEST(StateSpace, SeriesMultiplies) {
  const TransferFunction a = TransferFunction::from_descending({1, 2}, {1, 3});
  const TransferFunction b = TransferFunction::from_descending({5}, {1, 1, 4});
  const StateSpace ss = series(realise(a), realise(b));
  EXPECT_EQ(ss.order(), 3);
  for (const Complex s : kPoints)
    EXPECT_LT(std::abs(response(ss, s) - a(s) * b(s)), kResponse * std::abs(a(s) * b(s)));
}

TEST(StateSpace, RejectsImproperAndZeroDenominators) {
  EXPECT_THROW(realise(TransferFunction::from_descending({1, 0, 0}, {1, 1})),
               std::invalid_argument);
  EXPECT_THROW(realise(TransferFunction{Polynomial{1.0}, Polynomial{}}), std::invalid_argument);
}

}  // namespace
}  // namespace sliderlab::control
