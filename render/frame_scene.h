// What a frame shows, as plain data: for each lane the rail and slider at p, the reference
// ghost and pointer at r_p, force arrows of length force · metres_per_newton, a HUD, and
// strip charts up to the frame's time; all placed by SceneLayout.
//
//   Timeline + SceneLayout + trace sample at t → FrameScene{under, lanes[i], over}
//
// The mjv_ half of a MuJoCo-style split: no GL here, so a test can ask where the slider,
// an arrow or a label went without a context; frame_renderer only draws what this builds.
// What holds for a whole render (layout, fonts, chart polylines, the force scale) is made
// once by the SceneBuilder; build() then costs one trace sample per lane.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "render/compliance_geometry.h"
#include "render/font.h"
#include "render/frame_timeline.h"
#include "render/render.h"
#include "render/scene_geometry.h"
#include "render/scene_layout.h"
#include "render/strip_chart.h"

namespace sliderlab::render {

// One lane of one frame.
struct LaneScene {
  std::string label;
  sim::TraceRow now;           // the lane's trace sampled at the frame's time
  Box slider;                  // at p
  Box reference_ghost;         // at r_p, drawn as edges, slightly larger than the slider
  ComplianceScene compliance;  // a load body, an anchor and their springs, when the rig has them
  // forces on the slider, stacked above it: the command as it reaches the body and the
  // friction on the body (-F: it opposes motion) and its estimate (-F̂)
  Arrow command;
  Arrow friction;  // on a two-mass rig: the motor's (-F_motor)
  Arrow estimate;
  std::optional<Arrow> load_friction;  // a two-mass rig's load: -F_load, at the load body
  std::array<int, 2> chart_columns{};  // of the position and friction chart: see chart_columns
  Mesh3D mesh;                         // everything above, with rail, base plate and scale
};

struct FrameScene {
  double t = 0;                  // s
  Batch2D under;                 // backdrops and panels: opaque, below everything
  std::vector<LaneScene> lanes;  // in the order the lanes were given, top to bottom
  Batch2D over;                  // text and cursors, blended over everything
};

// A lane's charts, fixed for the render.
struct LaneCharts {
  StripChart position;  // r_p then p, m
  StripChart friction;  // F then F̂, N
};

class SceneBuilder {
 public:
  // Validates as make_timeline does (same errors); reads the DejaVu fonts.
  SceneBuilder(const std::vector<Lane>& lanes, const RenderOptions& options);

  const Timeline& timeline() const { return timeline_; }
  const SceneLayout& layout() const { return layout_; }
  const FontAtlas& fonts() const { return fonts_; }
  const std::vector<LaneCharts>& charts() const { return charts_; }
  // arrow length per force, m/N: the largest |u|, |F| or |F̂| of any lane's trace gets the
  // layout's longest arrow
  double metres_per_newton() const { return metres_per_newton_; }
  // spacing of the scale's ticks on the base plate, m (every fifth is major and labelled)
  double tick_step() const { return tick_step_; }

  // The scene at sim time t (s), into scene (its buffers are reused).
  void build(double t, FrameScene& scene) const;
  FrameScene build(double t) const {
    FrameScene scene;
    build(t, scene);
    return scene;
  }

 private:
  struct LaneSource {
    std::string label;
    sim::Trace trace;
    bool command_is_delayed = true;  // u_delayed when the trace has it, else u
    double link = 0;                 // compliance_link of the trace, m
  };
  double command(const LaneSource& lane, const sim::TraceRow& row) const {
    return lane.command_is_delayed ? row.u_delayed : row.u;
  }
  void build_backdrop(int lane, Painter2D& under) const;
  void build_lane(int lane, double t, LaneScene& scene) const;
  void build_labels(int lane, const LaneScene& scene, Painter2D& over) const;
  void build_hud(int lane, const sim::TraceRow& now, Painter2D& over) const;
  void build_chart_labels(const StripChart& chart, int columns, Painter2D& over) const;

  Timeline timeline_;
  SceneLayout layout_;
  FontAtlas fonts_;
  int hud_face_ = 0;
  int small_face_ = 0;
  int title_face_ = 0;
  std::vector<LaneSource> lanes_;
  std::vector<LaneCharts> charts_;
  double metres_per_newton_ = 0;
  double tick_step_ = 0;
};

}  // namespace sliderlab::render
