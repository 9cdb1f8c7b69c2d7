// Which sim time each frame shows, checked exactly: t_k = start + k * speed / fps for every
// t_k <= end, with steps chosen to be exact in binary so no tolerance hides an off-by-one;
// and every bad lane or option fails with a message naming it. No GL context is created.
#include "render/frame_timeline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "render_test_support.h"

namespace sliderlab::render {
namespace {

using testing::kTraceLength;
using testing::ramp_trace;
using testing::three_lanes;

RenderOptions options_at(double fps, double speed, double start, double end) {
  RenderOptions options;
  options.width = 640;
  options.height = 360;
  options.fps = fps;
  options.speed = speed;
  options.start = start;
  options.end = end;
  options.png = false;
  options.video = false;
  return options;
}

std::string error_of(const std::vector<Lane>& lanes, const RenderOptions& options) {
  try {
    make_timeline(lanes, options);
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "no error";
}

TEST(FrameTimeline, FrameTimesStepBySpeedOverFpsFromStart) {
  // 0.5 sim s per video s at 8 fps: 1/16 s per frame, exact in binary
  const Timeline timeline = make_timeline(three_lanes(), options_at(8, 0.5, 0.25, 1.25));
  EXPECT_EQ(timeline.step, 0.0625);
  EXPECT_EQ(timeline.start, 0.25);
  EXPECT_EQ(timeline.end, 1.25);
  EXPECT_EQ(timeline.frames, 17);  // (1.25 - 0.25) / 0.0625 = 16 steps, both ends shown
  for (int k = 0; k < timeline.frames; ++k) EXPECT_EQ(timeline.time(k), 0.25 + k / 16.0) << k;
  EXPECT_EQ(timeline.time(timeline.frames - 1), 1.25);
}

TEST(FrameTimeline, LastFrameIsAtOrJustBeforeEnd) {
  // end between two frame times: the frame after it is not shown
  const Timeline timeline = make_timeline(three_lanes(), options_at(4, 1, 0, 1.3));
  EXPECT_EQ(timeline.frames, 6);  // 0, 0.25, ..., 1.25; 1.5 is past 1.3
  EXPECT_LE(timeline.time(timeline.frames - 1), 1.3);
  EXPECT_GT(timeline.time(timeline.frames), 1.3);
}

TEST(FrameTimeline, SpeedAboveOneSkipsSimTime) {
  // time lapse: 2 sim s per video s at 10 fps from 0.5 s to the traces' end (2 s)
  const Timeline timeline = make_timeline(three_lanes(), options_at(10, 2, 0.5, -1));
  EXPECT_EQ(timeline.frames, 8);  // 0.5, 0.7, ..., 1.9
  EXPECT_DOUBLE_EQ(timeline.time(7), 1.9);
}

TEST(FrameTimeline, EndDefaultsToTheLongestTrace) {
  sim::Trace short_trace = ramp_trace(0, 0.1, 0, 0, 0, 0);
  short_trace.rows.resize(short_trace.rows.size() / 2);  // ends at about half the length
  const std::vector<Lane> lanes = {{"short", short_trace},
                                   {"long", ramp_trace(0, 0.1, 0, 0, 0, 0)}};
  const Timeline timeline = make_timeline(lanes, options_at(4, 1, 0, -1));
  EXPECT_DOUBLE_EQ(timeline.end, kTraceLength);
  EXPECT_EQ(timeline.frames, static_cast<int>(kTraceLength * 4) + 1);
}

TEST(FrameTimeline, RejectsBadOptionsWithTheirNames) {
  const std::vector<Lane> lanes = three_lanes();
  const auto names = [&](const RenderOptions& options, const std::string& word) {
    return error_of(lanes, options).find(word) != std::string::npos;
  };
  EXPECT_TRUE(names(options_at(0, 1, 0, -1), "fps"));
  EXPECT_TRUE(names(options_at(1001, 1, 0, -1), "fps"));
  EXPECT_TRUE(names(options_at(30, 0, 0, -1), "speed"));
  EXPECT_TRUE(names(options_at(30, std::numeric_limits<double>::infinity(), 0, -1), "speed"));
  EXPECT_TRUE(names(options_at(30, 1, -1, -1), "start"));
  EXPECT_TRUE(names(options_at(30, 1, 5, -1), "end (2 s) must be after start (5 s)"));
  EXPECT_TRUE(names(options_at(30, 1, 5, 10), "past the traces' end"));
  EXPECT_TRUE(names(options_at(30, 1, 1, 0.5), "must be after start"));
  EXPECT_TRUE(names(options_at(1000, 1e-6, 0, -1), "too many"));
  RenderOptions options = options_at(30, 1, 0, -1);
  options.width = 641;
  options.video = true;
  EXPECT_TRUE(names(options, "even"));
  options.video = false;
  EXPECT_EQ(error_of(lanes, options), "no error") << "odd sizes are fine for PNGs";
  options = options_at(30, 1, 0, -1);
  options.width = 15;
  EXPECT_TRUE(names(options, "width"));
  options = options_at(30, 1, 0, -1);
  options.height = 40;
  EXPECT_TRUE(names(options, "too small for 3 lanes"));
}

TEST(FrameTimeline, RejectsBadLanesNamingTheLane) {
  const RenderOptions options = options_at(30, 1, 0, -1);
  EXPECT_NE(error_of({}, options).find("no lanes"), std::string::npos);
  EXPECT_NE(error_of({{"", ramp_trace(0, 0, 0, 0, 0, 0)}}, options).find("no label"),
            std::string::npos);
  EXPECT_NE(error_of({{"empty", {}}}, options).find("lane 'empty': trace has no rows"),
            std::string::npos);

  sim::Trace backwards = ramp_trace(0, 0.1, 0, 0, 0, 0);
  backwards.rows[5].t = backwards.rows[4].t;
  EXPECT_NE(error_of({{"ok", ramp_trace(0, 0, 0, 0, 0, 0)}, {"stuck", backwards}}, options)
                .find("lane 'stuck': time does not increase"),
            std::string::npos);

  sim::Trace broken = ramp_trace(0, 0.1, 0, 0, 0, 0);
  broken.rows[3].F = std::nan("");
  EXPECT_NE(error_of({{"nan", broken}}, options).find("lane 'nan': non-finite value"),
            std::string::npos);
}

}  // namespace
}  // namespace sliderlab::render
