// Frames are right, not just non-empty: the slider and the reference pointer stand where
// the camera projection puts them, arrows where the scene builds them, the HUD carries
// text, lanes differ exactly where their traces differ, and rendering is deterministic.
// Frames are rendered in memory, headless.
#include "render/frame_renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>

#include "render/trace_sample.h"
#include "render_test_support.h"

namespace sliderlab::render {
namespace {

using testing::ramp_trace;
using testing::small_frames;
using testing::three_lanes;

constexpr double kPixelTolerance = 2.0;  // px, between a drawn edge and the projection
constexpr int kColorTolerance = 12;      // per channel, within one flat-shaded face

struct Rgb {
  int r, g, b;
};

Rgb at(const Image& image, int column, int row) {
  const std::uint8_t* p = image.pixel(column, row);
  return {p[0], p[1], p[2]};
}

bool near(const Rgb& a, const Rgb& b, int tolerance) {
  return std::abs(a.r - b.r) <= tolerance && std::abs(a.g - b.g) <= tolerance &&
         std::abs(a.b - b.b) <= tolerance;
}

// The run of pixels in `row` around `column` whose colour is that of (column, row), as
// [first, last]; its middle, (first + last + 1) / 2, is in image coordinates.
struct PixelRun {
  int first, last;
  double middle() const { return 0.5 * (first + last + 1); }
  int length() const { return last - first + 1; }
};

PixelRun run_around(const Image& image, int column, int row, int tolerance) {
  const Rgb color = at(image, column, row);
  PixelRun run{column, column};
  while (run.first > 0 && near(at(image, run.first - 1, row), color, tolerance)) --run.first;
  while (run.last + 1 < image.width && near(at(image, run.last + 1, row), color, tolerance))
    ++run.last;
  return run;
}

// Pixels that differ between two equal-sized rectangles of an image, beyond what a shift
// of an edge by one pixel explains: the same geometry drawn at another place in the frame
// may round an edge that falls on a pixel centre the other way.
int differing_pixels(const Image& image, const PixelRect& a, const PixelRect& b) {
  int count = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const Rgb wanted = at(image, b.x + x, b.y + y);
      bool matched = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int column = std::clamp(x + dx, 0, a.width - 1);
          const int row = std::clamp(y + dy, 0, a.height - 1);
          matched = matched || near(at(image, a.x + column, a.y + row), wanted, 0);
        }
      if (!matched) ++count;
    }
  return count;
}

using FrameRendererTest = testing::ThreeLaneSuite<FrameRenderer>;

TEST_F(FrameRendererTest, SliderStandsWhereTheProjectionPutsItsPosition) {
  const SceneLayout& layout = shared_->layout();
  Image image;
  for (const double t : {0.3, 1.0, 1.7}) {
    shared_->render(t, image);
    for (int lane = 0; lane < 3; ++lane) {
      const sim::TraceRow now = sample_at((*lanes_)[static_cast<size_t>(lane)].trace, t);
      ASSERT_GT(std::abs(now.p - now.r_p), 2 * layout.props().slider_width)
          << "the ghost would cover the slider";
      const ImagePoint centre = layout.project(lane, layout.slider_front_center(now.p));
      const int column = static_cast<int>(centre.x);
      const int row = static_cast<int>(centre.y);
      const Rgb face = at(image, column, row);
      // the slider is orange: red well above green, green well above blue
      EXPECT_GT(face.r, face.g + 30) << "t=" << t << " lane " << lane;
      EXPECT_GT(face.g, face.b + 30) << "t=" << t << " lane " << lane;
      const PixelRun run = run_around(image, column, row, kColorTolerance);
      EXPECT_NEAR(run.middle(), layout.slider_column(lane, now.p), kPixelTolerance)
          << "t=" << t << " lane " << lane;
      // and the run is the front face, not the face plus its side: its width matches too
      const double half = 0.5 * layout.props().slider_width;
      const double expected_width =
          layout.slider_column(lane, now.p + half) - layout.slider_column(lane, now.p - half);
      EXPECT_NEAR(run.length(), expected_width, kPixelTolerance) << "t=" << t << " lane " << lane;
    }
  }
}

TEST_F(FrameRendererTest, SliderMovesByTheProjectedDistance) {
  // lane 0 ramps at 0.4 m/s: its slider moves right by the projection of that distance
  const SceneLayout& layout = shared_->layout();
  Image early;
  Image late;
  shared_->render(0.5, early);
  shared_->render(1.5, late);
  const auto column_of = [&](const Image& image, double p) {
    const ImagePoint centre = layout.project(0, layout.slider_front_center(p));
    return run_around(image, static_cast<int>(centre.x), static_cast<int>(centre.y),
                      kColorTolerance)
        .middle();
  };
  const double moved = column_of(late, 0.6) - column_of(early, 0.2);
  EXPECT_NEAR(moved, layout.slider_column(0, 0.6) - layout.slider_column(0, 0.2), kPixelTolerance);
  EXPECT_GT(moved, 100) << "0.4 m should span a good part of a 640 px frame";
}

TEST_F(FrameRendererTest, ReferencePointerStandsAtTheReference) {
  const SceneLayout& layout = shared_->layout();
  Image image;
  for (const double t : {0.3, 1.0, 1.7}) {
    shared_->render(t, image);
    for (int lane = 0; lane < 3; ++lane) {
      const double r_p = sample_at((*lanes_)[static_cast<size_t>(lane)].trace, t).r_p;
      const ImagePoint centre = layout.project(lane, layout.pointer_center(r_p));
      const int column = static_cast<int>(centre.x);
      const int row = static_cast<int>(centre.y);
      const Rgb pointer = at(image, column, row);
      // the ghost is cyan, drawn unlit
      EXPECT_GT(pointer.b, 200) << "t=" << t << " lane " << lane;
      EXPECT_GT(pointer.g, 180) << "t=" << t << " lane " << lane;
      EXPECT_LT(pointer.r, 100) << "t=" << t << " lane " << lane;
      const PixelRun run = run_around(image, column, row, 4);
      EXPECT_NEAR(run.middle(), centre.x, kPixelTolerance) << "t=" << t << " lane " << lane;
    }
  }
}

TEST_F(FrameRendererTest, ArrowsAreDrawnWhereTheSceneBuildsThem) {
  // the renderer draws the scene data it is given: the middle of each command arrow's
  // shaft front face is green (the largest force of the render, so its longest arrow)
  const SceneLayout& layout = shared_->layout();
  Image image;
  shared_->render(1.0, image);
  const FrameScene scene = shared_->scene_builder().build(1.0);
  for (int lane = 0; lane < 3; ++lane) {
    const Arrow& arrow = scene.lanes[static_cast<size_t>(lane)].command;
    ASSERT_GT(arrow.length, 5 * arrow.thickness);
    const Vec3 shaft_middle{arrow.x0 + 0.4 * arrow.length, arrow.y,
                            arrow.z + 0.5 * arrow.thickness};
    const ImagePoint centre = layout.project(lane, shaft_middle);
    const Rgb shaft = at(image, static_cast<int>(centre.x), static_cast<int>(centre.y));
    EXPECT_GT(shaft.g, shaft.r + 30) << "lane " << lane;
    EXPECT_GT(shaft.g, shaft.b + 30) << "lane " << lane;
  }
}

TEST_F(FrameRendererTest, HudCarriesText) {
  const SceneLayout& layout = shared_->layout();
  Image image;
  shared_->render(1.0, image);
  for (int lane = 0; lane < 3; ++lane) {
    const PixelRect hud = layout.hud_rect(lane);
    const Rgb panel = at(image, hud.x + 1, hud.y + 1);
    int ink = 0;
    for (int y = 0; y < hud.height; ++y)
      for (int x = 0; x < hud.width; ++x)
        if (!near(at(image, hud.x + x, hud.y + y), panel, 40)) ++ink;
    // six lines of text: a few percent of the panel, far from blank and far from full
    EXPECT_GT(ink, hud.width * hud.height / 50) << "lane " << lane;
    EXPECT_LT(ink, hud.width * hud.height / 2) << "lane " << lane;
  }
  // the time line changes with time
  Image later;
  shared_->render(1.5, later);
  const PixelRect hud = layout.hud_rect(0);
  int changed = 0;
  for (int y = 0; y < hud.height; ++y)
    for (int x = 0; x < hud.width; ++x)
      if (!near(at(image, hud.x + x, hud.y + y), at(later, hud.x + x, hud.y + y), 0)) ++changed;
  EXPECT_GT(changed, 10);
}

TEST_F(FrameRendererTest, LanesDifferWhereTracesDiffer) {
  const SceneLayout& layout = shared_->layout();
  Image image;
  shared_->render(1.0, image);
  for (int a = 0; a < 3; ++a)
    for (int b = a + 1; b < 3; ++b) {
      EXPECT_GT(differing_pixels(image, layout.scene_rect(a), layout.scene_rect(b)), 200)
          << "scenes of lanes " << a << " and " << b;
      EXPECT_GT(
          differing_pixels(image, layout.position_chart_rect(a), layout.position_chart_rect(b)), 50)
          << "position charts of lanes " << a << " and " << b;
    }
  // no_friction and compensated share r_p but not F: their friction charts differ
  EXPECT_GT(differing_pixels(image, layout.friction_chart_rect(0), layout.friction_chart_rect(2)),
            50);
}

TEST(FrameRenderer, LanesWithEqualTracesLookEqual) {
  const sim::Trace same = ramp_trace(0.1, 0.2, 0.7, 0, 6, 3);
  const std::vector<Lane> lanes = {
      {"case", ramp_trace(0.5, -0.2, 0.1, 0, 6, 5)}, {"case", same}, {"case", same}};
  FrameRenderer renderer(lanes, small_frames());
  Image image;
  renderer.render(0.9, image);
  const SceneLayout& layout = renderer.layout();
  // a handful of edge pixels of slanted slivers may round apart; a real difference is
  // hundreds of pixels
  EXPECT_LE(differing_pixels(image, layout.lane_rect(1), layout.lane_rect(2)), 20);
  EXPECT_GT(differing_pixels(image, layout.scene_rect(0), layout.scene_rect(1)), 200);
}

TEST(FrameRenderer, RenderingIsDeterministic) {
  const std::vector<Lane> lanes = three_lanes();
  Image first;
  Image second;
  {
    FrameRenderer renderer(lanes, small_frames());
    renderer.render_frame(7, first);
  }
  FrameRenderer renderer(lanes, small_frames());
  renderer.render_frame(3, second);  // a different frame in between must leave no trace
  renderer.render_frame(7, second);
  EXPECT_EQ(first.rgb, second.rgb);

  // nor does another renderer drawing on the same thread in between
  FrameRenderer other({{"other", ramp_trace(0.3, -0.1, 0.0, 0, 6, 1)}}, small_frames());
  Image elsewhere;
  other.render_frame(7, elsewhere);
  renderer.render_frame(7, second);
  EXPECT_EQ(first.rgb, second.rgb);
  EXPECT_NE(first.rgb, elsewhere.rgb);
}

}  // namespace
}  // namespace sliderlab::render
