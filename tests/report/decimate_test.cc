// Decimation to the pixel grid: chatter becomes its min/max band, a smooth curve stays a
// line within a pixel of every sample, a step stays a vertical line, and the output holds
// at most two points per column whatever the input's length.
#include "report/decimate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace sliderlab::report {
namespace {

constexpr int kWidth = 800;            // pixel columns
constexpr double kDuration = 20.0;     // s
constexpr double kDt = 1e-3;           // 1 kHz
constexpr double kChatter = 6.0;       // N, the Coulomb level of the thesis rig
constexpr double kRangeMargin = 1.06;  // the y span a plot gives a curve of span 1

struct Series {
  std::vector<double> t, y;
};

template <typename F>
Series sampled(F f) {
  Series s;
  const long n = std::lround(kDuration / kDt);
  for (long k = 0; k < n; ++k) {
    s.t.push_back(static_cast<double>(k) * kDt);
    s.y.push_back(f(s.t.back(), k));
  }
  return s;
}

// the y distance of one pixel in a panel of 230 px showing [low, high] with its margins
double pixel_of(double low, double high) {
  return (high - low) * kRangeMargin / 230.0;
}

TEST(Decimate, ChatterAtOneKilohertzIsABandOfItsAmplitude) {
  const Series s = sampled([](double, long k) { return k % 2 ? kChatter : -kChatter; });
  const std::vector<Column> columns = decimate(s.t, s.y, 0.0, kDuration, kWidth);
  ASSERT_EQ(columns.size(), static_cast<size_t>(kWidth));
  const Envelope e = envelope(columns, pixel_of(-kChatter, kChatter));
  EXPECT_TRUE(e.lines.empty());
  ASSERT_EQ(e.bands.size(), 1u);  // one band over the whole run
  for (const BandRow& row : e.bands.front()) {
    EXPECT_EQ(row.low, -kChatter);
    EXPECT_EQ(row.high, kChatter);
  }
  EXPECT_LE(e.points(), 2u * kWidth);
}

TEST(Decimate, SmoothRampIsALineWithinOnePixel) {
  const double slope = 0.05;  // m/s: 1 m over the run
  const Series s = sampled([&](double t, long) { return slope * t; });
  const double pixel = pixel_of(0.0, slope * kDuration);
  const Envelope e = envelope(decimate(s.t, s.y, 0.0, kDuration, kWidth), pixel);
  EXPECT_TRUE(e.bands.empty());
  ASSERT_EQ(e.lines.size(), 1u);
  const std::vector<LinePoint>& line = e.lines.front();
  EXPECT_LE(line.size(), 2u * kWidth);
  // the polyline, interpolated at every sample's time, against the sample
  size_t segment = 0;
  double worst = 0;
  for (size_t k = 0; k < s.t.size(); ++k) {
    while (segment + 2 < line.size() && line[segment + 1].t < s.t[k]) ++segment;
    const LinePoint& a = line[segment];
    const LinePoint& b = line[segment + 1];
    const double y = a.y + (b.y - a.y) * (s.t[k] - a.t) / (b.t - a.t);
    worst = std::max(worst, std::abs(y - s.y[k]));
  }
  EXPECT_LT(worst, pixel);
}

TEST(Decimate, StepIsALineNotABand) {
  const Series s = sampled([](double t, long) { return t < 0.2 ? 0.0 : kChatter; });
  const Envelope e = envelope(decimate(s.t, s.y, 0.0, kDuration, kWidth), pixel_of(0, kChatter));
  EXPECT_TRUE(e.bands.empty());
  ASSERT_EQ(e.lines.size(), 1u);
  EXPECT_EQ(e.lines.front().front().y, 0.0);
  EXPECT_EQ(e.lines.front().back().y, kChatter);
}

TEST(Decimate, ChatterBetweenSmoothStretchesIsABandOnlyWhereItChatters) {
  // still until 5 s, ±6 N chatter from 5 to 10 s, still again
  const Series s = sampled(
      [](double t, long k) { return t >= 5.0 && t < 10.0 ? (k % 2 ? kChatter : -kChatter) : 0.0; });
  const Envelope e = envelope(decimate(s.t, s.y, 0.0, kDuration, kWidth), pixel_of(-6, 6));
  ASSERT_EQ(e.bands.size(), 1u);
  EXPECT_EQ(e.lines.size(), 2u);
  EXPECT_NEAR(e.bands.front().front().t, 5.0, kDuration / kWidth);
  EXPECT_NEAR(e.bands.front().back().t, 10.0, kDuration / kWidth);
}

TEST(Decimate, ChatterWithinOnePixelStaysALine) {
  const double tiny = 1e-4;  // m/s, the velocity chatter of a naive rig at rest
  const Series s = sampled([&](double, long k) { return k % 2 ? tiny : -tiny; });
  const Envelope e = envelope(decimate(s.t, s.y, 0.0, kDuration, kWidth), pixel_of(0.0, 0.6));
  EXPECT_TRUE(e.bands.empty());
}

TEST(Decimate, PointsStayBoundedForALongRun) {
  // 300 s at 1 kHz of a chirp that alternates between line and band columns
  std::vector<double> t, y;
  for (long k = 0; k < 300000; ++k) {
    t.push_back(static_cast<double>(k) * kDt);
    y.push_back(std::sin(1e-4 * static_cast<double>(k) * static_cast<double>(k) * kDt));
  }
  const Envelope e = envelope(decimate(t, y, 0.0, 300.0, kWidth), pixel_of(-1, 1));
  EXPECT_FALSE(e.bands.empty());
  EXPECT_FALSE(e.lines.empty());
  EXPECT_LE(e.points(), 2u * kWidth);
}

TEST(Decimate, SamplesOutsideTheRangeAreSkipped) {
  const std::vector<double> t = {-1.0, 0.0, 0.5, 1.0, 2.0};
  const std::vector<double> y = {9.0, 1.0, 2.0, 3.0, 9.0};
  const std::vector<Column> columns = decimate(t, y, 0.0, 1.0, 2);
  ASSERT_EQ(columns.size(), 2u);
  EXPECT_EQ(columns[0].first, 1.0);
  EXPECT_EQ(columns[1].min, 2.0);
  EXPECT_EQ(columns[1].max, 3.0);  // t1 itself counts in the last column
}

TEST(Decimate, NonFiniteSamplesAreSkipped) {
  // a diverged run's last row may hold an infinite force
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> t = {0.0, 0.5, 1.0};
  const std::vector<double> y = {1.0, 2.0, inf};
  const std::vector<Column> columns = decimate(t, y, 0.0, 1.0, 1);
  ASSERT_EQ(columns.size(), 1u);
  EXPECT_EQ(columns[0].max, 2.0);
  EXPECT_EQ(columns[0].last, 2.0);
}

}  // namespace
}  // namespace sliderlab::report
