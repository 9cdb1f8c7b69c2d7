// The drawn load body, anchor post and springs: each spring spans exactly the gap between
// the faces it joins, has its rest length when the trace says the spring is relaxed and
// stretches by exactly the deflection; the simulation writes the positions they are drawn
// from (the motor's and the load's, the anchor's relaxed point) and the trace reads them back.
#include "render/compliance_geometry.h"

#include <gtest/gtest.h>

#include <cmath>

#include "render/scene_layout.h"
#include "test_support.h"

namespace sliderlab::render {
namespace {

Props props() {
  return SceneLayout(1280, 720, 1, 0.0, 1.0).props();
}

double length(const ComplianceScene::Spring& s) {
  return s.x1 - s.x0;
}

TEST(ComplianceGeometry, LoadSpringJoinsTheFacesAndStretchesByTheDeflection) {
  const Props p = props();
  const double w = p.slider_width;
  sim::TraceRow row;
  row.p_motor = 0.3;
  row.p_load = 0.3;
  // a trace that never closes the gap keeps the bare link of two widths
  sim::Trace trace;
  trace.extras = sim::kTraceLoad;
  trace.rows = {row};
  const double link = compliance_link(p, trace);
  EXPECT_NEAR(link, 2 * w, 1e-12);
  const ComplianceScene rest = compliance_scene(p, row, sim::kTraceLoad, row.p_motor, link);
  ASSERT_TRUE(rest.load);
  EXPECT_FALSE(rest.anchor);
  ASSERT_EQ(rest.springs.size(), 1u);
  EXPECT_NEAR(0.5 * (rest.load->lo.x + rest.load->hi.x), 0.3 + link, 1e-12);
  EXPECT_NEAR(rest.springs[0].x0, 0.3 + 0.5 * w, 1e-12);    // the motor's right face
  EXPECT_NEAR(rest.springs[0].x1, rest.load->lo.x, 1e-12);  // the load's left face
  EXPECT_NEAR(length(rest.springs[0]), link - w, 1e-12);    // rest length
  row.p_load = 0.3 + 0.004;  // the load 4 mm ahead: the coupling stretched by 4 mm
  const ComplianceScene pulled = compliance_scene(p, row, sim::kTraceLoad, row.p_motor, link);
  EXPECT_NEAR(length(pulled.springs[0]) - length(rest.springs[0]), 0.004, 1e-12);
}

TEST(ComplianceGeometry, AnchorSpringIsRelaxedWhereTheTraceSaysAndPullsTheOuterBody) {
  const Props p = props();
  const double w = p.slider_width, link = 2 * w;
  sim::TraceRow row;
  row.p = 0.2;
  row.x_anchor = 0.2;
  const ComplianceScene one = compliance_scene(p, row, sim::kTraceAnchor, row.p, link);
  ASSERT_TRUE(one.anchor);
  ASSERT_EQ(one.springs.size(), 1u);
  EXPECT_NEAR(one.springs[0].x0, 0.2 + 0.5 * w, 1e-12);
  EXPECT_NEAR(one.springs[0].x1, one.anchor->lo.x, 1e-12);
  const double rest = length(one.springs[0]);
  row.x_anchor = 0.5;  // the anchor 0.3 m ahead
  EXPECT_NEAR(length(compliance_scene(p, row, sim::kTraceAnchor, row.p, link).springs[0]) - rest,
              0.3, 1e-12);
  // on a two-mass rig the anchor spring starts at the load's right face
  row.p_motor = 0.2;
  row.p_load = 0.25;
  const ComplianceScene both =
      compliance_scene(p, row, sim::kTraceLoad | sim::kTraceAnchor, row.p_motor, link);
  ASSERT_EQ(both.springs.size(), 2u);
  EXPECT_NEAR(both.springs[1].x0, both.load->hi.x, 1e-12);
  EXPECT_NEAR(both.springs[1].x1, both.anchor->lo.x, 1e-12);
  EXPECT_NEAR(compliance_extent(p, row, sim::kTraceLoad | sim::kTraceAnchor, 0.2, link),
              both.anchor->hi.x, 1e-12);
  EXPECT_FALSE(compliance_scene(p, row, 0, 0.2, link).load);
}

// a soft coupling lets the motor run ahead of the load by more than a body's width, and
// a body pushed past its anchor: the link grows by the most the gap ever closes, so no
// drawn body reaches the next at any row, and the springs keep their rest length at rest
TEST(ComplianceGeometry, BodiesNeverRunIntoEachOtherHoweverFarTheSpringsDeflect) {
  const Props p = props();
  const double w = p.slider_width;
  sim::Trace trace;
  trace.extras = sim::kTraceLoad | sim::kTraceAnchor;
  for (int i = 0; i <= 100; ++i) {
    sim::TraceRow row;
    row.p_motor = 0.01 * i;
    row.p_load = row.p_motor - 3 * w * std::sin(0.1 * i);  // up to 3 widths behind or ahead
    row.x_anchor = row.p_load - 2 * w * std::cos(0.1 * i);
    trace.rows.push_back(row);
  }
  const double link = compliance_link(p, trace);
  EXPECT_NEAR(link, 2 * w + 3 * w, 0.01 * w);  // the largest closing is the load's, 3 widths
  for (const sim::TraceRow& row : trace.rows) {
    const ComplianceScene scene = compliance_scene(p, row, trace.extras, row.p_motor, link);
    ASSERT_TRUE(scene.load && scene.anchor);
    EXPECT_GE(scene.load->lo.x, row.p_motor + 0.5 * w + w - 1e-12) << row.p_load;
    EXPECT_GE(scene.anchor->lo.x, scene.load->hi.x + w - 1e-12) << row.x_anchor;
    EXPECT_NEAR(length(scene.springs[0]), link - w + (row.p_load - row.p_motor), 1e-12);
  }
}

TEST(ComplianceGeometry, SpringZigzagSpansItsEndsWithinItsAmplitude) {
  Mesh3D mesh;
  add_spring(mesh, {0.1, 0.4}, 0.05, 0.02, 0.01, {1, 1, 1});
  const auto& lines = mesh.overlay_lines;
  ASSERT_FALSE(lines.empty());
  ASSERT_EQ(lines.size() % 2, 0u);
  EXPECT_NEAR(lines.front().x, 0.1, 1e-6);
  EXPECT_NEAR(lines.back().x, 0.4, 1e-6);
  EXPECT_NEAR(lines.front().y, 0.05, 1e-6);
  EXPECT_NEAR(lines.back().y, 0.05, 1e-6);
  for (size_t i = 0; i < lines.size(); ++i) {
    EXPECT_LE(std::abs(lines[i].y - 0.05), 0.01 + 1e-6);
    EXPECT_EQ(lines[i].z, 0.02f);
    if (i % 2 == 1) {
      EXPECT_GT(lines[i].x, lines[i - 1].x);  // each segment runs left to right
    } else if (i > 1) {
      EXPECT_EQ(lines[i].x, lines[i - 1].x);  // and starts where the last ended
    }
  }
}

TEST(ComplianceGeometry, RunsWriteThePositionsTheScenesAreDrawnFrom) {
  // the stick-slip benchmark's anchor: a ramp at 0.1 m/s from 0, rest length 0
  const auto spring = testing::run_file("scenarios/benchmarks/lugre_stick_slip.ini",
                                        {"--scenario.duration=0.5", "--scenario.dt=1e-3"});
  EXPECT_EQ(spring.trace.extras, sim::kTraceAnchor);
  for (const auto& row : spring.trace.rows) ASSERT_NEAR(row.x_anchor, 0.1 * row.t, 1e-12);
  // a two-mass rig: p is the encoder's side, the motor here; the load moves after it
  const auto two =
      testing::run_file("scenarios/thesis/4_1_step.ini",
                        {"--scenario.rig=" + testing::kSourceDir + "/models/two_mass_rig.ini",
                         "--scenario.duration=2"});
  EXPECT_EQ(two.trace.extras, sim::kTraceLoad);
  for (const auto& row : two.trace.rows) ASSERT_EQ(row.p, row.p_motor);
  EXPECT_GT(two.trace.rows.back().p_load, 0.01);
  EXPECT_NE(two.trace.rows.back().p_load, two.trace.rows.back().p_motor);
}

}  // namespace
}  // namespace sliderlab::render
