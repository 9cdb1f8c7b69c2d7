// Reading a trace between its rows: linear in time between the two rows around t, the
// end rows held outside the trace, and every column interpolated, not just p.
#include "render/trace_sample.h"

#include <gtest/gtest.h>

#include <iterator>

#include "render_test_support.h"

namespace sliderlab::render {
namespace {

using testing::kTraceStep;
using testing::ramp_trace;

TEST(TraceSample, InterpolatesLinearlyAndHoldsTheEnds) {
  const report::Trace trace = ramp_trace(0.1, 0.2, 0.7, -0.1, 6, 3);
  const report::TraceRow middle = sample_at(trace, 0.505);
  EXPECT_NEAR(middle.p, 0.1 + 0.2 * 0.505, 1e-12);
  EXPECT_NEAR(middle.r_p, 0.7 - 0.1 * 0.505, 1e-12);
  EXPECT_DOUBLE_EQ(middle.t, 0.505);
  EXPECT_DOUBLE_EQ(sample_at(trace, -1).p, trace.rows.front().p);
  EXPECT_DOUBLE_EQ(sample_at(trace, 99).p, trace.rows.back().p);
  // u_delayed steps from 0 to 10 between the rows at 0.19 and 0.20 s
  EXPECT_NEAR(sample_at(trace, 0.2 - 0.25 * kTraceStep).u_delayed, 7.5, 1e-9);
}

TEST(TraceSample, InterpolatesEveryColumn) {
  // every column holds its own value k at t = 0 and 3k at t = 1: at t = 0.25 it is 1.5k
  using Row = report::TraceRow;
  double Row::*const fields[] = {&Row::r_p,   &Row::r_v,   &Row::v_ref,     &Row::p,
                                 &Row::v,     &Row::u,     &Row::u_delayed, &Row::F,
                                 &Row::F_hat, &Row::a_hat, &Row::d,         &Row::F_comp};
  static_assert(std::size(fields) + 1 == report::kTraceColumns.size(), "every column but t");
  report::Trace trace;
  trace.rows.resize(2);
  trace.rows[1].t = 1;
  for (size_t k = 0; k < std::size(fields); ++k) {
    trace.rows[0].*fields[k] = static_cast<double>(k + 1);
    trace.rows[1].*fields[k] = 3.0 * static_cast<double>(k + 1);
  }
  const Row row = sample_at(trace, 0.25);
  EXPECT_EQ(row.t, 0.25);
  for (size_t k = 0; k < std::size(fields); ++k)
    EXPECT_EQ(row.*fields[k], 1.5 * static_cast<double>(k + 1)) << "column " << k;
}

}  // namespace
}  // namespace sliderlab::render
