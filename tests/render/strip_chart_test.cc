// The strip charts' promises on synthetic traces: the range covers every value in the
// window plus 8 % each side and never less than the minimum span; a polyline has four
// vertices per column at the column centres, maps range.hi to the plot's top and range.lo
// to its bottom, keeps a one-row spike that falls between column centres, and draws a
// force held over its tick as steps through values that occurred only.
#include "render/strip_chart.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "render_test_support.h"

namespace sliderlab::render {
namespace {

using testing::kTraceStep;
using testing::ramp_trace;

constexpr double kRounding = 1e-12;
constexpr float kFloatPixel = 1e-3f;  // px, a float image coordinate of a few hundred px

TEST(StripChart, RangeCoversTheWindowPaddedByEightPercent) {
  // p ramps from 0.1 at 0.2 m/s: over [0.5, 1.5] s it spans 0.2 .. 0.4 m
  const std::vector<Lane> lanes = {{"a", ramp_trace(0.1, 0.2, 0.3, 0, 0, 0)}};
  const Range range = value_range(lanes, 0.5, 1.5, {&sim::TraceRow::p}, 1e-3);
  EXPECT_NEAR(range.lo, 0.2 - 0.08 * 0.2, kRounding);
  EXPECT_NEAR(range.hi, 0.4 + 0.08 * 0.2, kRounding);
}

TEST(StripChart, RangeSpansEveryLaneAndField) {
  const std::vector<Lane> lanes = {{"a", ramp_trace(0, 0, 0, 0, 2, 3)},
                                   {"b", ramp_trace(0, 0, 0, 0, -1, 0)}};
  const Range range = value_range(lanes, 0, 2, {&sim::TraceRow::F, &sim::TraceRow::F_hat}, 1e-2);
  EXPECT_NEAR(range.lo, -1 - 0.08 * 4, kRounding);
  EXPECT_NEAR(range.hi, 3 + 0.08 * 4, kRounding);
}

TEST(StripChart, RangeHoldsAForceCarriedInFromBeforeTheWindow) {
  // F is 5 N over the tick [0.49, 0.50) s only; a chart from 0.495 s draws it at its left
  // edge, so the range must reach it (the rows inside the window are all 0)
  std::vector<Lane> lanes = {{"a", ramp_trace(0, 0, 0, 0, 0, 0)}};
  lanes[0].trace.rows[49].F = 5;
  const Range range = value_range(lanes, 0.495, 2, {&sim::TraceRow::F}, 0.01);
  EXPECT_NEAR(range.hi, 5 + 0.08 * 5, kRounding);
}

TEST(StripChart, FlatSignalGetsTheMinimumSpanAroundIt) {
  const std::vector<Lane> lanes = {{"a", ramp_trace(0, 0, 0, 0, 6, 6)}};
  const Range range = value_range(lanes, 0, 2, {&sim::TraceRow::F}, 0.01);
  EXPECT_NEAR(range.hi - range.lo, 0.01 * 1.16, kRounding);
  EXPECT_NEAR(0.5 * (range.lo + range.hi), 6, kRounding);
}

TEST(StripChart, PolylineMapsTheRangeOntoThePlot) {
  const PixelRect plot{10, 20, 100, 50};
  const Range range{0.0, 1.0};
  // p ramps 0 .. 0.4 m over 2 s: each column holds about 2 rows
  const sim::Trace trace = ramp_trace(0, 0.2, 0, 0, 0, 0);
  const std::vector<float> xy = chart_polyline(trace, &sim::TraceRow::p, 0, 2, plot, range);
  constexpr size_t kFloats = 2 * kChartVerticesPerColumn;
  ASSERT_EQ(xy.size(), kFloats * 100);
  for (int c = 0; c < 100; ++c) {
    const size_t i = kFloats * static_cast<size_t>(c);
    for (size_t v = 0; v < kFloats; v += 2)
      EXPECT_FLOAT_EQ(xy[i + v], static_cast<float>(10 + c + 0.5));
    // a rising ramp: entry at the column's left edge, exit at its right, y grows downwards
    const auto y_at = [](double t) { return static_cast<float>(70 - 0.2 * t * 50); };
    EXPECT_NEAR(xy[i + 1], y_at(c * 0.02), kFloatPixel);
    EXPECT_NEAR(xy[i + 7], y_at((c + 1) * 0.02), kFloatPixel);
    EXPECT_GE(xy[i + 3], xy[i + 5]);  // the low end first
    if (c > 0) {
      EXPECT_FLOAT_EQ(xy[i + 1], xy[i - 1]) << "joined to the left neighbour";
    }
  }
  // out-of-range values clamp to the plot's edges
  const std::vector<float> high =
      chart_polyline(ramp_trace(5, 0, 0, 0, 0, 0), &sim::TraceRow::p, 0, 2, plot, range);
  EXPECT_FLOAT_EQ(high[1], 20.0f);
  const std::vector<float> low =
      chart_polyline(ramp_trace(-5, 0, 0, 0, 0, 0), &sim::TraceRow::p, 0, 2, plot, range);
  EXPECT_FLOAT_EQ(low[1], 70.0f);
}

TEST(StripChart, PolylineKeepsASpikeNarrowerThanAColumn) {
  sim::Trace trace = ramp_trace(0, 0, 0, 0, 0, 0);
  // one row at 1.0 s jumps to the top of the range; 20 columns over 2 s: 10 rows each
  const size_t spike = static_cast<size_t>(1.0 / kTraceStep);
  trace.rows[spike].F = 1;
  const PixelRect plot{0, 0, 20, 100};
  const std::vector<float> xy = chart_polyline(trace, &sim::TraceRow::F, 0, 2, plot, Range{0, 1});
  float top = 100;
  for (size_t i = 1; i < xy.size(); i += 2) top = std::min(top, xy[i]);
  EXPECT_FLOAT_EQ(top, 0.0f) << "the spike reaches the plot's top";
}

TEST(StripChart, HeldForceIsDrawnAsStepsThroughValuesThatOccurred) {
  // F alternates +6, -6 from row to row (every 10 ms); 500 columns over 2 s: 2.5 columns a
  // row, so most columns fall inside one tick. Linear interpolation drew the ramps between
  // ticks (0 N at the middle); every vertex must sit at +6 or -6.
  sim::Trace trace = ramp_trace(0, 0, 0, 0, 0, 0);
  for (size_t k = 0; k < trace.rows.size(); ++k) trace.rows[k].F = k % 2 == 0 ? 6 : -6;
  const PixelRect plot{0, 0, 500, 120};
  const Range range{-12, 12};
  const std::vector<float> xy = chart_polyline(trace, &sim::TraceRow::F, 0, 2, plot, range);
  const float y_plus = 120 - 120 * 18.0f / 24;
  const float y_minus = 120 - 120 * 6.0f / 24;
  int plus = 0;
  for (size_t i = 1; i < xy.size(); i += 2) {
    ASSERT_TRUE(xy[i] == y_plus || xy[i] == y_minus) << "vertex " << i / 2 << " at y " << xy[i];
    plus += xy[i] == y_plus;
  }
  EXPECT_GT(plus, 0);
  // a column inside one tick holds one value: column 1 covers [4, 8) ms of the +6 row
  EXPECT_EQ(xy[8 + 1], y_plus);
  EXPECT_EQ(xy[8 + 3], y_plus);
  EXPECT_EQ(xy[8 + 5], y_plus);
  EXPECT_EQ(xy[8 + 7], y_plus);
  // the column holding the row at 10 ms enters at +6 and leaves at -6
  EXPECT_EQ(xy[16 + 1], y_plus);
  EXPECT_EQ(xy[16 + 7], y_minus);
}

TEST(StripChart, PlotLeavesRoomForLabelsInsideThePanel) {
  const PixelRect panel{100, 200, 300, 80};
  const PixelRect plot = plot_area(panel, 10);
  EXPECT_EQ(plot.x, 100 + 36);  // 3.6 font heights for the axis values
  EXPECT_EQ(plot.y, 204);
  EXPECT_EQ(plot.x + plot.width, 100 + 300 - 8);
  EXPECT_EQ(plot.y + plot.height, 200 + 80 - 14);  // a line of text below
}

TEST(StripChart, CursorColumnsRunFromOneToTheWidth) {
  const PixelRect plot{0, 0, 200, 10};
  EXPECT_EQ(chart_columns(plot, 1, 3, 1), 1);
  EXPECT_EQ(chart_columns(plot, 1, 3, 2), 101);
  EXPECT_EQ(chart_columns(plot, 1, 3, 3), 200);
  EXPECT_EQ(chart_columns(plot, 1, 3, 9), 200);  // clamped past the end
}

}  // namespace
}  // namespace sliderlab::render
