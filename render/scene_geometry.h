// The plain data a frame is drawn from, and how shapes become it: colours, the two vertex
// layouts, 2D batches of quads and text (image px), 3D batches of boxes and arrows (world m).
//
//   Box{lo, hi} → 6 flat-shaded quads;  Arrow{x0, length} → box shaft + wedge head;
//   quad / outline / text (glyphs from FontAtlas) → triangles in image px
//
// No GL: frame_scene fills these batches and frame_renderer hands them to GL as they are,
// one draw call per batch, since each call costs llvmpipe far more than its few vertices.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "render/font.h"
#include "render/scene_layout.h"

namespace sliderlab::render {

struct Color {
  double r, g, b;  // 0..1
};

struct Rgba8 {
  std::uint8_t r, g, b, a;
};

// alpha 0..1; channels rounded to the nearest byte
Rgba8 rgba8(const Color& color, double alpha = 1.0);

// Vertex layouts for glInterleaved-style client arrays.
struct Vertex2D {
  float x, y, u, v;  // image px; atlas texture coordinates
  Rgba8 color;
};

struct Vertex3D {
  float x, y, z, nx, ny, nz;  // world m; unit normal (zero when unlit)
  Rgba8 color;
};

// A string placed in the image: its pen starts at column x on row `baseline`, px.
struct TextItem {
  int face = 0;
  double x = 0;
  double baseline = 0;
  std::string text;
  Rgba8 color{};
};

// Solid quads and text in image coordinates, drawn in order with the font atlas; the text
// items record what was written where.
struct Batch2D {
  std::vector<Vertex2D> vertices;  // triangles
  std::vector<TextItem> texts;
  void clear() {
    vertices.clear();
    texts.clear();
  }
};

// Appends shapes to a Batch2D, laying text out with the atlas it is drawn with.
class Painter2D {
 public:
  Painter2D(const FontAtlas& atlas, Batch2D& batch) : atlas_(atlas), batch_(batch) {}
  // vertical gradient from top to bottom colour
  void quad(double x0, double y0, double x1, double y1, Rgba8 top, Rgba8 bottom);
  void quad(double x0, double y0, double x1, double y1, Rgba8 color) {
    quad(x0, y0, x1, y1, color, color);
  }
  // 1 px lines along the inside of the rectangle
  void outline(double x0, double y0, double x1, double y1, Rgba8 color);
  void text(int face, double x, double baseline, std::string_view utf8, Rgba8 color);
  double text_width(int face, std::string_view utf8) const { return atlas_.text_width(face, utf8); }

 private:
  void push_quad(const Vertex2D& a, const Vertex2D& b, const Vertex2D& c, const Vertex2D& d);

  const FontAtlas& atlas_;
  Batch2D& batch_;
  std::vector<GlyphQuad> glyphs_;
};

// Axis-aligned box, m.
struct Box {
  Vec3 lo;
  Vec3 hi;
  Color color{};
};

// A force drawn along the rail: from x0 with signed length along x (m), its shaft centred at
// (y, z), `thickness` deep; a box shaft and a wedge head.
struct Arrow {
  double force = 0;   // N, the force it stands for
  double x0 = 0;      // m
  double length = 0;  // m, force times the render's metres per newton
  double y = 0;       // m
  double z = 0;       // m
  double thickness = 0;
  Color color{};
};

// One lane's 3D geometry for a frame, grouped by how it is drawn.
struct Mesh3D {
  std::vector<Vertex3D> lit;       // shaded triangles, depth tested
  std::vector<Vertex3D> outlines;  // unlit lines, depth tested
  std::vector<Vertex3D> overlay;   // unlit triangles over everything
  std::vector<Vertex3D> overlay_lines;

  void clear();
  static Vertex3D vertex(double x, double y, double z, const Vec3& normal, Rgba8 color);
  void lit_quad(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& normal,
                Rgba8 color);
  void lit_triangle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& normal, Rgba8 color);
  // one normal per face (flat shading by the light)
  void box(const Box& box);
  // the twelve edges as outlines
  void box_edges(const Box& box);
  // nothing for a length under 1e-12 m
  void arrow(const Arrow& arrow);
};

}  // namespace sliderlab::render
