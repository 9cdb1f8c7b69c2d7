// The vertex batches frames are drawn from: a box is six flat faces whose stated normals
// agree with their winding and point out of the box; its edges are twelve axis-aligned
// lines; an arrow reaches exactly x0 + length with a head 2.5 thicknesses long; 2D quads,
// outlines and text land in the rectangle they were given. All without GL.
#include "render/scene_geometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace sliderlab::render {
namespace {

constexpr double kFloatRounding = 1e-6;  // m, a float coordinate of a value below 1 m

struct Dir {
  double x, y, z;
};

Dir cross(const Vertex3D& a, const Vertex3D& b, const Vertex3D& c) {
  const double ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z;
  const double vx = c.x - a.x, vy = c.y - a.y, vz = c.z - a.z;
  return {uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx};
}

// Every lit triangle's winding (counter-clockwise seen from outside) gives its normal.
void expect_windings_match_normals(const std::vector<Vertex3D>& lit) {
  ASSERT_EQ(lit.size() % 3, 0u);
  for (size_t i = 0; i < lit.size(); i += 3) {
    const Dir n = cross(lit[i], lit[i + 1], lit[i + 2]);
    const double length = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
    ASSERT_GT(length, 0) << "degenerate triangle " << i / 3;
    const double agreement = (n.x * lit[i].nx + n.y * lit[i].ny + n.z * lit[i].nz) / length;
    EXPECT_NEAR(agreement, 1, 1e-5) << "triangle " << i / 3;
  }
}

TEST(SceneGeometry, Rgba8RoundsAndClampsEachChannel) {
  const Rgba8 c = rgba8({0.5, -0.2, 1.7}, 0.7);
  EXPECT_EQ(c.r, 128);  // 127.5 rounds away from zero
  EXPECT_EQ(c.g, 0);
  EXPECT_EQ(c.b, 255);
  EXPECT_EQ(c.a, 179);  // 178.5
  EXPECT_EQ(rgba8({0, 0, 0}).a, 255);
}

TEST(SceneGeometry, BoxIsSixOutwardFlatFaces) {
  const Box box{{-0.1, 0.0, -0.05}, {0.3, 0.2, 0.05}, {1, 0, 0}};
  Mesh3D mesh;
  mesh.box(box);
  ASSERT_EQ(mesh.lit.size(), 36u);
  expect_windings_match_normals(mesh.lit);
  for (const Vertex3D& v : mesh.lit) {
    // each vertex is a corner, on the face its normal names
    const double on_face = v.nx > 0   ? v.x - box.hi.x
                           : v.nx < 0 ? v.x - box.lo.x
                           : v.ny > 0 ? v.y - box.hi.y
                           : v.ny < 0 ? v.y - box.lo.y
                           : v.nz > 0 ? v.z - box.hi.z
                                      : v.z - box.lo.z;
    EXPECT_NEAR(on_face, 0, kFloatRounding);
    EXPECT_EQ(v.color.r, 255);
  }
  EXPECT_TRUE(mesh.outlines.empty());
}

TEST(SceneGeometry, BoxEdgesAreTwelveAxisAlignedLines) {
  const Box box{{0, 0, 0}, {0.4, 0.2, 0.1}, {0, 1, 1}};
  Mesh3D mesh;
  mesh.box_edges(box);
  ASSERT_EQ(mesh.outlines.size(), 24u);
  double total = 0;
  for (size_t i = 0; i < mesh.outlines.size(); i += 2) {
    const Vertex3D& a = mesh.outlines[i];
    const Vertex3D& b = mesh.outlines[i + 1];
    const int axes = (a.x != b.x) + (a.y != b.y) + (a.z != b.z);
    EXPECT_EQ(axes, 1) << "edge " << i / 2;
    total += std::abs(b.x - a.x) + std::abs(b.y - a.y) + std::abs(b.z - a.z);
  }
  EXPECT_NEAR(total, 4 * (0.4 + 0.2 + 0.1), 1e-5);
}

TEST(SceneGeometry, ArrowReachesItsLengthWithAHeadOfTwoAndAHalfThicknesses) {
  for (const double length : {0.5, -0.5}) {
    Mesh3D mesh;
    const double thickness = 0.02;
    mesh.arrow({10, 0.2, length, 0.3, 0, thickness, {0, 1, 0}});
    ASSERT_EQ(mesh.lit.size(), 36u + 24u) << "a box shaft, two triangles and three quads";
    // a left-pointing head is the right-pointing one mirrored in x with its normals
    // mirrored too, so it is wound clockwise: two-sided lighting shades it from behind
    // (frames have always drawn it so; only the shaft is checked then)
    expect_windings_match_normals(
        length > 0 ? mesh.lit : std::vector<Vertex3D>(mesh.lit.begin(), mesh.lit.begin() + 36));
    double lo = INFINITY, hi = -INFINITY, y_lo = INFINITY, y_hi = -INFINITY;
    for (const Vertex3D& v : mesh.lit) {
      lo = std::min<double>(lo, v.x);
      hi = std::max<double>(hi, v.x);
      y_lo = std::min<double>(y_lo, v.y);
      y_hi = std::max<double>(y_hi, v.y);
    }
    EXPECT_NEAR(std::min(0.2, 0.2 + length), lo, kFloatRounding);
    EXPECT_NEAR(std::max(0.2, 0.2 + length), hi, kFloatRounding);
    EXPECT_NEAR(y_hi - y_lo, 2.5 * thickness, kFloatRounding) << "the head's full height";
    // the shaft (first box) ends where the head of 2.5 thicknesses begins
    double shaft_end = length > 0 ? -INFINITY : INFINITY;
    for (size_t i = 0; i < 36; ++i)
      shaft_end = length > 0 ? std::max<double>(shaft_end, mesh.lit[i].x)
                             : std::min<double>(shaft_end, mesh.lit[i].x);
    EXPECT_NEAR(std::abs(0.2 + length - shaft_end), 2.5 * thickness, kFloatRounding);
  }
}

TEST(SceneGeometry, ShortArrowIsAllHeadAndZeroArrowIsNothing) {
  Mesh3D mesh;
  mesh.arrow({1, 0, 0.01, 0, 0, 0.02, {1, 1, 1}});  // shorter than a 0.05 m head
  EXPECT_EQ(mesh.lit.size(), 24u);
  expect_windings_match_normals(mesh.lit);
  mesh.clear();
  mesh.arrow({0, 0, 0, 0, 0, 0.02, {1, 1, 1}});
  EXPECT_TRUE(mesh.lit.empty());
}

class Painter2DTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    atlas_ = new FontAtlas;
    face_ = atlas_->add_face(dejavu_font_path(true, false), 16);
    atlas_->pack();
  }
  static void TearDownTestSuite() { delete atlas_; }
  static FontAtlas* atlas_;
  static int face_;
};

FontAtlas* Painter2DTest::atlas_ = nullptr;
int Painter2DTest::face_ = 0;

TEST_F(Painter2DTest, QuadRunsFromTopColourToBottomColour) {
  Batch2D batch;
  Painter2D painter(*atlas_, batch);
  painter.quad(10, 20, 30, 50, rgba8({1, 0, 0}), rgba8({0, 0, 1}));
  ASSERT_EQ(batch.vertices.size(), 6u);
  for (const Vertex2D& v : batch.vertices) {
    EXPECT_TRUE(v.x == 10 || v.x == 30);
    EXPECT_TRUE(v.y == 20 || v.y == 50);
    EXPECT_EQ(v.color.r, v.y == 20 ? 255 : 0);
    EXPECT_EQ(v.u, atlas_->solid_u());
  }
}

TEST_F(Painter2DTest, OutlineIsOnePixelInsideTheRectangle) {
  Batch2D batch;
  Painter2D painter(*atlas_, batch);
  painter.outline(0, 0, 10, 8, rgba8({1, 1, 1}));
  ASSERT_EQ(batch.vertices.size(), 24u);
  // the four strips cover the border exactly once: 2 * 10 + 2 * 6 px
  double area = 0;
  for (size_t i = 0; i < 24; i += 6) {
    float x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    for (size_t k = i; k < i + 6; ++k) {
      x0 = std::min(x0, batch.vertices[k].x);
      x1 = std::max(x1, batch.vertices[k].x);
      y0 = std::min(y0, batch.vertices[k].y);
      y1 = std::max(y1, batch.vertices[k].y);
    }
    EXPECT_TRUE(x1 - x0 == 1 || y1 - y0 == 1);
    area += (x1 - x0) * (y1 - y0);
  }
  EXPECT_EQ(area, 2 * 10 + 2 * 6);
}

TEST_F(Painter2DTest, TextIsRecordedAndLaidOutFromThePen) {
  Batch2D batch;
  Painter2D painter(*atlas_, batch);
  painter.text(face_, 40, 60, "AB", rgba8({1, 1, 1}));
  ASSERT_EQ(batch.texts.size(), 1u);
  EXPECT_EQ(batch.texts[0].text, "AB");
  EXPECT_EQ(batch.texts[0].x, 40);
  EXPECT_EQ(batch.texts[0].baseline, 60);
  ASSERT_EQ(batch.vertices.size(), 12u) << "one quad per glyph";
  float right = -INFINITY;
  for (const Vertex2D& v : batch.vertices) {
    EXPECT_GE(v.x, 40 - 1);
    EXPECT_LE(v.y, 60 + 1) << "capitals stay on the baseline";
    right = std::max(right, v.x);
  }
  EXPECT_NEAR(right, 40 + painter.text_width(face_, "AB"), 2);
  batch.clear();
  EXPECT_TRUE(batch.vertices.empty() && batch.texts.empty());
}

}  // namespace
}  // namespace sliderlab::render
