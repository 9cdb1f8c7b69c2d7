// Labels in frames of a real compare (Fig. 4.1's three cases, 20 s): at 1280x720 and at
// 640x360, at every frame time of a 30 fps render, no two text boxes intersect and no text
// box covers a lane's slider; at 640x360 no text is smaller than a readable minimum.
// A text box spans its pen's advance across and its face's line (ascent above the baseline,
// the rest of the pixel height below); the slider's box bounds its eight projected corners.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "render/frame_scene.h"
#include "scenario/build.h"
#include "scenario/cases.h"
#include "scenario/load.h"
#include "sim/simulation.h"

namespace sliderlab::render {
namespace {

constexpr int kReadablePx = 10;  // the smallest font a 640x360 frame may use, px

struct Rect {
  double x0, y0, x1, y1;
  bool intersects(const Rect& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

std::vector<Lane> compare_4_1() {
  std::vector<Lane> lanes;
  for (const std::string& name : scenario::default_case_names()) {
    const scenario::LoadOptions options =
        scenario::with_case(scenario::LoadOptions{}, *scenario::find_case(name));
    const scenario::Scenario s = scenario::load(
        std::filesystem::path(SLIDERLAB_SOURCE_DIR) / "scenarios/thesis/4_1_step.ini", options);
    lanes.push_back({name, sim::Simulation(scenario::build_simulation(s)).run().trace});
  }
  return lanes;
}

const std::vector<Lane>& lanes() {
  static const std::vector<Lane> cached = compare_4_1();
  return cached;
}

Rect text_box(const FontAtlas& fonts, const TextItem& item) {
  const double top = item.baseline - fonts.ascent(item.face);
  return {item.x, top, item.x + fonts.text_width(item.face, item.text),
          top + fonts.pixel_height(item.face)};
}

Rect slider_box(const SceneLayout& layout, int lane, const Box& box) {
  Rect r{INFINITY, INFINITY, -INFINITY, -INFINITY};
  for (const double x : {box.lo.x, box.hi.x})
    for (const double y : {box.lo.y, box.hi.y})
      for (const double z : {box.lo.z, box.hi.z}) {
        const ImagePoint p = layout.project(lane, {x, y, z});
        r = {std::min(r.x0, p.x), std::min(r.y0, p.y), std::max(r.x1, p.x), std::max(r.y1, p.y)};
      }
  return r;
}

class FrameLabels : public ::testing::TestWithParam<std::pair<int, int>> {};

TEST_P(FrameLabels, NeverOverlapEachOtherOrTheSlider) {
  RenderOptions options;
  options.width = GetParam().first;
  options.height = GetParam().second;
  options.png = options.video = false;
  const SceneBuilder builder(lanes(), options);
  const FontAtlas& fonts = builder.fonts();
  const Timeline& timeline = builder.timeline();
  ASSERT_GT(timeline.frames, 500);
  FrameScene scene;
  int failures = 0;
  for (int frame = 0; frame < timeline.frames && failures < 100000; ++frame) {
    builder.build(timeline.time(frame), scene);
    const std::vector<TextItem>& texts = scene.over.texts;
    // every arrow keeps its label: none is dropped to make room
    for (const char* name : {"u ", "F ", "F\u0302 "}) {
      const auto count = std::count_if(texts.begin(), texts.end(), [&](const TextItem& item) {
        const size_t n = std::string(name).size();  // the HUD's "F  +6.000 N" has two spaces
        return item.text.rfind(name, 0) == 0 && item.text.size() > n && item.text[n] != ' ';
      });
      EXPECT_EQ(count, 3) << "t " << scene.t << ": labels '" << name << "...'";
    }
    for (size_t i = 0; i < texts.size(); ++i) {
      const Rect a = text_box(fonts, texts[i]);
      EXPECT_GE(a.x0, 0) << texts[i].text;
      EXPECT_LE(a.x1, options.width) << texts[i].text;
      for (size_t j = i + 1; j < texts.size(); ++j)
        if (a.intersects(text_box(fonts, texts[j]))) {
          ADD_FAILURE() << "t " << scene.t << ": '" << texts[i].text << "' overlaps '"
                        << texts[j].text << "'";
          ++failures;
        }
      for (int lane = 0; lane < 3; ++lane)
        if (a.intersects(slider_box(builder.layout(), lane,
                                    scene.lanes[static_cast<size_t>(lane)].slider))) {
          ADD_FAILURE() << "t " << scene.t << ": '" << texts[i].text << "' covers lane " << lane
                        << "'s slider";
          ++failures;
        }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(BothSizes, FrameLabels,
                         ::testing::Values(std::pair{1280, 720}, std::pair{640, 360}));

TEST(FrameLabels, StayReadableAt640x360) {
  RenderOptions options;
  options.width = 640;
  options.height = 360;
  options.png = options.video = false;
  const SceneBuilder builder(lanes(), options);
  EXPECT_GE(builder.layout().small_font_px(), kReadablePx);
  EXPECT_GE(builder.layout().hud_font_px(), kReadablePx);
  const FrameScene scene = builder.build(1.3);
  for (const TextItem& item : scene.over.texts)
    EXPECT_GE(builder.fonts().pixel_height(item.face), kReadablePx) << item.text;
}

}  // namespace
}  // namespace sliderlab::render
