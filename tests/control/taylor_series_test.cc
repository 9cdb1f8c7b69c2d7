// Truncated series at s = 0: e^{-Td s} term by term, and the Cauchy product.
#include "control/taylor_series.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sliderlab::control {
namespace {

// a few multiplications and divisions of exact inputs
constexpr double kRounding = 1e-15;

TEST(TaylorSeries, DelayIsTheExponentialSeries) {
  const double Td = 0.2;
  const std::vector<double> c = delay_series(Td, 5);
  ASSERT_EQ(c.size(), 5u);
  double factorial = 1.0;
  for (int k = 0; k < 5; ++k) {
    if (k > 0) factorial *= k;
    EXPECT_NEAR(c[static_cast<size_t>(k)], std::pow(-Td, k) / factorial, kRounding) << k;
  }
  EXPECT_EQ(delay_series(0.0, 3), (std::vector<double>{1.0, 0.0, 0.0}));
}

TEST(TaylorSeries, ProductOfDelaysAddsTheDelays) {
  // e^{-a s} e^{-b s} = e^{-(a + b) s}
  const std::vector<double> product = series_product(delay_series(0.2, 6), delay_series(0.3, 4));
  const std::vector<double> sum = delay_series(0.5, 4);
  ASSERT_EQ(product.size(), 4u);  // as long as the shorter factor
  for (size_t k = 0; k < 4; ++k) EXPECT_NEAR(product[k], sum[k], kRounding) << k;
}

TEST(TaylorSeries, ProductWithGeometricSeries) {
  // (1 + s) * 1/(1 - s) = 1 + 2 s + 2 s^2 + ...
  const std::vector<double> product = series_product({1, 1, 0, 0}, {1, 1, 1, 1});
  EXPECT_EQ(product, (std::vector<double>{1, 2, 2, 2}));
}

}  // namespace
}  // namespace sliderlab::control
