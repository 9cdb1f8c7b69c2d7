#include "control/delay_line.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace sliderlab::control {
namespace {

TEST(DelayLine, ShiftsBySampleCountExactly) {
  for (int n : {0, 1, 7, 200}) {
    DelayLine line(n);
    for (int k = 0; k < 1000; ++k) {
      const double x = std::sin(0.37 * k) + k;
      const double expected = k - n >= 0 ? std::sin(0.37 * (k - n)) + (k - n) : 0.0;
      EXPECT_EQ(line.push(x), expected) << "n = " << n << ", k = " << k;
    }
  }
}

TEST(DelayLine, WindowSumIsTheIntegralOfTheHeldInputOverTheDelay) {
  // u held over each tick: integral over [t_k - Td, t_k] = dt * (u_{k-N} + ... + u_{k-1})
  const double dt = 1e-3;
  const int n = 200;
  DelayLine line(n);
  const auto u = [](double t) { return std::cos(3.0 * t) + 0.5 * t; };
  for (int k = 0; k < 5000; ++k) {
    const double t = k * dt;
    if (k >= n) {
      // exact integral of the piecewise-constant held signal
      double integral = 0;
      for (int i = k - n; i < k; ++i) integral += u(i * dt) * dt;
      EXPECT_NEAR(line.sum() * dt, integral, 1e-12);
      // and O(dt) close to the integral of the continuous signal
      const double a = t - n * dt;
      const double continuous =
          (std::sin(3.0 * t) - std::sin(3.0 * a)) / 3.0 + 0.25 * (t * t - a * a);
      EXPECT_NEAR(line.sum() * dt, continuous, 2.0 * dt * n * dt);
    }
    line.push(u(t));
  }
}

TEST(DelayLine, RunningSumErrorStaysBoundedOverLongRuns) {
  // a plain running sum random-walks its rounding error (~ sqrt(pushes) eps max|x|);
  // re-adding the window every N pushes keeps it at ~ N eps max|x|
  const int n = 3;
  const double magnitude = 1e8;
  DelayLine line(n);
  std::uint64_t state = 12345;
  std::vector<double> pushed;
  for (int k = 0; k < 1000001; ++k) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    const double x = magnitude * (static_cast<double>(state >> 11) / 9007199254740992.0 - 0.5);
    line.push(x);
    pushed.push_back(x);
  }
  const double exact =
      pushed[pushed.size() - 1] + pushed[pushed.size() - 2] + pushed[pushed.size() - 3];
  EXPECT_NEAR(line.sum(), exact, 4.0 * n * 2.2e-16 * magnitude);
}

TEST(DelayLine, ReplacingTheNewestSampleChangesItsOutputAndTheSum) {
  DelayLine line(3);
  line.push(1.0);
  line.push(2.0);
  line.push(4.0);
  line.replace_newest(8.0);  // anti-windup: the last push took effect as 8
  EXPECT_EQ(line.sum(), 11.0);
  EXPECT_EQ(line.push(0.0), 1.0);
  EXPECT_EQ(line.push(0.0), 2.0);
  EXPECT_EQ(line.push(0.0), 8.0);
  DelayLine none(0);
  none.replace_newest(5.0);  // no window: nothing held
  EXPECT_EQ(none.sum(), 0.0);
}

}  // namespace
}  // namespace sliderlab::control
