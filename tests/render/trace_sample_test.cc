// Reading a trace between its rows as the README defines a row (the state at t_k and the
// forces over [t_k, t_k + dt)): states linear in time between the two rows around t,
// forces held from the row at or before t, the end rows held outside the trace.
#include "render/trace_sample.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iterator>

#include "render_test_support.h"

namespace sliderlab::render {
namespace {

using testing::kTraceStep;
using testing::ramp_trace;

TEST(TraceSample, InterpolatesStatesAndHoldsTheEnds) {
  const sim::Trace trace = ramp_trace(0.1, 0.2, 0.7, -0.1, 6, 3);
  const sim::TraceRow middle = sample_at(trace, 0.505);
  EXPECT_NEAR(middle.p, 0.1 + 0.2 * 0.505, 1e-12);
  EXPECT_NEAR(middle.r_p, 0.7 - 0.1 * 0.505, 1e-12);
  EXPECT_DOUBLE_EQ(middle.t, 0.505);
  EXPECT_DOUBLE_EQ(sample_at(trace, -1).p, trace.rows.front().p);
  EXPECT_DOUBLE_EQ(sample_at(trace, 99).p, trace.rows.back().p);
  // u_delayed steps from 0 to 10 at the row at 0.20 s: 0 until then (it was 7.5 when
  // interpolated, a force never applied), 10 from that row on
  EXPECT_EQ(sample_at(trace, 0.2 - 0.25 * kTraceStep).u_delayed, 0);
  EXPECT_EQ(sample_at(trace, 0.2).u_delayed, 10);
  EXPECT_EQ(sample_at(trace, 0.2 + 0.99 * kTraceStep).u_delayed, 10);
}

TEST(TraceSample, InterpolatesStatesAndHoldsForces) {
  // every column holds its own value k at t = 0 and 3k at t = 1: at t = 0.25 a state is
  // 1.5k, a force still k (row 0's force acts over [0, 1))
  using Row = sim::TraceRow;
  double Row::*const states[] = {&Row::r_p, &Row::r_v, &Row::v_ref, &Row::p, &Row::v};
  double Row::*const forces[] = {&Row::u,     &Row::u_delayed, &Row::F,     &Row::F_hat,
                                 &Row::a_hat, &Row::d,         &Row::F_comp};
  static_assert(std::size(states) + std::size(forces) + 1 == sim::kTraceColumns.size(),
                "every column but t");
  sim::Trace trace;
  trace.rows.resize(2);
  trace.rows[1].t = 1;
  double k = 1;
  for (const auto field : states) {
    trace.rows[0].*field = k;
    trace.rows[1].*field = 3 * k;
    ++k;
  }
  for (const auto field : forces) {
    trace.rows[0].*field = k;
    trace.rows[1].*field = 3 * k;
    ++k;
  }
  const Row row = sample_at(trace, 0.25);
  EXPECT_EQ(row.t, 0.25);
  k = 1;
  for (const auto field : states) {
    EXPECT_FALSE(is_held(field));
    EXPECT_EQ(row.*field, 1.5 * k) << "state " << k;
    ++k;
  }
  for (const auto field : forces) {
    EXPECT_TRUE(is_held(field));
    EXPECT_EQ(row.*field, k) << "force " << k;
    ++k;
  }
}

TEST(TraceSample, ChatteringForceReadsOnlyValuesItTook) {
  // F alternates +6 / -6 N from tick to tick (dt = 1 ms), as naive-mode chatter does: read
  // at any time between the rows, at them, and a hair off them, it is exactly +6 or -6
  sim::Trace trace;
  for (int k = 0; k <= 2000; ++k) {
    sim::TraceRow row;
    row.t = k * 1e-3;
    row.F = k % 2 == 0 ? 6 : -6;
    trace.rows.push_back(row);
  }
  for (int i = 0; i <= 6000; ++i) {
    const double t = i * (2.0 / 6000);  // three samples a tick, some on rows up to rounding
    const sim::TraceRow row = sample_at(trace, t);
    ASSERT_TRUE(row.F == 6 || row.F == -6) << "t " << t << ": F " << row.F;
    const int tick = static_cast<int>(std::floor(t / 1e-3 + 1e-6));
    EXPECT_EQ(row.F, tick % 2 == 0 ? 6 : -6) << "t " << t;
  }
}

}  // namespace
}  // namespace sliderlab::render
