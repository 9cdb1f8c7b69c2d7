// The observer family of section 3.2: g' is g's derivative and lies in the first and
// third quadrants, the condition for stable error dynamics (3.7).
#include "control/observer_function.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sliderlab::control {
namespace {

class ObserverFunctionTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ObserverFunctionTest, DerivativeMatchesAndLiesInFirstAndThirdQuadrants) {
  const ObserverFunctionInfo* info = find_observer_function(GetParam());
  ASSERT_NE(info, nullptr);
  const auto g = info->make({2.0, 1.5, 1.25});
  for (double v = -3.0; v <= 3.0; v += 0.0625) {
    if (std::abs(v) < 0.1) continue;
    const double h = 1e-6;
    const double numeric = (g->g(v + h) - g->g(v - h)) / (2 * h);
    EXPECT_NEAR(g->dg(v), numeric, 1e-6 * std::max(1.0, std::abs(numeric))) << v;
    EXPECT_GE(g->dg(v) * v, 0.0) << v;
  }
}

INSTANTIATE_TEST_SUITE_P(Family, ObserverFunctionTest,
                         ::testing::Values("power", "logcosh", "atan", "even_power"));

TEST(ObserverFunction, ClosedFormsOfTheThesis) {
  const auto logcosh = find_observer_function("logcosh")->make({5.0, 1, 1});
  EXPECT_NEAR(logcosh->g(0.7), 5 * std::log(std::cosh(0.7)), 1e-12);
  EXPECT_NEAR(logcosh->g(800.0), 5 * (800 - std::log(2.0)), 1e-9);  // no overflow
  const auto power = find_observer_function("power")->make({5.0, 1.2, 1});
  EXPECT_NEAR(power->g(-2.0), 5 * std::pow(2.0, 1.2), 1e-12);
  const auto atan = find_observer_function("atan")->make({3.0, 1, 1});
  EXPECT_NEAR(atan->g(1.0), 3 * (std::atan(1.0) - 0.5 * std::log(2.0)), 1e-12);
  EXPECT_EQ(find_observer_function("no-such"), nullptr);
}

}  // namespace
}  // namespace sliderlab::control
