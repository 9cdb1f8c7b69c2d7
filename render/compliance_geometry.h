// The compliant parts of a rig as the scene draws them: a two-mass rig's load body and the
// spring that couples it to the motor, and the spring from the outer body to its anchor.
//
//   trace row (p_motor, p_load: kTraceLoad; x_anchor: kTraceAnchor) + props ->
//     load box at p_load + link, anchor post at x_anchor + link (+ link on a two-mass
//     rig), zigzag springs between the faces (Mesh3D overlay lines)
//
// The bodies start together and the spring to the anchor is relaxed at p = x_anchor, so
// the load and the post are drawn a fixed `link` (one per trace) to the right of where the
// trace puts them: every drawn spring has its rest length at rest and stretches by the real
// deflection (a few mm under 4.1's step at 2000 N/m: one pixel or so; the LuGre
// benchmark's spring, metres).
#pragma once

#include <optional>
#include <vector>

#include "render/scene_geometry.h"
#include "report/trace.h"

namespace sliderlab::render {

struct ComplianceScene {
  std::optional<Box> load;    // the load body (a two-mass rig)
  std::optional<Box> anchor;  // the anchor post (a spring to an anchor)
  // each spring's ends, m (x at its left end and at its right end)
  struct Spring {
    double x0 = 0, x1 = 0;
  };
  std::vector<Spring> springs;
};

// the gap the drawn link adds between a body and the next, m: two slider widths, plus
// the most the trace ever closes that gap (the motor ahead of the load, the outer body
// past its anchor), so a drawn body never runs into the next one
double compliance_link(const Props& props, const sim::Trace& trace);
// the slider box at x (its centre), m
Box slider_box(const Props& props, double x, const Color& color);

// what to draw for row, given the trace's optional groups and its compliance_link; the
// slider (motor) is at slider_x, m
ComplianceScene compliance_scene(const Props& props, const sim::TraceRow& row,
                                 sim::TraceExtras extras, double slider_x, double link);

// the rightmost x the compliance scene of row reaches, m (slider_x without a part)
double compliance_extent(const Props& props, const sim::TraceRow& row, sim::TraceExtras extras,
                         double slider_x, double link);

// a spring's zigzag at height y on the plane z, as line pairs, added to mesh.overlay_lines
void add_spring(Mesh3D& mesh, const ComplianceScene::Spring& spring, double y, double z,
                double amplitude, const Color& color);

}  // namespace sliderlab::render
