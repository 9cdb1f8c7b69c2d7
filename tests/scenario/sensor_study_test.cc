// The sensor study (scenarios/studies/sensor_4_1.ini): what a 1 um encoder and a difference
// velocity do to the Friedland-Park observer, and the two remedies.
//
// Expectation on paper: at rest the difference velocity flips between 0 and +-1 mm/s (one
// encoder step per sample), so F_hat = a_hat sgn(v) flips between +-a_hat: its swing in
// the tail is 2 a_hat (a_hat near the Coulomb level b1 = 5 N). With a dead band above one
// step F_hat stays 0 at rest; a 20 Hz low-pass averages the steps so sgn(v) rarely flips.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "test_support.h"

namespace sliderlab {
namespace {

struct Tail {
  double f_hat_swing = 0;  // N, peak to peak over the last 10 %
  double a_hat = 0;        // N, at the end
  double error = 0;        // |r_p - p| at the end, m
};

Tail tail_of(std::vector<std::string> flags) {
  const auto result = testing::run_file("scenarios/studies/sensor_4_1.ini", std::move(flags));
  EXPECT_FALSE(result.diverged);
  const auto& rows = result.trace.rows;
  double lo = 1e9, hi = -1e9;
  for (size_t k = rows.size() * 9 / 10; k < rows.size(); ++k) {
    lo = std::min(lo, rows[k].F_hat);
    hi = std::max(hi, rows[k].F_hat);
  }
  return {hi - lo, rows.back().a_hat, std::abs(rows.back().r_p - rows.back().p)};
}

TEST(SensorStudy, QuantisedVelocityMakesFHatChatterByTwiceItsLevel) {
  const Tail exact = tail_of({"--sensor.resolution=0", "--sensor.velocity=true"});
  const Tail encoder = tail_of({});
  EXPECT_LT(exact.f_hat_swing, 1e-3);
  EXPECT_GT(encoder.a_hat, 4.0);
  EXPECT_NEAR(encoder.f_hat_swing, 2 * encoder.a_hat, 0.05 * encoder.a_hat);
  EXPECT_GT(encoder.error, 10 * exact.error);
}

TEST(SensorStudy, DeadBandAndFilteringRemoveTheChatter) {
  const Tail encoder = tail_of({});
  const Tail deadband = tail_of({"--observer.velocity_deadband=0.0015"});
  const Tail filtered = tail_of({"--sensor.velocity=filtered", "--sensor.velocity_cutoff=20"});
  EXPECT_EQ(deadband.f_hat_swing, 0.0);
  EXPECT_LT(filtered.f_hat_swing, 0.01 * encoder.f_hat_swing);
  EXPECT_LT(deadband.error, encoder.error);
  EXPECT_LT(filtered.error, encoder.error);
  // and both still cancel friction: within 0.2 % of the step, where the uncompensated loop
  // sticks 0.93 m short
  EXPECT_LT(std::max(deadband.error, filtered.error), 2e-3);
}

}  // namespace
}  // namespace sliderlab
