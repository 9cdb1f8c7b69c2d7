#include "render/scene_geometry.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace sliderlab::render {
namespace {

// A box's faces: each corner picks lo (0) or hi (1) per axis, counter-clockwise seen from
// outside, so the winding agrees with the outward normal.
struct BoxFace {
  std::array<std::array<int, 3>, 4> corners{};
  Vec3 normal;
};

constexpr BoxFace kBoxFaces[] = {
    {{{{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}}, {0, 0, 1}},
    {{{{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}}}, {0, 0, -1}},
    {{{{0, 1, 0}, {0, 1, 1}, {1, 1, 1}, {1, 1, 0}}}, {0, 1, 0}},
    {{{{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}}}, {0, -1, 0}},
    {{{{1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 0, 1}}}, {1, 0, 0}},
    {{{{0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {0, 1, 0}}}, {-1, 0, 0}},
};

}  // namespace

Rgba8 rgba8(const Color& c, double alpha) {
  const auto byte = [](double value) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(value, 0.0, 1.0) * 255));
  };
  return {byte(c.r), byte(c.g), byte(c.b), byte(alpha)};
}

void Painter2D::quad(double x0, double y0, double x1, double y1, Rgba8 top, Rgba8 bottom) {
  const float u = atlas_.solid_u();
  const float v = atlas_.solid_v();
  const auto f = [](double value) { return static_cast<float>(value); };
  push_quad({f(x0), f(y0), u, v, top}, {f(x1), f(y0), u, v, top}, {f(x1), f(y1), u, v, bottom},
            {f(x0), f(y1), u, v, bottom});
}

void Painter2D::outline(double x0, double y0, double x1, double y1, Rgba8 color) {
  quad(x0, y0, x1, y0 + 1, color);
  quad(x0, y1 - 1, x1, y1, color);
  quad(x0, y0 + 1, x0 + 1, y1 - 1, color);
  quad(x1 - 1, y0 + 1, x1, y1 - 1, color);
}

void Painter2D::text(int face, double x, double baseline, std::string_view utf8, Rgba8 color) {
  batch_.texts.push_back({face, x, baseline, std::string(utf8), color});
  glyphs_.clear();
  atlas_.layout(face, static_cast<float>(x), static_cast<float>(baseline), utf8, glyphs_);
  for (const GlyphQuad& g : glyphs_)
    push_quad({g.x0, g.y0, g.u0, g.v0, color}, {g.x1, g.y0, g.u1, g.v0, color},
              {g.x1, g.y1, g.u1, g.v1, color}, {g.x0, g.y1, g.u0, g.v1, color});
}

void Painter2D::push_quad(const Vertex2D& a, const Vertex2D& b, const Vertex2D& c,
                          const Vertex2D& d) {
  batch_.vertices.insert(batch_.vertices.end(), {a, b, c, a, c, d});
}

void Mesh3D::clear() {
  lit.clear();
  outlines.clear();
  overlay.clear();
  overlay_lines.clear();
}

Vertex3D Mesh3D::vertex(double x, double y, double z, const Vec3& n, Rgba8 color) {
  return {static_cast<float>(x),
          static_cast<float>(y),
          static_cast<float>(z),
          static_cast<float>(n.x),
          static_cast<float>(n.y),
          static_cast<float>(n.z),
          color};
}

void Mesh3D::lit_quad(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d,
                      const Vec3& normal, Rgba8 color) {
  const Vertex3D va = vertex(a.x, a.y, a.z, normal, color);
  const Vertex3D vc = vertex(c.x, c.y, c.z, normal, color);
  lit.insert(lit.end(), {va, vertex(b.x, b.y, b.z, normal, color), vc, va, vc,
                         vertex(d.x, d.y, d.z, normal, color)});
}

void Mesh3D::lit_triangle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& normal,
                          Rgba8 color) {
  lit.insert(lit.end(), {vertex(a.x, a.y, a.z, normal, color), vertex(b.x, b.y, b.z, normal, color),
                         vertex(c.x, c.y, c.z, normal, color)});
}

void Mesh3D::box(const Box& box) {
  const Rgba8 color = rgba8(box.color);
  const auto corner = [&](const std::array<int, 3>& pick) {
    return Vec3{pick[0] ? box.hi.x : box.lo.x, pick[1] ? box.hi.y : box.lo.y,
                pick[2] ? box.hi.z : box.lo.z};
  };
  for (const BoxFace& face : kBoxFaces)
    lit_quad(corner(face.corners[0]), corner(face.corners[1]), corner(face.corners[2]),
             corner(face.corners[3]), face.normal, color);
}

void Mesh3D::box_edges(const Box& box) {
  const Vec3& lo = box.lo;
  const Vec3& hi = box.hi;
  const Rgba8 color = rgba8(box.color);
  const double xs[2] = {lo.x, hi.x};
  const double ys[2] = {lo.y, hi.y};
  const double zs[2] = {lo.z, hi.z};
  const Vec3 none{};
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      outlines.insert(
          outlines.end(),
          {vertex(lo.x, ys[a], zs[b], none, color), vertex(hi.x, ys[a], zs[b], none, color),
           vertex(xs[a], lo.y, zs[b], none, color), vertex(xs[a], hi.y, zs[b], none, color),
           vertex(xs[a], ys[b], lo.z, none, color), vertex(xs[a], ys[b], hi.z, none, color)});
}

void Mesh3D::arrow(const Arrow& arrow) {
  const double x0 = arrow.x0;
  const double length = arrow.length;
  const double y = arrow.y;
  const double z = arrow.z;
  const double thickness = arrow.thickness;
  const Rgba8 color = rgba8(arrow.color);
  const double magnitude = std::abs(length);
  if (magnitude < 1e-12) return;
  const double direction = length > 0 ? 1.0 : -1.0;
  const double head_length = std::min(2.5 * thickness, magnitude);
  const double head_half_height = 1.25 * thickness;
  const double neck = x0 + direction * (magnitude - head_length);
  const double tip = x0 + length;
  const double half = 0.5 * thickness;
  if (magnitude > head_length)
    box({{std::min(x0, neck), y - half, z - half},
         {std::max(x0, neck), y + half, z + half},
         arrow.color});
  // the head's wedge: the same triangle on its front and back face
  const auto wedge = [&](double face_z) {
    return std::array<Vec3, 3>{Vec3{neck, y - head_half_height, face_z},
                               Vec3{neck, y + head_half_height, face_z}, Vec3{tip, y, face_z}};
  };
  const auto [low_front, high_front, tip_front] = wedge(z + half);
  const auto [low_back, high_back, tip_back] = wedge(z - half);
  lit_triangle(low_front, tip_front, high_front, {0, 0, 1}, color);
  lit_triangle(low_back, high_back, tip_back, {0, 0, -1}, color);
  const double slant = std::hypot(head_length, head_half_height);
  const double nx = direction * head_half_height / slant;
  const double ny = head_length / slant;
  lit_quad(high_back, high_front, tip_front, tip_back, {nx, ny, 0}, color);
  lit_quad(low_back, tip_back, tip_front, low_front, {nx, -ny, 0}, color);
  lit_quad(low_back, low_front, high_front, high_back, {-direction, 0, 0}, color);
}

}  // namespace sliderlab::render
