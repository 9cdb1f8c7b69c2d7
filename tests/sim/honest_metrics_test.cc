// Scenario-level checks of the tail, settling and stall metrics (report/metrics.h).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>

#include "test_support.h"

namespace sliderlab {
namespace {

using testing::kSourceDir;

// 12 kg, 30 ms LuGre rig with Kv = 20, Kp = 5, observer k = 200: after the unit step the
// body keeps vibrating at ~27 Hz with F_hat swinging, inside the 2 % band
std::string lugre_step() {
  return "[scenario]\nname = lugre_vibration\nrig = " + kSourceDir +
         "/models/lugre_rig.ini\nduration = 20\ndt = 0.001\n"
         "[plant]\nmass = 12\ndelay = 0.03\n[controller]\nmode = position\n"
         "[velocity_loop]\nK = 20\n[position_loop]\nK = 5\n[observer]\nk = 200\n"
         "[position_reference]\nshape = step\namplitude = 1\n";
}

// zero crossings of the de-meaned tail error per 2 s: an independent frequency estimate
double zero_crossing_frequency(const sim::Trace& trace) {
  const auto& rows = trace.rows;
  const size_t start = rows.size() - rows.size() / 10;
  double mean = 0;
  for (size_t i = start; i < rows.size(); ++i) mean += rows[i].r_p - rows[i].p;
  mean /= static_cast<double>(rows.size() - start);
  int crossings = 0;
  for (size_t i = start + 1; i < rows.size(); ++i)
    if ((rows[i - 1].r_p - rows[i - 1].p - mean) * (rows[i].r_p - rows[i].p - mean) < 0)
      ++crossings;
  const double span = rows.back().t - rows[start].t;
  return crossings / (2 * span);
}

TEST(HonestMetrics, AVibratingLugreStepInsideTheBandIsNotSettled) {
  const sim::RunResult run = testing::run(testing::load_scenario(lugre_step()));
  const report::Metrics m = testing::position_metrics(run, 0.03);
  // the band alone would call it settled: the tail error stays far inside 2 % of 1 m
  EXPECT_LT(m.max_tail_error, 0.02);
  // but the tail is not quiet: F_hat swings more than 1 % of the rig's F_s = 6 N
  EXPECT_EQ(m.breakaway_force, 6.0);
  EXPECT_GT(m.tail_f_hat_pp, report::kQuietForceFraction * 6.0);
  EXPECT_EQ(m.settled, false);
  EXPECT_FALSE(m.settling_time_2pct);
  EXPECT_NE(m.not_settled.find("F_hat"), std::string::npos) << m.not_settled;
  // the vibration, near 26 Hz, agrees with the zero-crossing rate within one 0.5 Hz bin
  ASSERT_TRUE(m.tail_error_frequency_hz);
  EXPECT_NEAR(*m.tail_error_frequency_hz, 26.0, 2.0);
  EXPECT_NEAR(*m.tail_error_frequency_hz, zero_crossing_frequency(run.trace), 0.5);
  EXPECT_FALSE(m.stalled);
  EXPECT_EQ(m.duration, 20.0);
}

TEST(HonestMetrics, TheSameStepWithoutTheObserverSettlesQuietly) {
  // control: without F_hat the cascade alone settles in a quiet tail
  const sim::RunResult run =
      testing::run(testing::load_scenario(lugre_step(), {"--observer.enabled=false"}));
  const report::Metrics m = testing::position_metrics(run, 0.03);
  EXPECT_EQ(m.settled, true) << m.not_settled;
  EXPECT_TRUE(m.settling_time_2pct);
}

// an open-loop push of the given level on the LuGre rig (break-away F_s = 6 N), N
report::Metrics push(double force) {
  const std::string ini = "[scenario]\nname = push\nrig = " + kSourceDir +
                          "/models/lugre_rig.ini\nduration = 2\ndt = 0.001\n"
                          "[controller]\ntype = open_loop\n[observer]\nenabled = false\n"
                          "[drive]\nsignal = constant\namplitude = " +
                          std::to_string(force) + "\n";
  return testing::position_metrics(testing::run(testing::load_scenario(ini)), 0.2);
}

TEST(HonestMetrics, AnOpenLoopPushBelowBreakawayStallsAndOneAboveDoesNot) {
  // F_s = 6 N: 5.5 N holds the body in pre-sliding, 6.5 N breaks it away
  const report::Metrics below = push(5.5);
  EXPECT_TRUE(below.stalled);
  EXPECT_NE(below.stall.find("5.5 N against 6 N"), std::string::npos) << below.stall;
  EXPECT_FALSE(push(6.5).stalled);
}

TEST(HonestMetrics, BreakawayIsEachRigsStatedLevel) {
  // the rig files' numbers: thesis b1 + b2, stiction F_s, LuGre F_s, Dahl a_c
  const std::pair<const char*, double> rigs[] = {
      {"thesis_rig", 6.0}, {"stiction_rig", 6.0}, {"lugre_rig", 6.0}, {"dahl_rig", 5.0}};
  for (const auto& [rig, level] : rigs) {
    const std::string ini = "[scenario]\nname = rest\nrig = " + kSourceDir + "/models/" + rig +
                            ".ini\nduration = 0.01\ndt = 0.001\n[controller]\ntype = open_loop\n"
                            "[observer]\nenabled = false\n";
    const sim::RunResult run = testing::run(testing::load_scenario(ini));
    const report::Metrics m = testing::position_metrics(run);
    EXPECT_EQ(m.breakaway_force, level) << rig;  // constant levels: the largest is the level
    EXPECT_TRUE(m.stalled) << rig;               // nothing pushes
  }
}

}  // namespace
}  // namespace sliderlab
