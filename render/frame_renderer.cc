#include "render/frame_renderer.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "render/font.h"
#include "render/osmesa_context.h"
#include "render/trace_sample.h"

namespace sliderlab::render {
namespace {

using report::TraceRow;

struct Color {
  double r, g, b;
};

constexpr Color kFrameBackground{0.08, 0.09, 0.11};
constexpr Color kSkyTop{0.15, 0.17, 0.21};
constexpr Color kSkyBottom{0.30, 0.32, 0.36};
constexpr Color kBase{0.24, 0.25, 0.28};
constexpr Color kRail{0.72, 0.74, 0.78};
constexpr Color kEndStop{0.13, 0.13, 0.15};
constexpr Color kTick{0.80, 0.82, 0.86};
constexpr Color kSlider{0.95, 0.55, 0.15};
constexpr Color kGhost{0.25, 0.85, 0.95};
constexpr Color kCommand{0.35, 0.85, 0.35};
constexpr Color kFriction{0.95, 0.28, 0.25};
constexpr Color kEstimate{0.85, 0.45, 0.98};
constexpr Color kText{0.92, 0.93, 0.95};
constexpr Color kDimText{0.62, 0.64, 0.68};
constexpr Color kPanel{0.11, 0.12, 0.15};
constexpr Color kGrid{0.26, 0.28, 0.32};

constexpr int kMaxFrames = 1'000'000;

struct Rgba8 {
  std::uint8_t r, g, b, a;
};

Rgba8 rgba8(const Color& c, double alpha = 1.0) {
  const auto byte = [](double value) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(value, 0.0, 1.0) * 255));
  };
  return {byte(c.r), byte(c.g), byte(c.b), byte(alpha)};
}

// Vertex layouts for glInterleaved-style client arrays: everything of a kind is drawn in one
// call, since each draw call costs llvmpipe far more than its few vertices.
struct Vertex2D {
  float x, y, u, v;
  Rgba8 color;
};

struct Vertex3D {
  float x, y, z, nx, ny, nz;
  Rgba8 color;
};

// Solid quads and text in image coordinates, drawn in order with the font atlas.
class Batch2D {
 public:
  explicit Batch2D(const FontAtlas& atlas) : atlas_(atlas) {}
  void clear() { vertices_.clear(); }

  void quad(double x0, double y0, double x1, double y1, Rgba8 top, Rgba8 bottom) {
    const float u = atlas_.solid_u();
    const float v = atlas_.solid_v();
    const auto f = [](double value) { return static_cast<float>(value); };
    push_quad({f(x0), f(y0), u, v, top}, {f(x1), f(y0), u, v, top}, {f(x1), f(y1), u, v, bottom},
              {f(x0), f(y1), u, v, bottom});
  }
  void quad(double x0, double y0, double x1, double y1, Rgba8 color) {
    quad(x0, y0, x1, y1, color, color);
  }
  // 1 px lines along the inside of the rectangle
  void outline(double x0, double y0, double x1, double y1, Rgba8 color) {
    quad(x0, y0, x1, y0 + 1, color);
    quad(x0, y1 - 1, x1, y1, color);
    quad(x0, y0 + 1, x0 + 1, y1 - 1, color);
    quad(x1 - 1, y0 + 1, x1, y1 - 1, color);
  }
  void text(int face, double x, double baseline, std::string_view utf8, Rgba8 color) {
    glyphs_.clear();
    atlas_.layout(face, static_cast<float>(x), static_cast<float>(baseline), utf8, glyphs_);
    for (const GlyphQuad& g : glyphs_)
      push_quad({g.x0, g.y0, g.u0, g.v0, color}, {g.x1, g.y0, g.u1, g.v0, color},
                {g.x1, g.y1, g.u1, g.v1, color}, {g.x0, g.y1, g.u0, g.v1, color});
  }
  double text_width(int face, std::string_view utf8) const { return atlas_.text_width(face, utf8); }

  // Expects the image-space projection and the atlas bound. Opaque solid quads alone are
  // drawn untextured and unblended, which llvmpipe fills several times faster.
  void draw(bool opaque_solids) const {
    if (vertices_.empty()) return;
    const Vertex2D* first = vertices_.data();
    if (opaque_solids) {
      glDisable(GL_BLEND);
    } else {
      glEnable(GL_BLEND);
      glEnable(GL_TEXTURE_2D);
      glEnableClientState(GL_TEXTURE_COORD_ARRAY);
      glTexCoordPointer(2, GL_FLOAT, sizeof(Vertex2D), &first->u);
    }
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, sizeof(Vertex2D), &first->x);
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vertex2D), &first->color);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices_.size()));
    glDisableClientState(GL_COLOR_ARRAY);
    if (!opaque_solids) {
      glDisableClientState(GL_TEXTURE_COORD_ARRAY);
      glDisable(GL_TEXTURE_2D);
      glDisable(GL_BLEND);
    }
  }

 private:
  void push_quad(const Vertex2D& a, const Vertex2D& b, const Vertex2D& c, const Vertex2D& d) {
    vertices_.insert(vertices_.end(), {a, b, c, a, c, d});
  }

  const FontAtlas& atlas_;
  std::vector<Vertex2D> vertices_;
  std::vector<GlyphQuad> glyphs_;
};

// One lane's 3D geometry for a frame, grouped by how it is drawn.
struct Mesh3D {
  std::vector<Vertex3D> lit;       // shaded triangles, depth tested
  std::vector<Vertex3D> outlines;  // unlit lines, depth tested
  std::vector<Vertex3D> overlay;   // unlit triangles over everything
  std::vector<Vertex3D> overlay_lines;

  void clear() {
    lit.clear();
    outlines.clear();
    overlay.clear();
    overlay_lines.clear();
  }

  static Vertex3D vertex(double x, double y, double z, const Vec3& n, Rgba8 color) {
    return {static_cast<float>(x),
            static_cast<float>(y),
            static_cast<float>(z),
            static_cast<float>(n.x),
            static_cast<float>(n.y),
            static_cast<float>(n.z),
            color};
  }
  void lit_quad(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& normal,
                Rgba8 color) {
    const Vertex3D va = vertex(a.x, a.y, a.z, normal, color);
    const Vertex3D vc = vertex(c.x, c.y, c.z, normal, color);
    lit.insert(lit.end(), {va, vertex(b.x, b.y, b.z, normal, color), vc, va, vc,
                           vertex(d.x, d.y, d.z, normal, color)});
  }
  void lit_triangle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& normal, Rgba8 color) {
    lit.insert(lit.end(),
               {vertex(a.x, a.y, a.z, normal, color), vertex(b.x, b.y, b.z, normal, color),
                vertex(c.x, c.y, c.z, normal, color)});
  }

  // Axis-aligned box, one normal per face (flat shading by the light).
  void box(const Vec3& lo, const Vec3& hi, Rgba8 color) {
    lit_quad({lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z}, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z},
             {0, 0, 1}, color);
    lit_quad({lo.x, lo.y, lo.z}, {lo.x, hi.y, lo.z}, {hi.x, hi.y, lo.z}, {hi.x, lo.y, lo.z},
             {0, 0, -1}, color);
    lit_quad({lo.x, hi.y, lo.z}, {lo.x, hi.y, hi.z}, {hi.x, hi.y, hi.z}, {hi.x, hi.y, lo.z},
             {0, 1, 0}, color);
    lit_quad({lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, lo.y, hi.z}, {lo.x, lo.y, hi.z},
             {0, -1, 0}, color);
    lit_quad({hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}, {hi.x, hi.y, hi.z}, {hi.x, lo.y, hi.z},
             {1, 0, 0}, color);
    lit_quad({lo.x, lo.y, lo.z}, {lo.x, lo.y, hi.z}, {lo.x, hi.y, hi.z}, {lo.x, hi.y, lo.z},
             {-1, 0, 0}, color);
  }

  void box_edges(const Vec3& lo, const Vec3& hi, Rgba8 color) {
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

  // Horizontal arrow from x0 with signed length along x, its shaft centred at (y, z): a box
  // shaft and a wedge head, both `thickness` deep.
  void arrow(double x0, double length, double y, double z, double thickness, Rgba8 color) {
    const double magnitude = std::abs(length);
    if (magnitude < 1e-12) return;
    const double direction = length > 0 ? 1.0 : -1.0;
    const double head_length = std::min(2.5 * thickness, magnitude);
    const double head_half_height = 1.25 * thickness;
    const double neck = x0 + direction * (magnitude - head_length);
    const double tip = x0 + length;
    const double half = 0.5 * thickness;
    if (magnitude > head_length)
      box({std::min(x0, neck), y - half, z - half}, {std::max(x0, neck), y + half, z + half},
          color);
    const double front = z + half;
    const double back = z - half;
    const Vec3 low_front{neck, y - head_half_height, front};
    const Vec3 high_front{neck, y + head_half_height, front};
    const Vec3 tip_front{tip, y, front};
    const Vec3 low_back{neck, y - head_half_height, back};
    const Vec3 high_back{neck, y + head_half_height, back};
    const Vec3 tip_back{tip, y, back};
    lit_triangle(low_front, tip_front, high_front, {0, 0, 1}, color);
    lit_triangle(low_back, high_back, tip_back, {0, 0, -1}, color);
    const double slant = std::hypot(head_length, head_half_height);
    const double nx = direction * head_half_height / slant;
    const double ny = head_length / slant;
    lit_quad(high_back, high_front, tip_front, tip_back, {nx, ny, 0}, color);
    lit_quad(low_back, tip_back, tip_front, low_front, {nx, -ny, 0}, color);
    lit_quad(low_back, low_front, high_front, high_back, {-direction, 0, 0}, color);
  }
};

// Draws an array of Vertex3D as `mode`, with normals when lit.
void draw_vertices(const std::vector<Vertex3D>& vertices, GLenum mode, bool lit) {
  if (vertices.empty()) return;
  const Vertex3D* first = vertices.data();
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, sizeof(Vertex3D), &first->x);
  glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vertex3D), &first->color);
  if (lit) {
    glEnableClientState(GL_NORMAL_ARRAY);
    glNormalPointer(GL_FLOAT, sizeof(Vertex3D), &first->nx);
  }
  glDrawArrays(mode, 0, static_cast<GLsizei>(vertices.size()));
  if (lit) glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
}

// 1, 2 or 5 times a power of ten, near `rough`.
double nice_step(double rough) {
  const double power = std::pow(10.0, std::floor(std::log10(rough)));
  const double mantissa = rough / power;
  return (mantissa < 1.5 ? 1 : mantissa < 3.5 ? 2 : mantissa < 7.5 ? 5 : 10) * power;
}

std::string format(const char* pattern, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, value);
  return buffer;
}

struct Range {
  double lo = 0;
  double hi = 0;
};

// Shared over lanes so the charts compare at a glance; padded so lines clear the frame.
Range value_range(const std::vector<Lane>& lanes, double start, double end,
                  std::initializer_list<double TraceRow::*> fields, double minimum_span) {
  double lo = INFINITY;
  double hi = -INFINITY;
  for (const Lane& lane : lanes)
    for (const TraceRow& row : lane.trace.rows) {
      if (row.t < start || row.t > end) continue;
      for (const auto field : fields) {
        lo = std::min(lo, row.*field);
        hi = std::max(hi, row.*field);
      }
    }
  if (!(hi >= lo)) lo = hi = 0;  // no row inside the window
  if (hi - lo < minimum_span) {
    const double middle = 0.5 * (lo + hi);
    lo = middle - 0.5 * minimum_span;
    hi = middle + 0.5 * minimum_span;
  }
  const double pad = 0.08 * (hi - lo);
  return {lo - pad, hi + pad};
}

// A signal decimated to the chart's pixel columns: per column the minimum and maximum over
// its time slice, in the order they occur, so spikes survive and the line stays continuous.
std::vector<float> chart_polyline(const report::Trace& trace, double TraceRow::*field, double start,
                                  double end, const PixelRect& plot, const Range& range) {
  const int columns = std::max(plot.width, 1);
  const double slice = (end - start) / columns;
  struct Bin {
    double lo, hi, t_lo, t_hi;
  };
  std::vector<Bin> bins(static_cast<size_t>(columns));
  for (int c = 0; c < columns; ++c) {
    const double t = start + (c + 0.5) * slice;
    const double value = sample_at(trace, t).*field;
    bins[static_cast<size_t>(c)] = {value, value, t, t};
  }
  for (const TraceRow& row : trace.rows) {
    if (row.t < start || row.t > end) continue;
    const int c = std::clamp(static_cast<int>((row.t - start) / slice), 0, columns - 1);
    Bin& bin = bins[static_cast<size_t>(c)];
    const double value = row.*field;
    if (value < bin.lo) bin = {value, bin.hi, row.t, bin.t_hi};
    if (value > bin.hi) bin = {bin.lo, value, bin.t_lo, row.t};
  }
  const auto to_y = [&](double value) {
    const double share = std::clamp((value - range.lo) / (range.hi - range.lo), 0.0, 1.0);
    return static_cast<float>(plot.y + plot.height - share * plot.height);
  };
  std::vector<float> xy;
  xy.reserve(static_cast<size_t>(columns) * 4);
  for (int c = 0; c < columns; ++c) {
    const Bin& bin = bins[static_cast<size_t>(c)];
    const float x = static_cast<float>(plot.x + c + 0.5);
    const bool low_first = bin.t_lo <= bin.t_hi;
    xy.insert(xy.end(),
              {x, to_y(low_first ? bin.lo : bin.hi), x, to_y(low_first ? bin.hi : bin.lo)});
  }
  return xy;
}

struct Series {
  GLuint buffer = 0;  // two vertices per plot column, in a GL buffer: uploaded once
  Color color;
};

struct Chart {
  PixelRect panel;
  PixelRect plot;
  Range range;
  std::vector<Series> series;
  bool friction = false;
};

struct LaneState {
  std::string label;
  report::Trace trace;
  bool command_is_delayed = true;  // u_delayed when the trace has it, else u
  Chart position_chart;
  Chart friction_chart;
};

PixelRect plot_area(const PixelRect& panel, int font_px) {
  const int left = static_cast<int>(std::lround(font_px * 3.6));
  const int bottom = font_px + 4;
  const int top = 4;
  const int right = 8;
  return {panel.x + left, panel.y + top, std::max(panel.width - left - right, 1),
          std::max(panel.height - top - bottom, 1)};
}

SceneLayout make_layout(const std::vector<Lane>& lanes, const RenderOptions& options) {
  double lo = INFINITY;
  double hi = -INFINITY;
  for (const Lane& lane : lanes)
    for (const TraceRow& row : lane.trace.rows) {
      lo = std::min({lo, row.p, row.r_p});
      hi = std::max({hi, row.p, row.r_p});
    }
  return SceneLayout(options.width, options.height, static_cast<int>(lanes.size()), lo, hi);
}

}  // namespace

Timeline make_timeline(const std::vector<Lane>& lanes, const RenderOptions& options) {
  if (lanes.empty()) throw std::runtime_error("render: no lanes to render");
  double trace_end = -INFINITY;
  for (const Lane& lane : lanes) {
    const std::string name = "lane '" + lane.label + "'";
    if (lane.label.empty()) throw std::runtime_error("render: a lane has no label");
    if (lane.trace.rows.empty())
      throw std::runtime_error("render: " + name + ": trace has no rows");
    double previous = -INFINITY;
    for (const TraceRow& row : lane.trace.rows) {
      for (const double value : {row.t, row.r_p, row.p, row.u, row.u_delayed, row.F, row.F_hat})
        if (!std::isfinite(value))
          throw std::runtime_error("render: " + name +
                                   ": non-finite value at t = " + format("%g", row.t));
      if (!(row.t > previous))
        throw std::runtime_error("render: " + name +
                                 ": time does not increase at t = " + format("%g", row.t));
      previous = row.t;
    }
    trace_end = std::max(trace_end, lane.trace.rows.back().t);
  }
  const auto check = [](bool ok, const std::string& what) {
    if (!ok) throw std::runtime_error("render: " + what);
  };
  check(options.width >= 16 && options.width <= 8192,
        "width must be 16..8192 px, not " + std::to_string(options.width));
  check(options.height >= 16 && options.height <= 8192,
        "height must be 16..8192 px, not " + std::to_string(options.height));
  check(!options.video || (options.width % 2 == 0 && options.height % 2 == 0),
        "width and height must be even for a yuv420p video (" + std::to_string(options.width) +
            "x" + std::to_string(options.height) + ")");
  check(options.height / static_cast<int>(lanes.size()) >= 16,
        "height " + std::to_string(options.height) + " px is too small for " +
            std::to_string(lanes.size()) + " lanes");
  check(std::isfinite(options.fps) && options.fps > 0 && options.fps <= 1000,
        "fps must be in (0, 1000], not " + format("%g", options.fps));
  check(std::isfinite(options.speed) && options.speed > 0,
        "speed must be > 0, not " + format("%g", options.speed));
  check(std::isfinite(options.start) && options.start >= 0,
        "start must be >= 0 s, not " + format("%g", options.start));
  const double end = options.end < 0 ? trace_end : options.end;
  check(std::isfinite(end), "end must be finite");
  check(end > options.start, "end (" + format("%g", end) + " s) must be after start (" +
                                 format("%g", options.start) + " s)");
  check(options.start < trace_end, "start (" + format("%g", options.start) +
                                       " s) is past the traces' end (" + format("%g", trace_end) +
                                       " s)");
  Timeline timeline;
  timeline.start = options.start;
  timeline.end = end;
  timeline.step = options.speed / options.fps;
  const double frames = std::floor((end - options.start) / timeline.step + 1e-9) + 1;
  check(frames <= kMaxFrames, format("%.0f", frames) + " frames is too many (at most " +
                                  std::to_string(kMaxFrames) + "); raise speed or lower fps");
  timeline.frames = static_cast<int>(frames);
  return timeline;
}

struct FrameRenderer::Impl {
  Impl(const std::vector<Lane>& lanes, const RenderOptions& options);
  ~Impl();

  void begin_2d() const;
  void begin_3d(int lane) const;
  void build_backdrop(int lane);
  void build_mesh(int lane, const TraceRow& now);
  void build_labels(int lane, const TraceRow& now);
  void build_hud(int lane, const TraceRow& now);
  void build_chart_labels(const Chart& chart, double t);
  void draw_chart_series(const Chart& chart, double t) const;
  int chart_columns(const Chart& chart, double t) const {
    const double share = (t - timeline.start) / (timeline.end - timeline.start);
    return std::clamp(static_cast<int>(share * chart.plot.width), 0, chart.plot.width - 1) + 1;
  }
  double command(const LaneState& lane, const TraceRow& row) const {
    return lane.command_is_delayed ? row.u_delayed : row.u;
  }

  Timeline timeline;
  SceneLayout layout;
  std::vector<LaneState> lanes;
  double metres_per_newton = 0;
  double tick_step = 0;
  FontAtlas fonts;
  int hud_face = 0;
  int small_face = 0;
  int title_face = 0;
  OsmesaContext context;
  GLuint atlas_texture = 0;
  Batch2D under;  // backdrops and panels, below everything
  Batch2D over;   // text and cursors, above everything
  Mesh3D mesh;
};

FrameRenderer::Impl::Impl(const std::vector<Lane>& source, const RenderOptions& options)
    : timeline(make_timeline(source, options)),
      layout(make_layout(source, options)),
      context(options.width, options.height),
      under(fonts),
      over(fonts) {
  hud_face = fonts.add_face(dejavu_font_path(true, false), layout.hud_font_px());
  small_face = fonts.add_face(dejavu_font_path(true, false), layout.small_font_px());
  title_face = fonts.add_face(dejavu_font_path(false, true), layout.hud_font_px());
  fonts.pack();

  // state that holds for every frame
  glDisable(GL_DITHER);
  glShadeModel(GL_SMOOTH);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  const GLfloat no_ambient[] = {0, 0, 0, 1};
  const GLfloat ambient[] = {0.35f, 0.35f, 0.35f, 1};
  const GLfloat diffuse[] = {0.75f, 0.75f, 0.75f, 1};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, no_ambient);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  glEnable(GL_LIGHT0);
  glEnableClientState(GL_VERTEX_ARRAY);

  glGenTextures(1, &atlas_texture);
  glBindTexture(GL_TEXTURE_2D, atlas_texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA8, fonts.width(), fonts.height(), 0, GL_ALPHA,
               GL_UNSIGNED_BYTE, fonts.bitmap().data());
  // nearest: glyph quads are pixel aligned, so each pixel reads exactly one texel
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);

  double max_force = 0;
  const Range position_range =
      value_range(source, timeline.start, timeline.end, {&TraceRow::p, &TraceRow::r_p}, 1e-3);
  const Range friction_range =
      value_range(source, timeline.start, timeline.end, {&TraceRow::F, &TraceRow::F_hat}, 1e-2);
  for (size_t i = 0; i < source.size(); ++i) {
    LaneState lane;
    lane.label = source[i].label;
    lane.trace = source[i].trace;
    lane.command_is_delayed = std::any_of(lane.trace.rows.begin(), lane.trace.rows.end(),
                                          [](const TraceRow& row) { return row.u_delayed != 0; });
    for (const TraceRow& row : lane.trace.rows)
      max_force =
          std::max({max_force, std::abs(command(lane, row)), std::abs(row.F), std::abs(row.F_hat)});
    const int index = static_cast<int>(i);
    const auto make_chart =
        [&](const PixelRect& panel, const Range& range, bool friction,
            std::initializer_list<std::pair<double TraceRow::*, Color>> fields) {
          Chart chart;
          chart.panel = panel;
          chart.plot = plot_area(panel, layout.small_font_px());
          chart.range = range;
          chart.friction = friction;
          for (const auto& [field, color] : fields) {
            const std::vector<float> xy =
                chart_polyline(lane.trace, field, timeline.start, timeline.end, chart.plot, range);
            Series series{0, color};
            glGenBuffers(1, &series.buffer);
            glBindBuffer(GL_ARRAY_BUFFER, series.buffer);
            glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(xy.size() * sizeof(float)),
                         xy.data(), GL_STATIC_DRAW);
            chart.series.push_back(series);
          }
          glBindBuffer(GL_ARRAY_BUFFER, 0);
          return chart;
        };
    lane.position_chart = make_chart(layout.position_chart_rect(index), position_range, false,
                                     {{&TraceRow::r_p, kGhost}, {&TraceRow::p, kSlider}});
    lane.friction_chart = make_chart(layout.friction_chart_rect(index), friction_range, true,
                                     {{&TraceRow::F, kFriction}, {&TraceRow::F_hat, kEstimate}});
    lanes.push_back(std::move(lane));
  }
  metres_per_newton = layout.props().arrow_max_length / (max_force > 0 ? max_force : 1.0);
  const Props& props = layout.props();
  tick_step = nice_step((props.rail_x_max - props.rail_x_min) / 12);
}

FrameRenderer::Impl::~Impl() {
  if (!context.make_current()) return;  // the objects go with the context anyway
  for (const LaneState& lane : lanes)
    for (const Chart* chart : {&lane.position_chart, &lane.friction_chart})
      for (const Series& series : chart->series) glDeleteBuffers(1, &series.buffer);
  glDeleteTextures(1, &atlas_texture);
}

void FrameRenderer::Impl::begin_2d() const {
  glDisable(GL_SCISSOR_TEST);
  glViewport(0, 0, layout.width(), layout.height());
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, layout.width(), layout.height(), 0, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_LIGHTING);
}

void FrameRenderer::Impl::begin_3d(int lane) const {
  const PixelRect rect = layout.scene_rect(lane);
  const int gl_y = layout.height() - rect.y - rect.height;  // GL counts rows from the bottom
  glViewport(rect.x, gl_y, rect.width, rect.height);
  glScissor(rect.x, gl_y, rect.width, rect.height);
  glEnable(GL_SCISSOR_TEST);  // wide lines must not spill into the next panel
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(layout.projection_matrix().data());
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(layout.view_matrix().data());
  // a directional light from the upper left front, fixed in the world
  const GLfloat light_direction[] = {-0.35f, 0.8f, 0.5f, 0};
  glLightfv(GL_LIGHT0, GL_POSITION, light_direction);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_BLEND);
}

void FrameRenderer::Impl::build_backdrop(int index) {
  const PixelRect scene = layout.scene_rect(index);
  under.quad(scene.x, scene.y, scene.x + scene.width, scene.y + scene.height, rgba8(kSkyTop),
             rgba8(kSkyBottom));
  const PixelRect hud = layout.hud_rect(index);
  under.quad(hud.x, hud.y, hud.x + hud.width, hud.y + hud.height, rgba8(kPanel));
  const LaneState& lane = lanes[static_cast<size_t>(index)];
  for (const Chart* chart : {&lane.position_chart, &lane.friction_chart}) {
    const PixelRect& panel = chart->panel;
    const PixelRect& plot = chart->plot;
    under.quad(panel.x, panel.y, panel.x + panel.width, panel.y + panel.height, rgba8(kPanel));
    under.outline(plot.x - 1, plot.y - 1, plot.x + plot.width + 1, plot.y + plot.height + 1,
                  rgba8(kGrid));
    if (chart->range.lo < 0 && chart->range.hi > 0) {
      const double zero =
          std::floor(plot.y + plot.height * chart->range.hi / (chart->range.hi - chart->range.lo));
      under.quad(plot.x, zero, plot.x + plot.width, zero + 1, rgba8(kGrid));
    }
  }
  if (index > 0) {
    // a dividing band between lanes
    const PixelRect rect = layout.lane_rect(index);
    under.quad(0, rect.y, layout.width(), rect.y + 2, rgba8(kFrameBackground));
  }
}

void FrameRenderer::Impl::build_mesh(int index, const TraceRow& now) {
  const Props& props = layout.props();
  const LaneState& lane = lanes[static_cast<size_t>(index)];
  mesh.clear();
  const double base_top = -props.rail_height;
  const double base_bottom = base_top - props.base_height;
  const double half_base = 0.5 * props.base_depth;
  const double overhang = 0.02 * (props.rail_x_max - props.rail_x_min);
  mesh.box({props.rail_x_min - overhang, base_bottom, -half_base},
           {props.rail_x_max + overhang, base_top, half_base}, rgba8(kBase));
  mesh.box({props.rail_x_min, -props.rail_height, -0.5 * props.rail_depth},
           {props.rail_x_max, 0, 0.5 * props.rail_depth}, rgba8(kRail));
  const double stop = 0.25 * props.slider_width;
  for (const double x : {props.rail_x_min - stop, props.rail_x_max})
    mesh.box({x, 0, -0.5 * props.rail_depth},
             {x + stop, 0.5 * props.slider_height, 0.5 * props.rail_depth}, rgba8(kEndStop));

  // the slider at p, flat-shaded so its front face has one colour
  const double half_width = 0.5 * props.slider_width;
  const double half_depth = 0.5 * props.slider_depth;
  mesh.box({now.p - half_width, 0, -half_depth},
           {now.p + half_width, props.slider_height, half_depth}, rgba8(kSlider));

  // forces on the slider, stacked above it: the command as it reaches the body, the
  // friction on the body (-F: it opposes motion) and its estimate drawn the same way
  const double thickness = props.arrow_thickness;
  mesh.arrow(now.p, command(lane, now) * metres_per_newton, props.arrow_y_command, 0, thickness,
             rgba8(kCommand));
  mesh.arrow(now.p, -now.F * metres_per_newton, props.arrow_y_friction, 0, thickness,
             rgba8(kFriction));
  mesh.arrow(now.p, -now.F_hat * metres_per_newton, props.arrow_y_estimate, 0, thickness,
             rgba8(kEstimate));

  // the reference: a ghost outline of the slider, slightly larger so it shows around it
  const double grow = 1.1;
  mesh.box_edges({now.r_p - grow * half_width, 0, -grow * half_depth},
                 {now.r_p + grow * half_width, grow * props.slider_height, grow * half_depth},
                 rgba8(kGhost));

  // the scale and the reference pointer on the base plate's front face
  const Vec3 none{};
  const double first_tick = std::ceil(props.rail_x_min / tick_step) * tick_step;
  for (double x = first_tick; x <= props.rail_x_max; x += tick_step) {
    const bool major = std::abs(std::remainder(x, 5 * tick_step)) < 1e-6 * tick_step;
    const double top = base_bottom + (major ? 0.22 : 0.12) * props.slider_height;
    mesh.overlay_lines.push_back(Mesh3D::vertex(x, base_bottom, half_base, none, rgba8(kTick)));
    mesh.overlay_lines.push_back(Mesh3D::vertex(x, top, half_base, none, rgba8(kTick)));
  }
  mesh.overlay.insert(mesh.overlay.end(),
                      {Mesh3D::vertex(now.r_p, props.pointer_tip_y, half_base, none, rgba8(kGhost)),
                       Mesh3D::vertex(now.r_p - props.pointer_half_width, props.pointer_base_y,
                                      half_base, none, rgba8(kGhost)),
                       Mesh3D::vertex(now.r_p + props.pointer_half_width, props.pointer_base_y,
                                      half_base, none, rgba8(kGhost))});
}

void FrameRenderer::Impl::build_labels(int index, const TraceRow& now) {
  const Props& props = layout.props();
  const LaneState& lane = lanes[static_cast<size_t>(index)];
  const PixelRect rect = layout.scene_rect(index);
  const int px = fonts.pixel_height(small_face);
  const double ascent = fonts.ascent(small_face);

  // the lane's name goes in the top-left corner; labels keep clear of it
  const int title_px = fonts.pixel_height(title_face);
  const double pad = 0.35 * title_px;
  const double title_right = rect.x + over.text_width(title_face, lane.label) + 2 * pad;
  const double title_bottom = rect.y + title_px + pad;

  // values of the scale's major ticks, under the base plate where there is room
  const double base_bottom = -props.rail_height - props.base_height;
  const double half_base = 0.5 * props.base_depth;
  const double major_step = 5 * tick_step;
  for (double x = std::ceil(props.rail_x_min / major_step) * major_step; x <= props.rail_x_max;
       x += major_step) {
    const ImagePoint foot = layout.project(index, {x, base_bottom, half_base});
    const double baseline = foot.y + 2 + ascent;
    if (baseline > rect.y + rect.height - 1) break;
    const std::string text = format("%.3g", std::abs(x) < 1e-9 * major_step ? 0.0 : x);
    over.text(small_face, foot.x - 0.5 * over.text_width(small_face, text), baseline, text,
              rgba8(kDimText));
  }

  // beside each arrow's tip, on the side it points to, kept inside the view; the friction
  // arrows show the force on the body (-F), their labels show F as the HUD does
  const auto label = [&](const char* name, double value, double force, double y,
                         const Color& color) {
    const double length = force * metres_per_newton;
    const ImagePoint tip = layout.project(index, {now.p + length, y, 0});
    const std::string text = std::string(name) + format(" %.2f N", value);
    const double width = over.text_width(small_face, text);
    const double baseline = tip.y + 0.35 * ascent;
    const bool beside_title = baseline - ascent < title_bottom;
    const double left_limit = (beside_title ? title_right : rect.x) + 2.0;
    double x = length >= 0 ? tip.x + 0.4 * px : tip.x - 0.4 * px - width;
    x = std::clamp(x, left_limit, std::max(left_limit, rect.x + rect.width - width - 2));
    over.text(small_face, x, baseline, text, rgba8(color));
  };
  const double u = command(lane, now);
  label("u", u, u, props.arrow_y_command, kCommand);
  label("F", now.F, -now.F, props.arrow_y_friction, kFriction);
  label("F\u0302", now.F_hat, -now.F_hat, props.arrow_y_estimate, kEstimate);

  over.quad(rect.x, rect.y, title_right, title_bottom, rgba8(kFrameBackground, 0.7));
  over.text(title_face, rect.x + pad, rect.y + 0.5 * pad + fonts.ascent(title_face), lane.label,
            rgba8(kText));
}

void FrameRenderer::Impl::build_hud(int index, const TraceRow& now) {
  const PixelRect rect = layout.hud_rect(index);
  const struct {
    const char* name;
    std::string value;
    Color color;
  } lines[] = {
      {"t  ", format("%9.3f s", now.t), kText},
      {"r_p", format("%+9.4f m", now.r_p), kGhost},
      {"p  ", format("%+9.4f m", now.p), kSlider},
      {"e  ", format("%+9.4f m", now.r_p - now.p), kText},
      {"F  ", format("%+9.3f N", now.F), kFriction},
      {"F\u0302  ", format("%+9.3f N", now.F_hat), kEstimate},
  };
  const int px = fonts.pixel_height(hud_face);
  const double line_height = std::min(1.25 * px, rect.height / 6.4);
  const double x = rect.x + 0.5 * px;
  double baseline = rect.y + 0.5 * (rect.height - 6 * line_height) + fonts.ascent(hud_face);
  for (const auto& line : lines) {
    over.text(hud_face, x, baseline, std::string(line.name) + line.value, rgba8(line.color));
    baseline += line_height;
  }
}

void FrameRenderer::Impl::build_chart_labels(const Chart& chart, double t) {
  const PixelRect& plot = chart.plot;
  const int columns = chart_columns(chart, t);
  over.quad(plot.x + columns - 1, plot.y, plot.x + columns, plot.y + plot.height,
            rgba8(kText, 0.6));

  // axis values left of the plot, times and legend below it
  const int px = fonts.pixel_height(small_face);
  const double ascent = fonts.ascent(small_face);
  const Rgba8 dim = rgba8(kDimText);
  const auto right_aligned = [&](double right, double baseline, const std::string& text) {
    over.text(small_face, right - over.text_width(small_face, text), baseline, text, dim);
  };
  const double label_right = plot.x - 0.3 * px;
  right_aligned(label_right, plot.y + ascent, format("%.3g", chart.range.hi));
  right_aligned(label_right, plot.y + plot.height, format("%.3g", chart.range.lo));
  const double below = plot.y + plot.height + 2 + ascent;
  over.text(small_face, plot.x, below, format("%.3g s", timeline.start), dim);
  right_aligned(plot.x + plot.width, below, format("%.3g s", timeline.end));

  const std::pair<std::string, Color> legend[2][3] = {
      {{"position m  ", kDimText}, {"p  ", kSlider}, {"r_p", kGhost}},
      {{"friction N  ", kDimText}, {"F  ", kFriction}, {"F\u0302", kEstimate}}};
  const auto& entries = legend[chart.friction ? 1 : 0];
  double width = 0;
  for (const auto& [text, color] : entries) width += over.text_width(small_face, text);
  double x = std::round(plot.x + 0.5 * (plot.width - width));
  for (const auto& [text, color] : entries) {
    over.text(small_face, x, below, text, rgba8(color));
    x += over.text_width(small_face, text);
  }
}

void FrameRenderer::Impl::draw_chart_series(const Chart& chart, double t) const {
  const int columns = chart_columns(chart, t);
  for (const Series& series : chart.series) {
    glColor4d(series.color.r, series.color.g, series.color.b, 1);
    glBindBuffer(GL_ARRAY_BUFFER, series.buffer);
    glVertexPointer(2, GL_FLOAT, 0, nullptr);
    glDrawArrays(GL_LINE_STRIP, 0, 2 * columns);
  }
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

FrameRenderer::FrameRenderer(const std::vector<Lane>& lanes, const RenderOptions& options)
    : impl_(std::make_unique<Impl>(lanes, options)) {}

FrameRenderer::~FrameRenderer() = default;

const Timeline& FrameRenderer::timeline() const {
  return impl_->timeline;
}

const SceneLayout& FrameRenderer::layout() const {
  return impl_->layout;
}

void FrameRenderer::render(double t, Image& image) {
  Impl& impl = *impl_;
  // another renderer on this thread may have taken over
  if (!impl.context.make_current())
    throw std::runtime_error("render: OSMesa could not make its context current");
  const SceneLayout& layout = impl.layout;
  const int lane_count = layout.lane_count();
  std::vector<TraceRow> now;
  for (const LaneState& lane : impl.lanes) now.push_back(sample_at(lane.trace, t));

  // backdrops and panels cover the whole frame, so only depth needs clearing
  glDisable(GL_SCISSOR_TEST);
  glClear(GL_DEPTH_BUFFER_BIT);
  impl.under.clear();
  for (int lane = 0; lane < lane_count; ++lane) impl.build_backdrop(lane);
  const int lanes_bottom = lane_count * layout.lane_rect(0).height;
  impl.under.quad(0, lanes_bottom, layout.width(), layout.height(), rgba8(kFrameBackground));
  impl.begin_2d();
  impl.under.draw(true);

  // the 3D scenes: lanes' views do not overlap, so one depth clear serves them all
  for (int lane = 0; lane < lane_count; ++lane) {
    impl.build_mesh(lane, now[static_cast<size_t>(lane)]);
    impl.begin_3d(lane);
    glEnable(GL_LIGHTING);
    draw_vertices(impl.mesh.lit, GL_TRIANGLES, true);
    glDisable(GL_LIGHTING);
    glLineWidth(2);
    draw_vertices(impl.mesh.outlines, GL_LINES, false);
    glLineWidth(1);
    glDisable(GL_DEPTH_TEST);
    draw_vertices(impl.mesh.overlay_lines, GL_LINES, false);
    draw_vertices(impl.mesh.overlay, GL_TRIANGLES, false);
  }

  // chart lines (not antialiased: that costs llvmpipe more than the rest of the frame),
  // then all text and cursors
  impl.begin_2d();
  glLineWidth(layout.height() >= 540 ? 2.0f : 1.0f);
  for (const LaneState& lane : impl.lanes) {
    impl.draw_chart_series(lane.position_chart, t);
    impl.draw_chart_series(lane.friction_chart, t);
  }
  glLineWidth(1);
  impl.over.clear();
  for (int lane = 0; lane < lane_count; ++lane) {
    const LaneState& state = impl.lanes[static_cast<size_t>(lane)];
    impl.build_labels(lane, now[static_cast<size_t>(lane)]);
    impl.build_hud(lane, now[static_cast<size_t>(lane)]);
    impl.build_chart_labels(state.position_chart, t);
    impl.build_chart_labels(state.friction_chart, t);
  }
  impl.over.draw(false);

  // OSMesa's buffer is RGBA with the bottom row first; frames are RGB, top row first
  const std::uint8_t* rgba = impl.context.finish();
  const int width = layout.width();
  const int height = layout.height();
  image.width = width;
  image.height = height;
  image.rgb.resize(static_cast<size_t>(width) * height * 3);
  for (int row = 0; row < height; ++row) {
    const std::uint8_t* source = rgba + static_cast<size_t>(height - 1 - row) * width * 4;
    std::uint8_t* target = image.rgb.data() + static_cast<size_t>(row) * width * 3;
    for (int column = 0; column < width; ++column) {
      target[0] = source[0];
      target[1] = source[1];
      target[2] = source[2];
      source += 4;
      target += 3;
    }
  }
}

}  // namespace sliderlab::render
