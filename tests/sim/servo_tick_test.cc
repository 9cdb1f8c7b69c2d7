// The controller's sample apart from the physics tick: at a ratio of 1 the very bytes of a
// run without it; above 1 the controller's and the observer's outputs held between
// samples; a sample time that is no whole multiple of dt is refused.
#include <gtest/gtest.h>

#include <cstring>

#include "scenario/load.h"
#include "test_support.h"

namespace sliderlab::sim {
namespace {

bool same_bits(const sim::TraceRow& a, const sim::TraceRow& b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST(SampledControl, RatioOneIsBitIdenticalToTheUnsampledLoop) {
  for (const char* file : {"scenarios/thesis/4_1_step.ini", "scenarios/thesis/4_4_pipi.ini",
                           "scenarios/thesis/4_10_fixed.ini"}) {
    const auto plain = testing::run_file(file);
    const auto sampled = testing::run_file(file, {"--controller.sample_time=0.001"});
    ASSERT_EQ(plain.trace.rows.size(), sampled.trace.rows.size()) << file;
    for (size_t k = 0; k < plain.trace.rows.size(); ++k)
      ASSERT_TRUE(same_bits(plain.trace.rows[k], sampled.trace.rows[k])) << file << " row " << k;
  }
}

TEST(SampledControl, OutputsAreHeldBetweenSamples) {
  constexpr int kRatio = 10;
  const auto result = testing::run_file(
      "scenarios/thesis/4_1_step.ini",
      {"--scenario.dt=0.0001", "--controller.sample_time=0.001", "--scenario.duration=5"});
  ASSERT_FALSE(result.diverged);
  const auto& rows = result.trace.rows;
  int changes_at_samples = 0;
  for (size_t k = 1; k < rows.size(); ++k) {
    const bool sample = k % kRatio == 0;
    const auto& a = rows[k - 1];
    const auto& b = rows[k];
    if (!sample) {
      ASSERT_EQ(b.u, a.u) << k;
      ASSERT_EQ(b.F_hat, a.F_hat) << k;
      ASSERT_EQ(b.a_hat, a.a_hat) << k;
      ASSERT_EQ(b.v_ref, a.v_ref) << k;
    } else if (b.u != a.u) {
      ++changes_at_samples;
    }
  }
  // the command does move, at samples only (p moves at every tick)
  EXPECT_GT(changes_at_samples, static_cast<int>(rows.size()) / kRatio / 2);
  EXPECT_NE(rows[20001].p, rows[20002].p);
  // and the loop still does what the unsampled one at the same tick does, up to the sample
  const auto unsampled = testing::run_file("scenarios/thesis/4_1_step.ini",
                                           {"--scenario.dt=0.0001", "--scenario.duration=5"});
  EXPECT_NEAR(rows.back().p, unsampled.trace.rows.back().p, 0.01);
}

TEST(SampledControl, SampleTimeMustBeAWholeMultipleOfTheTick) {
  const std::string ini = "[scenario]\ndt = 0.001\n";
  for (const char* bad : {"--controller.sample_time=0.0015", "--controller.sample_time=0.0005",
                          "--controller.sample_time=0.003"}) {
    try {
      testing::load_scenario(ini, {bad});
      ADD_FAILURE() << bad << " was accepted";
    } catch (const scenario::ScenarioError& e) {
      EXPECT_EQ(e.key(), "controller.sample_time") << e.what();
    }
  }
  // 0.002 s divides the thesis' 0.2 s delay
  EXPECT_NO_THROW(testing::load_scenario(ini, {"--controller.sample_time=0.002"}));
}

}  // namespace
}  // namespace sliderlab::sim
