// The sensor: an encoder's reading lies on its grid, the noise has the statistics it is
// given (bounds from the sampling distributions below), a seed gives the same bytes, the
// delay shifts by whole ticks, and the velocity estimates follow their definitions.
#include "sim/sensor.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>

#include "test_support.h"

namespace sliderlab::sim {
namespace {

namespace fs = std::filesystem;

// friction-free 4.1, observer off: the loop closes through the sensor
const std::string kLoop = R"(
[scenario]
duration = 10
[friction]
model = none
[observer]
enabled = false
[position_reference]
shape = step
)";

// a body coasting at 0.05 m/s with no force: the trajectory does not depend on the reading
const std::string kCoast = R"(
[scenario]
duration = 2
[friction]
model = none
[controller]
type = open_loop
[drive]
amplitude = 0
[observer]
enabled = false
[initial]
velocity = 0.05
)";

TEST(Sensor, EncoderReadingLiesExactlyOnTheGridWithinHalfAStep) {
  constexpr double kResolution = 1e-6;
  const auto result = testing::run(testing::load_scenario(kLoop, {"--sensor.resolution=1e-6"}));
  ASSERT_EQ(result.trace.extras, sim::kTraceSensor);
  for (const auto& row : result.trace.rows) {
    ASSERT_EQ(row.p_meas, kResolution * std::round(row.p_meas / kResolution)) << row.t;
    ASSERT_LE(std::abs(row.p_meas - row.p), 0.5 * kResolution * (1 + 1e-9)) << row.t;
  }
  // the loop still settles: the exact response leaves 1.5 e^-(10 - 0.2) = 8.3e-5 m at
  // t = 10 s; the tick and the grid add a few um at most
  EXPECT_NEAR(result.trace.rows.back().p, 1.0, 1.5 * std::exp(-9.8) + 5e-6);
}

// N samples of N(0, s^2): the mean is N(0, s^2/N) and the sample variance has standard
// deviation s^2 sqrt(2/(N-1)); the lag-one correlation of independent draws is ~N(0, 1/N).
// Five standard deviations each (a false alarm about 6e-7 per check).
TEST(Sensor, NoiseMeanVarianceAndIndependenceWithinTheirSamplingError) {
  constexpr double kSigma = 2e-6;
  const auto result =
      testing::run(testing::load_scenario(kLoop, {"--sensor.noise=2e-6", "--sensor.seed=11"}));
  const auto& rows = result.trace.rows;
  const double n = static_cast<double>(rows.size());
  double sum = 0, sum_sq = 0, lag = 0;
  for (size_t k = 0; k < rows.size(); ++k) {
    const double e = rows[k].p_meas - rows[k].p;
    sum += e;
    sum_sq += e * e;
    if (k) lag += e * (rows[k - 1].p_meas - rows[k - 1].p);
  }
  const double mean = sum / n;
  const double variance = (sum_sq - n * mean * mean) / (n - 1);
  EXPECT_LT(std::abs(mean), 5 * kSigma / std::sqrt(n)) << mean;
  EXPECT_LT(std::abs(variance - kSigma * kSigma), 5 * kSigma * kSigma * std::sqrt(2 / (n - 1)))
      << variance;
  EXPECT_LT(std::abs(lag / n / (kSigma * kSigma)), 5 / std::sqrt(n));
}

std::string trace_bytes(const std::vector<std::string>& flags, const std::string& name) {
  const fs::path path = fs::temp_directory_path() /
                        ("sliderlab_sensor_" + std::to_string(::getpid()) + "_" + name + ".csv");
  report::write_trace_csv(testing::run(testing::load_scenario(kLoop, flags)).trace, path);
  std::ifstream in(path, std::ios::binary);
  std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  fs::remove(path);
  return bytes;
}

TEST(Sensor, SameSeedSameBytesAnotherSeedOtherBytes) {
  const std::vector<std::string> noisy{"--sensor.noise=1e-5", "--sensor.velocity=difference",
                                       "--sensor.resolution=1e-6"};
  auto with_seed = [&](const std::string& seed) {
    auto flags = noisy;
    flags.push_back("--sensor.seed=" + seed);
    return trace_bytes(flags, seed);
  };
  const std::string first = with_seed("5");
  EXPECT_EQ(with_seed("5"), first);
  EXPECT_NE(with_seed("6"), first);
  EXPECT_NE(first.find(",p_meas,v_meas\n"), std::string::npos);
}

TEST(Sensor, DelayShiftsTheReadingByExactlyItsTicks) {
  constexpr int kTicks = 7;
  const auto result = testing::run(testing::load_scenario(kCoast, {"--sensor.delay=0.007"}));
  const auto& rows = result.trace.rows;
  for (size_t k = 0; k < rows.size(); ++k) {
    const size_t source = k >= kTicks ? k - kTicks : 0;  // before t = 0 the body sat at p0
    ASSERT_EQ(rows[k].p_meas, rows[source].p) << k;
    ASSERT_EQ(rows[k].v_meas, rows[source].v) << k;
  }
  EXPECT_GT(rows.back().p, 0.09);
}

// At a constant speed c the difference is c from the second sample on, and the filtered
// difference rises as c (1 - exp(-2 pi f_c t)) (a first-order lag of time constant
// 1/(2 pi f_c)), sampled: c (1 - a^k) after k samples with a = exp(-2 pi f_c Ts).
TEST(Sensor, DifferenceAndFilteredVelocityFollowTheirDefinitions) {
  constexpr double kSpeed = 0.05, kCutoff = 5.0;
  const auto difference =
      testing::run(testing::load_scenario(kCoast, {"--sensor.velocity=difference"}));
  EXPECT_EQ(difference.trace.rows[0].v_meas, 0.0);
  for (size_t k = 1; k < difference.trace.rows.size(); ++k)
    ASSERT_NEAR(difference.trace.rows[k].v_meas, kSpeed, 1e-9) << k;
  const auto filtered = testing::run(
      testing::load_scenario(kCoast, {"--sensor.velocity=filtered", "--sensor.velocity_cutoff=5"}));
  const double time_constant = 1 / (2 * std::numbers::pi * kCutoff);
  for (size_t k = 1; k < filtered.trace.rows.size(); k += 37) {
    const double t = static_cast<double>(k) * 1e-3;
    ASSERT_NEAR(filtered.trace.rows[k].v_meas, kSpeed * (1 - std::exp(-t / time_constant)), 1e-9)
        << k;
  }
}

TEST(Sensor, GaussianSourceIsTheSameSequenceForASeed) {
  GaussianSource a(3), b(3), c(4);
  bool differs = false;
  for (int i = 0; i < 1000; ++i) {
    const double x = a.next();
    ASSERT_EQ(x, b.next());
    differs = differs || x != c.next();
  }
  EXPECT_TRUE(differs);
}

// With a sensor the observer sees only measured signals, from its first reading on: at
// v(0) = 0.5 m/s the difference velocity reads 0 at t = 0, so the observer starts at
// v = 0 (F_hat = 0, not +a_hat), and over the first tick (its input, the delayed command,
// is still 0) z stays at its reset value a_0 + g(0) = a_0: a_hat(1) = a_0 - g(v_meas(1)),
// g(v) = 5 |v|^1.2. Reset from the true 0.5 m/s it would carry an extra g(0.5) = 2.18 N.
TEST(Sensor, ObserverStartsFromTheFirstMeasuredVelocity) {
  constexpr double kInitialEstimate = 3.0;
  const auto g = [](double v) { return 5.0 * std::pow(std::abs(v), 1.2); };
  const auto result = testing::run_file(
      "scenarios/thesis/4_1_step.ini",
      {"--initial.velocity=0.5", "--observer.initial_estimate=3", "--sensor.resolution=1e-6",
       "--sensor.velocity=difference", "--scenario.duration=0.01"});
  const auto& rows = result.trace.rows;
  ASSERT_GE(rows.size(), 2u);
  EXPECT_EQ(rows[0].v, 0.5);
  EXPECT_EQ(rows[0].v_meas, 0.0);
  EXPECT_EQ(rows[0].F_hat, 0.0);
  EXPECT_EQ(rows[0].a_hat, kInitialEstimate);
  EXPECT_EQ(rows[0].u_delayed, 0.0);
  ASSERT_GT(rows[1].v_meas, 0.4);
  EXPECT_NEAR(rows[1].a_hat, kInitialEstimate - g(rows[1].v_meas), 1e-12);
  EXPECT_NEAR(rows[1].F_hat, rows[1].a_hat, 1e-12);
  // a velocity read exactly (delayed with the position) starts the observer at 0.5 m/s
  const auto exact = testing::run_file("scenarios/thesis/4_1_step.ini",
                                       {"--initial.velocity=0.5", "--observer.initial_estimate=3",
                                        "--sensor.resolution=1e-6", "--scenario.duration=0.01"});
  EXPECT_EQ(exact.trace.rows[0].v_meas, 0.5);
  EXPECT_EQ(exact.trace.rows[0].F_hat, kInitialEstimate);
  EXPECT_NEAR(exact.trace.rows[1].a_hat, kInitialEstimate + g(0.5) - g(exact.trace.rows[1].v_meas),
              1e-12);
}

}  // namespace
}  // namespace sliderlab::sim
