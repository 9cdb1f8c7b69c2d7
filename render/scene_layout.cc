#include "render/scene_layout.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace sliderlab::render {
namespace {

constexpr double kHalfFovX = 25.0 * std::numbers::pi / 180.0;  // wide enough, little distortion
constexpr double kPitch = 20.0 * std::numbers::pi / 180.0;     // looking down onto the rail
constexpr double kSceneShare = 0.64;                           // of a lane's height; charts below
constexpr double kMinTravel = 0.01;                            // m shown even for a still slider

struct Vec4 {
  double x, y, z, w;
};

Vec4 multiply(const Matrix4& m, const Vec4& v) {
  return {m[0] * v.x + m[4] * v.y + m[8] * v.z + m[12] * v.w,
          m[1] * v.x + m[5] * v.y + m[9] * v.z + m[13] * v.w,
          m[2] * v.x + m[6] * v.y + m[10] * v.z + m[14] * v.w,
          m[3] * v.x + m[7] * v.y + m[11] * v.z + m[15] * v.w};
}

Vec3 normalized(const Vec3& v) {
  const double length = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  return {v.x / length, v.y / length, v.z / length};
}

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

double dot(const Vec3& a, const Vec3& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

Matrix4 look_at(const Vec3& eye, const Vec3& target) {
  const Vec3 forward = normalized({target.x - eye.x, target.y - eye.y, target.z - eye.z});
  const Vec3 side = normalized(cross(forward, {0, 1, 0}));
  const Vec3 up = cross(side, forward);
  return {side.x, up.x, -forward.x, 0, side.y,          up.y,          -forward.y,        0,
          side.z, up.z, -forward.z, 0, -dot(side, eye), -dot(up, eye), dot(forward, eye), 1};
}

Matrix4 perspective(double tan_half_fov_y, double aspect, double near, double far) {
  const double f = 1.0 / tan_half_fov_y;
  Matrix4 m{};
  m[0] = f / aspect;
  m[5] = f;
  m[10] = (far + near) / (near - far);
  m[11] = -1;
  m[14] = 2 * far * near / (near - far);
  return m;
}

}  // namespace

SceneLayout::SceneLayout(int width, int height, int lanes, double x_min, double x_max)
    : width_(width), height_(height), lanes_(lanes) {
  if (lanes < 1) throw std::runtime_error("render: no lanes");
  if (width < 16 || height < 16 * lanes)
    throw std::runtime_error("render: frame " + std::to_string(width) + "x" +
                             std::to_string(height) + " is too small for " + std::to_string(lanes) +
                             " lanes");
  lane_height_ = height / lanes;
  scene_height_ = static_cast<int>(std::lround(lane_height_ * kSceneShare));
  // readable down to 640x360 with three lanes (kMinFontPx), but never more HUD lines than
  // the view's height holds
  const int hud_fit = static_cast<int>(scene_height_ / 6.4);
  hud_font_px_ = std::min(
      std::clamp(static_cast<int>(std::lround(lane_height_ * 0.075)), kMinFontPx, 30), hud_fit);
  small_font_px_ = std::min(
      std::clamp(static_cast<int>(std::lround(hud_font_px_ * 0.8)), kMinFontPx, 24), hud_font_px_);
  // 16 monospace cells (about 0.6 em each) plus padding: "F̂     -12.345 N"
  hud_width_ = std::min(static_cast<int>(std::lround(hud_font_px_ * (0.61 * 16 + 1.0))), width / 3);

  if (!(x_max - x_min >= kMinTravel)) {
    const double middle = 0.5 * (x_min + x_max);
    x_min = middle - 0.5 * kMinTravel;
    x_max = middle + 0.5 * kMinTravel;
  }
  const double travel = x_max - x_min;
  const double aspect = static_cast<double>(width - hud_width_) / scene_height_;
  // The visible height at the rail is span/aspect; the props and the scale values take about
  // 4.8 slider heights of
  // it. The span holds the travel, a margin and the slider's own width (1.4 h).
  const double h_per_span = std::min(1.0 / (4.8 * aspect), 0.07);
  const double span = travel * 1.08 / (1.0 - 1.4 * h_per_span);
  const double h = h_per_span * span;
  const double x_middle = 0.5 * (x_min + x_max);

  props_.slider_height = h;
  props_.slider_width = 1.4 * h;
  props_.slider_depth = 1.2 * h;
  props_.rail_height = 0.3 * h;
  props_.rail_depth = 0.5 * h;
  props_.base_height = 0.6 * h;
  props_.base_depth = 1.8 * h;
  props_.rail_x_min = x_middle - 0.48 * span;
  props_.rail_x_max = x_middle + 0.48 * span;
  props_.arrow_y_command = 1.35 * h;
  props_.arrow_y_friction = 1.85 * h;
  props_.arrow_y_estimate = 2.35 * h;
  props_.arrow_thickness = 0.16 * h;
  props_.arrow_max_length = 0.2 * span;
  props_.pointer_tip_y = -0.32 * h;
  props_.pointer_base_y = -0.78 * h;
  props_.pointer_half_width = 0.28 * h;

  // aim at the middle of the props' vertical extent (base bottom to the top arrow)
  const double distance = 0.5 * span / std::tan(kHalfFovX);
  const Vec3 target{x_middle, 0.55 * h, 0};
  const Vec3 eye{x_middle, target.y + distance * std::sin(kPitch), distance * std::cos(kPitch)};
  view_ = look_at(eye, target);
  projection_ = perspective(std::tan(kHalfFovX) / aspect, aspect, 0.2 * distance, 4 * distance);
}

PixelRect SceneLayout::lane_rect(int lane) const {
  return {0, lane * lane_height_, width_, lane_height_};
}

PixelRect SceneLayout::scene_rect(int lane) const {
  return {0, lane * lane_height_, width_ - hud_width_, scene_height_};
}

PixelRect SceneLayout::hud_rect(int lane) const {
  return {width_ - hud_width_, lane * lane_height_, hud_width_, scene_height_};
}

PixelRect SceneLayout::position_chart_rect(int lane) const {
  return {0, lane * lane_height_ + scene_height_, width_ / 2, lane_height_ - scene_height_};
}

PixelRect SceneLayout::friction_chart_rect(int lane) const {
  return {width_ / 2, lane * lane_height_ + scene_height_, width_ - width_ / 2,
          lane_height_ - scene_height_};
}

ImagePoint SceneLayout::project(int lane, const Vec3& world) const {
  const Vec4 eye = multiply(view_, {world.x, world.y, world.z, 1});
  const Vec4 clip = multiply(projection_, eye);
  const PixelRect rect = scene_rect(lane);
  return {rect.x + 0.5 * (clip.x / clip.w + 1) * rect.width,
          rect.y + 0.5 * (1 - clip.y / clip.w) * rect.height};
}

Vec3 SceneLayout::slider_front_center(double x) const {
  return {x, 0.5 * props_.slider_height, 0.5 * props_.slider_depth};
}

Vec3 SceneLayout::pointer_center(double r_p) const {
  return {r_p, 0.5 * (props_.pointer_tip_y + props_.pointer_base_y), 0.5 * props_.base_depth};
}

}  // namespace sliderlab::render
