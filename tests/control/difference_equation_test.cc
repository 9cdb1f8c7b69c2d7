// A block's difference equation gives the outputs its LtiBlock gives (the state-space route
// and the transfer-function route agree), and a PI's equation is the textbook one.
#include "control/difference_equation.h"

#include <gtest/gtest.h>

#include <random>

#include "control/lti_block.h"

namespace sliderlab::control {
namespace {

double run_equation(const DifferenceEquation& eq, const std::vector<double>& u, size_t k) {
  // y[k] from the whole history (zeros before 0), recursively
  std::vector<double> y(k + 1, 0.0);
  for (size_t j = 0; j <= k; ++j) {
    double acc = 0;
    for (size_t i = 0; i < eq.b.size() && i <= j; ++i) acc += eq.b[i] * u[j - i];
    for (size_t i = 1; i < eq.a.size() && i <= j; ++i) acc -= eq.a[i] * y[j - i];
    y[j] = acc;
  }
  return y[k];
}

TEST(DifferenceEquation, MatchesTheBlockOnARandomInput) {
  const TransferFunction cases[] = {
      TransferFunction::from_descending({4.8, 4.0}, {1.0, -0.8}),      // 4.5's C0v
      TransferFunction::from_descending({2.0, 1.0}, {1.0, 2.0, 1.0}),  // (2s+1)/(s+1)^2
      TransferFunction::from_descending({1.0, 3.0, 2.0, 5.0}, {1.0, 4.0, 6.0, 4.0}),  // biproper
      TransferFunction::gain(3.0)};
  std::mt19937_64 engine(1);
  std::uniform_real_distribution<double> noise(-1.0, 1.0);
  std::vector<double> u(400);
  for (double& x : u) x = noise(engine);
  for (const TransferFunction& tf : cases) {
    LtiBlock block(tf, 1e-2);
    const DifferenceEquation eq = difference_equation(tf, 1e-2);
    ASSERT_EQ(eq.a.front(), 1.0);
    std::vector<double> y_block;
    for (double x : u) y_block.push_back(block.step(x));
    for (size_t k : {0u, 1u, 7u, 100u, 399u})
      EXPECT_NEAR(run_equation(eq, u, k), y_block[k], 1e-9) << tf.to_string() << " k " << k;
  }
}

// (P s + I)/s held over Ts: u[k] = P e[k] + (I Ts - P) e[k-1] + u[k-1]
TEST(DifferenceEquation, PiIsTheTextbookIncrementalForm) {
  constexpr double P = 0.75, I = 0.25, Ts = 1e-3;
  const DifferenceEquation eq =
      difference_equation(TransferFunction::from_descending({P, I}, {1, 0}), Ts);
  ASSERT_EQ(eq.b.size(), 2u);
  EXPECT_NEAR(eq.b[0], P, 1e-15);
  EXPECT_NEAR(eq.b[1], I * Ts - P, 1e-15);
  EXPECT_NEAR(eq.a[1], -1.0, 1e-15);
  EXPECT_EQ(eq.to_string("u", "e"), "u[k] = 0.75 e[k] - 0.74975 e[k-1] + 1 u[k-1]");
}

}  // namespace
}  // namespace sliderlab::control
