#include "render/frame_renderer.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include <array>
#include <stdexcept>

#include "render/osmesa_context.h"

namespace sliderlab::render {
namespace {

// Expects the image-space projection and the atlas bound. Opaque solid quads alone are
// drawn untextured and unblended, which llvmpipe fills several times faster.
void draw_batch(const Batch2D& batch, bool opaque_solids) {
  if (batch.vertices.empty()) return;
  const Vertex2D* first = batch.vertices.data();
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
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(batch.vertices.size()));
  glDisableClientState(GL_COLOR_ARRAY);
  if (!opaque_solids) {
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_BLEND);
  }
}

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

// State that holds for every frame: flat colours through the material, one white light.
void set_fixed_state() {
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
}

GLuint upload_atlas(const FontAtlas& fonts) {
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA8, fonts.width(), fonts.height(), 0, GL_ALPHA,
               GL_UNSIGNED_BYTE, fonts.bitmap().data());
  // nearest: glyph quads are pixel aligned, so each pixel reads exactly one texel
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  return texture;
}

// A chart's series in GL buffers, uploaded once: the polylines do not change over a render.
std::vector<GLuint> upload_series(const StripChart& chart) {
  std::vector<GLuint> buffers;
  for (const ChartSeries& series : chart.series) {
    GLuint buffer = 0;
    glGenBuffers(1, &buffer);
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(series.xy.size() * sizeof(float)),
                 series.xy.data(), GL_STATIC_DRAW);
    buffers.push_back(buffer);
  }
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  return buffers;
}

// OSMesa's buffer is RGBA with the bottom row first; frames are RGB, top row first.
void read_back(const std::uint8_t* rgba, int width, int height, Image& image) {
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

}  // namespace

struct FrameRenderer::Impl {
  Impl(const std::vector<Lane>& lanes, const RenderOptions& options);
  ~Impl();
  Impl(const Impl&) = delete;  // owns GL objects
  Impl& operator=(const Impl&) = delete;

  void begin_2d() const;
  void begin_3d(int lane) const;
  void draw_chart_series(const StripChart& chart, const std::vector<GLuint>& buffers,
                         int columns) const;

  SceneBuilder builder;
  OsmesaContext context;
  GLuint atlas_texture = 0;
  std::vector<std::array<std::vector<GLuint>, 2>> series_buffers;  // per lane: position, friction
  FrameScene scene;                                                // reused from frame to frame
};

FrameRenderer::Impl::Impl(const std::vector<Lane>& lanes, const RenderOptions& options)
    : builder(lanes, options), context(options.width, options.height) {
  set_fixed_state();
  atlas_texture = upload_atlas(builder.fonts());
  for (const LaneCharts& charts : builder.charts())
    series_buffers.push_back({upload_series(charts.position), upload_series(charts.friction)});
}

FrameRenderer::Impl::~Impl() {
  if (!context.make_current()) return;  // the objects go with the context anyway
  for (const auto& lane : series_buffers)
    for (const std::vector<GLuint>& buffers : lane)
      glDeleteBuffers(static_cast<GLsizei>(buffers.size()), buffers.data());
  glDeleteTextures(1, &atlas_texture);
}

void FrameRenderer::Impl::begin_2d() const {
  const SceneLayout& layout = builder.layout();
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
  const SceneLayout& layout = builder.layout();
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

void FrameRenderer::Impl::draw_chart_series(const StripChart& chart,
                                            const std::vector<GLuint>& buffers, int columns) const {
  for (size_t i = 0; i < chart.series.size(); ++i) {
    const Color& color = chart.series[i].color;
    glColor4d(color.r, color.g, color.b, 1);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[i]);
    glVertexPointer(2, GL_FLOAT, 0, nullptr);
    glDrawArrays(GL_LINE_STRIP, 0, kChartVerticesPerColumn * columns);
  }
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

FrameRenderer::FrameRenderer(const std::vector<Lane>& lanes, const RenderOptions& options)
    : impl_(std::make_unique<Impl>(lanes, options)) {}

FrameRenderer::~FrameRenderer() = default;

const Timeline& FrameRenderer::timeline() const {
  return impl_->builder.timeline();
}

const SceneLayout& FrameRenderer::layout() const {
  return impl_->builder.layout();
}

const SceneBuilder& FrameRenderer::scene_builder() const {
  return impl_->builder;
}

void FrameRenderer::render(double t, Image& image) {
  Impl& impl = *impl_;
  // another renderer on this thread may have taken over
  if (!impl.context.make_current())
    throw std::runtime_error("render: OSMesa could not make its context current");
  const SceneLayout& layout = impl.builder.layout();
  FrameScene& scene = impl.scene;
  impl.builder.build(t, scene);

  // backdrops and panels cover the whole frame, so only depth needs clearing
  glDisable(GL_SCISSOR_TEST);
  glClear(GL_DEPTH_BUFFER_BIT);
  impl.begin_2d();
  draw_batch(scene.under, true);

  // the 3D scenes: lanes' views do not overlap, so one depth clear serves them all
  for (size_t lane = 0; lane < scene.lanes.size(); ++lane) {
    const Mesh3D& mesh = scene.lanes[lane].mesh;
    impl.begin_3d(static_cast<int>(lane));
    glEnable(GL_LIGHTING);
    draw_vertices(mesh.lit, GL_TRIANGLES, true);
    glDisable(GL_LIGHTING);
    glLineWidth(2);
    draw_vertices(mesh.outlines, GL_LINES, false);
    glLineWidth(1);
    glDisable(GL_DEPTH_TEST);
    draw_vertices(mesh.overlay_lines, GL_LINES, false);
    draw_vertices(mesh.overlay, GL_TRIANGLES, false);
  }

  // chart lines (not antialiased: that costs llvmpipe more than the rest of the frame),
  // then all text and cursors
  impl.begin_2d();
  glLineWidth(layout.height() >= 540 ? 2.0f : 1.0f);
  for (size_t lane = 0; lane < scene.lanes.size(); ++lane) {
    const LaneCharts& charts = impl.builder.charts()[lane];
    const std::array<int, 2>& columns = scene.lanes[lane].chart_columns;
    impl.draw_chart_series(charts.position, impl.series_buffers[lane][0], columns[0]);
    impl.draw_chart_series(charts.friction, impl.series_buffers[lane][1], columns[1]);
  }
  glLineWidth(1);
  draw_batch(scene.over, false);

  read_back(impl.context.finish(), layout.width(), layout.height(), image);
}

}  // namespace sliderlab::render
