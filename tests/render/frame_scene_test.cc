// What a frame shows, read from the scene data with no GL context: lanes in the order
// given, each with its trace sampled at the frame's time; the slider centred on p where the
// layout's camera puts p; arrows as long as their force times one scale shared by all
// lanes (the largest force in the render gets the layout's longest arrow); the HUD and
// title carrying the sample's values; chart cursors sweeping the plot from start to end.
#include "render/frame_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "render/trace_sample.h"
#include "render_test_support.h"

namespace sliderlab::render {
namespace {

using testing::ramp_trace;
using testing::small_frames;
using testing::three_lanes;

constexpr double kRounding = 1e-12;  // relative, for a product or sum of a few doubles
constexpr double kPixelRounding = 1e-9;

using FrameSceneTest = testing::ThreeLaneSuite<SceneBuilder>;

bool has_text(const Batch2D& batch, const std::string& text) {
  return std::any_of(batch.texts.begin(), batch.texts.end(),
                     [&](const TextItem& item) { return item.text == text; });
}

std::string printed(const char* pattern, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, value);
  return buffer;
}

TEST_F(FrameSceneTest, LanesComeInTheOrderGivenWithTheirSample) {
  const FrameScene scene = shared_->build(1.23);
  EXPECT_EQ(scene.t, 1.23);
  ASSERT_EQ(scene.lanes.size(), lanes_->size());
  for (size_t i = 0; i < lanes_->size(); ++i) {
    EXPECT_EQ(scene.lanes[i].label, (*lanes_)[i].label);
    const sim::TraceRow expected = sample_at((*lanes_)[i].trace, 1.23);
    EXPECT_EQ(scene.lanes[i].now.p, expected.p) << i;
    EXPECT_EQ(scene.lanes[i].now.r_p, expected.r_p) << i;
  }
  // and reversed lanes give reversed scenes
  const std::vector<Lane> reversed(lanes_->rbegin(), lanes_->rend());
  const FrameScene flipped = SceneBuilder(reversed, small_frames()).build(1.23);
  for (size_t i = 0; i < reversed.size(); ++i)
    EXPECT_EQ(flipped.lanes[i].label, (*lanes_)[lanes_->size() - 1 - i].label);
}

TEST_F(FrameSceneTest, SliderIsCentredOnPWhereTheLayoutMapsIt) {
  const SceneLayout& layout = shared_->layout();
  const Props& props = layout.props();
  for (const double t : {0.3, 1.0, 1.7}) {
    const FrameScene scene = shared_->build(t);
    for (int lane = 0; lane < 3; ++lane) {
      const LaneScene& lane_scene = scene.lanes[static_cast<size_t>(lane)];
      // ramp_trace: p = p0 + speed * t
      const double p = lane_scene.now.p;
      const Box& slider = lane_scene.slider;
      EXPECT_NEAR(0.5 * (slider.lo.x + slider.hi.x), p, kRounding) << t << " " << lane;
      EXPECT_NEAR(slider.hi.x - slider.lo.x, props.slider_width, kRounding);
      EXPECT_NEAR(slider.hi.y - slider.lo.y, props.slider_height, kRounding);
      // the front face's centre lands on the column the layout gives p
      const Vec3 front{0.5 * (slider.lo.x + slider.hi.x), 0.5 * (slider.lo.y + slider.hi.y),
                       slider.hi.z};
      EXPECT_NEAR(layout.project(lane, front).x, layout.slider_column(lane, p), kPixelRounding);
      // the ghost stands on r_p, around the slider's size
      const Box& ghost = lane_scene.reference_ghost;
      EXPECT_NEAR(0.5 * (ghost.lo.x + ghost.hi.x), lane_scene.now.r_p, kRounding);
      EXPECT_GT(ghost.hi.x - ghost.lo.x, props.slider_width);
    }
  }
}

TEST_F(FrameSceneTest, ArrowLengthsAreForceTimesOneSharedScale) {
  // three_lanes: the command is 10 N after 0.2 s, the largest force of the render, so it
  // gets the longest arrow; F and F_hat are constant per lane
  const double longest = shared_->layout().props().arrow_max_length;
  EXPECT_NEAR(shared_->metres_per_newton(), longest / 10, kRounding * longest);
  const FrameScene scene = shared_->build(1.0);
  for (size_t i = 0; i < scene.lanes.size(); ++i) {
    const LaneScene& lane = scene.lanes[i];
    const sim::TraceRow& row = (*lanes_)[i].trace.rows.front();
    EXPECT_NEAR(lane.command.length, longest, kRounding * longest) << i;
    // friction opposes motion: the arrows point along -F and -F_hat
    EXPECT_NEAR(lane.friction.length, -row.F / 10 * longest, kRounding * longest) << i;
    EXPECT_NEAR(lane.estimate.length, -row.F_hat / 10 * longest, kRounding * longest) << i;
    for (const Arrow* arrow : {&lane.command, &lane.friction, &lane.estimate})
      EXPECT_EQ(arrow->x0, lane.now.p) << "arrows start at the slider";
  }
  // the command as it reaches the body: u_delayed is still 0 before 0.2 s
  EXPECT_EQ(shared_->build(0.1).lanes[0].command.length, 0);
}

TEST(FrameScene, CommandIsUWhenTheTraceHasNoDelayedCommand) {
  sim::Trace trace = ramp_trace(0, 0.1, 0.5, 0, 2, 1);
  for (sim::TraceRow& row : trace.rows) row.u_delayed = 0;
  const SceneBuilder builder({{"undelayed", trace}}, small_frames());
  const LaneScene lane = builder.build(0.1).lanes[0];
  EXPECT_EQ(lane.command.force, 10);
  EXPECT_NEAR(lane.command.length, builder.layout().props().arrow_max_length, kRounding);
}

TEST_F(FrameSceneTest, HudAndTitleCarryTheSample) {
  const FrameScene scene = shared_->build(1.0);
  for (const LaneScene& lane : scene.lanes) {
    EXPECT_TRUE(has_text(scene.over, lane.label));
    EXPECT_TRUE(has_text(scene.over, "p  " + printed("%+9.4f m", lane.now.p))) << lane.label;
    EXPECT_TRUE(has_text(scene.over, "e  " + printed("%+9.4f m", lane.now.r_p - lane.now.p)));
    EXPECT_TRUE(has_text(scene.over, "F  " + printed("%+9.3f N", lane.now.F)));
  }
  EXPECT_TRUE(has_text(scene.over, "t  " + printed("%9.3f s", 1.0)));
  // each lane's title sits in its own 3D view's top-left corner
  const SceneLayout& layout = shared_->layout();
  for (int lane = 0; lane < 3; ++lane) {
    const PixelRect view = layout.scene_rect(lane);
    const auto title =
        std::find_if(scene.over.texts.begin(), scene.over.texts.end(), [&](const TextItem& item) {
          return item.text == (*lanes_)[static_cast<size_t>(lane)].label;
        });
    ASSERT_NE(title, scene.over.texts.end());
    EXPECT_GT(title->baseline, view.y);
    EXPECT_LT(title->baseline, view.y + 0.25 * view.height);
    EXPECT_LT(title->x, view.x + 0.1 * view.width);
  }
}

TEST(FrameScene, HudShowsAChatteringForceAsItWas) {
  // F alternates +6 / -6 N every 1 ms tick; frames at 30 fps fall between rows. Linear
  // interpolation printed values in between (F -2.000 N): every frame must read +-6.000.
  sim::Trace trace = ramp_trace(0, 0.1, 0.5, 0, 0, 0);
  trace.rows.clear();
  for (int k = 0; k <= 2000; ++k) {
    sim::TraceRow row;
    row.t = k * 1e-3;
    row.F = row.F_hat = row.u = row.u_delayed = k % 2 == 0 ? 6 : -6;
    trace.rows.push_back(row);
  }
  RenderOptions options = small_frames();
  options.fps = 30;
  const SceneBuilder builder({{"chatter", trace}}, options);
  const Timeline& timeline = builder.timeline();
  ASSERT_GT(timeline.frames, 50);
  FrameScene scene;
  for (int frame = 0; frame < timeline.frames; ++frame) {
    builder.build(timeline.time(frame), scene);
    const LaneScene& lane = scene.lanes[0];
    ASSERT_TRUE(lane.now.F == 6 || lane.now.F == -6) << timeline.time(frame);
    const std::string value = printed("%+9.3f N", lane.now.F);
    EXPECT_TRUE(value == "   +6.000 N" || value == "   -6.000 N") << value;
    EXPECT_TRUE(has_text(scene.over, "F  " + value)) << timeline.time(frame);
    EXPECT_TRUE(has_text(scene.over, "F\u0302  " + printed("%+9.3f N", lane.now.F_hat)));
    EXPECT_EQ(std::abs(lane.command.force), 6);
  }
}

TEST_F(FrameSceneTest, ChartCursorsSweepThePlotFromStartToEnd) {
  const Timeline& timeline = shared_->timeline();
  for (size_t lane = 0; lane < 3; ++lane) {
    const LaneCharts& charts = shared_->charts()[lane];
    const int width = charts.position.plot.width;
    EXPECT_EQ(shared_->build(timeline.start).lanes[lane].chart_columns[0], 1);
    EXPECT_EQ(shared_->build(timeline.end).lanes[lane].chart_columns[0], width);
    const int middle =
        shared_->build(0.5 * (timeline.start + timeline.end)).lanes[lane].chart_columns[1];
    EXPECT_NEAR(middle, 0.5 * charts.friction.plot.width, 1.0);
  }
}

TEST_F(FrameSceneTest, ChartsShareOneRangeOverLanes) {
  const std::vector<LaneCharts>& charts = shared_->charts();
  for (const LaneCharts& lane : charts) {
    EXPECT_EQ(lane.position.range.lo, charts[0].position.range.lo);
    EXPECT_EQ(lane.friction.range.hi, charts[0].friction.range.hi);
    ASSERT_EQ(lane.position.series.size(), 2u);
    EXPECT_EQ(lane.position.series[0].xy.size(),
              2u * kChartVerticesPerColumn * static_cast<size_t>(lane.position.plot.width));
  }
  // F spans 0 .. 6 N over the lanes
  EXPECT_LT(charts[0].friction.range.lo, 0);
  EXPECT_GT(charts[0].friction.range.hi, 6);
}

TEST_F(FrameSceneTest, BuildingAgainReusesNothingStale) {
  FrameScene scene;
  shared_->build(1.7, scene);
  shared_->build(0.3, scene);
  const FrameScene fresh = shared_->build(0.3);
  EXPECT_EQ(scene.over.texts.size(), fresh.over.texts.size());
  EXPECT_EQ(scene.under.vertices.size(), fresh.under.vertices.size());
  for (size_t i = 0; i < fresh.lanes.size(); ++i) {
    EXPECT_EQ(scene.lanes[i].mesh.lit.size(), fresh.lanes[i].mesh.lit.size());
    EXPECT_EQ(scene.lanes[i].slider.lo.x, fresh.lanes[i].slider.lo.x);
  }
}

}  // namespace
}  // namespace sliderlab::render
