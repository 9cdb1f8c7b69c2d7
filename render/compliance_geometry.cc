#include "render/compliance_geometry.h"

#include <algorithm>

namespace sliderlab::render {
namespace {

constexpr int kZigzags = 8;  // points of a drawn spring

}  // namespace

double compliance_link(const Props& props, const sim::Trace& trace) {
  double closing = 0;  // m
  for (const sim::TraceRow& row : trace.rows) {
    const bool two_mass = (trace.extras & sim::kTraceLoad) != 0;
    if (two_mass) closing = std::max(closing, row.p_motor - row.p_load);
    if (trace.extras & sim::kTraceAnchor)
      closing = std::max(closing, (two_mass ? row.p_load : row.p) - row.x_anchor);
  }
  return 2.0 * props.slider_width + closing;
}

Box slider_box(const Props& props, double x, const Color& color) {
  const double half_width = 0.5 * props.slider_width;
  const double half_depth = 0.5 * props.slider_depth;
  return {
      {x - half_width, 0, -half_depth}, {x + half_width, props.slider_height, half_depth}, color};
}

ComplianceScene compliance_scene(const Props& props, const sim::TraceRow& row,
                                 sim::TraceExtras extras, double slider_x, double link) {
  ComplianceScene scene;
  const double half_width = 0.5 * props.slider_width;
  // the body the anchor spring pulls: the load on a two-mass rig, else the slider
  double outer_x = slider_x;
  double offset = 0;  // how far right of its trace position the outer body is drawn
  if (extras & sim::kTraceLoad) {
    offset = link;
    outer_x = row.p_load + offset;
    scene.load = slider_box(props, outer_x, {0.35, 0.60, 0.95});
    scene.springs.push_back({slider_x + half_width, outer_x - half_width});
  }
  if (extras & sim::kTraceAnchor) {
    const double post_x = row.x_anchor + offset + link;
    const double post_half = 0.1 * props.slider_width;
    scene.anchor = Box{{post_x - post_half, 0, -0.5 * props.slider_depth},
                       {post_x + post_half, 1.2 * props.slider_height, 0.5 * props.slider_depth},
                       {0.55, 0.57, 0.62}};
    scene.springs.push_back({outer_x + half_width, post_x - post_half});
  }
  return scene;
}

double compliance_extent(const Props& props, const sim::TraceRow& row, sim::TraceExtras extras,
                         double slider_x, double link) {
  const ComplianceScene scene = compliance_scene(props, row, extras, slider_x, link);
  double right = slider_x;
  if (scene.load) right = std::max(right, scene.load->hi.x);
  if (scene.anchor) right = std::max(right, scene.anchor->hi.x);
  return right;
}

void add_spring(Mesh3D& mesh, const ComplianceScene::Spring& spring, double y, double z,
                double amplitude, const Color& color) {
  const Vec3 none{};
  const Rgba8 rgba = rgba8(color);
  const auto point = [&](int i) {
    // the ends on the centre line, the points in between alternately above and below
    const double x = spring.x0 + (spring.x1 - spring.x0) * i / (kZigzags + 1);
    const double up = i == 0 || i == kZigzags + 1 ? 0.0 : (i % 2 ? amplitude : -amplitude);
    return Mesh3D::vertex(x, y + up, z, none, rgba);
  };
  for (int i = 0; i <= kZigzags; ++i) {
    mesh.overlay_lines.push_back(point(i));
    mesh.overlay_lines.push_back(point(i + 1));
  }
}

}  // namespace sliderlab::render
