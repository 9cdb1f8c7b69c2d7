// Stick mode holds a body exactly at rest: v == 0.0 and the position unchanged to the bit
// on every held tick, so sgn(v) = 0 downstream (F_hat = 0, the observer learns nothing)
// until the net force passes break-away.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "test_support.h"

namespace sliderlab {
namespace {

// the thesis law (4.1) at rest: F(0+) = b1 + b2
constexpr double kBreakaway = 6.0;  // N
constexpr double kDelay = 0.2;      // s

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// An open-loop force ramp 0 -> 6 N over 100 s on the thesis rig in stick mode, with the
// observer watching and compensating.
std::string ramp_to_breakaway(double rate) {
  return "[scenario]\nduration = 101\n[plant]\nmass = 5\ndelay = 0.2\n"
         "[friction]\nmodel = thesis\nzero_speed = stick\n"
         "[controller]\ntype = open_loop\n[drive]\nsignal = ramp\namplitude = 0\nrate = " +
         std::to_string(rate) + "\n[observer]\nenabled = true\nk = 5\nmu = 1\n";
}

TEST(StickRest, AHeldBodyStaysExactlyAtRestUntilTheForcePassesBreakaway) {
  const double rate = kBreakaway / 100.0;  // N/s: the force reaching the body passes 6 N
                                           // at t = 100 s + Td
  const auto run = testing::run(testing::load_scenario(ramp_to_breakaway(rate)));
  ASSERT_FALSE(run.diverged);
  const double start_position = run.trace.rows.front().p;
  const double start_estimate = run.trace.rows.front().a_hat;
  long held = 0;
  double breakaway_time = -1;
  for (const auto& row : run.trace.rows) {
    if (row.v != 0.0) {
      breakaway_time = row.t;
      break;
    }
    ++held;
    EXPECT_TRUE(same_bits(row.p, start_position)) << "t = " << row.t;
    EXPECT_EQ(row.F_hat, 0.0) << "t = " << row.t;
    EXPECT_EQ(row.a_hat, start_estimate) << "the observer integrated at rest, t = " << row.t;
  }
  // the first moving row comes one tick after the force reaching the body first exceeds
  // break-away: u_delayed(t) = rate (t - Td) > 6 N from t = 100.2 s on
  const double dt = 1e-3;
  const double expected = std::ceil((kBreakaway / rate + kDelay) / dt) * dt + dt;
  EXPECT_NEAR(breakaway_time, expected, 1.5 * dt);
  EXPECT_GT(held, 100000);
}

TEST(StickRest, NoHeldTickLeavesAResidualVelocityInAClosedLoop) {
  // section 4.5 in stick mode: 1005 of 20 000 ticks used to keep 0 < |v| < 1e-12
  const auto run = testing::run_file("scenarios/thesis/4_5_step_disturbance.ini",
                                     {"--friction.zero_speed=stick"});
  long residual = 0, rest = 0;
  for (const auto& row : run.trace.rows) {
    if (row.v != 0.0 && std::abs(row.v) < 1e-12) ++residual;
    if (row.v == 0.0) {
      ++rest;
      EXPECT_EQ(row.F_hat, 0.0) << "t = " << row.t;
    }
  }
  EXPECT_EQ(residual, 0);
  EXPECT_GT(rest, 200);  // at least the dead time before the command arrives
}

}  // namespace
}  // namespace sliderlab
