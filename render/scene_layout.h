// Where everything goes in a frame: lane bands, the 3D view with its camera, the HUD and the
// strip charts, and the sizes of the 3D props. Pure geometry, no GL, so tests can predict
// pixel positions.
//
// World frame (m): x along the rail (the trace's position, unscaled), y up (rail top at 0),
// z towards the camera. Image frame (px): x right, y down from the top-left corner; pixel
// (column c, row r) covers [c, c+1) x [r, r+1), so its centre is (c + 0.5, r + 0.5).
#pragma once

#include <array>

namespace sliderlab::render {

struct Vec3 {
  double x = 0;
  double y = 0;
  double z = 0;
};

struct ImagePoint {
  double x = 0;  // px from the left edge
  double y = 0;  // px from the top edge
};

struct PixelRect {
  int x = 0;  // left column
  int y = 0;  // top row
  int width = 0;
  int height = 0;
};

// Sizes of the 3D props, m; all derived from the slider height h so they suit any travel.
struct Props {
  double slider_width = 0;
  double slider_height = 0;
  double slider_depth = 0;
  double rail_height = 0;  // rail occupies y in [-rail_height, 0]
  double rail_depth = 0;
  double base_height = 0;  // base plate below the rail
  double base_depth = 0;
  double rail_x_min = 0;  // rail ends
  double rail_x_max = 0;
  double arrow_y_command = 0;  // centre heights of the force arrows above the slider
  double arrow_y_friction = 0;
  double arrow_y_estimate = 0;
  double arrow_thickness = 0;
  double arrow_max_length = 0;  // length of the largest force in the render
  // the reference pointer: a triangle on the base plate's front face, tip up at r_p
  double pointer_tip_y = 0;
  double pointer_base_y = 0;
  double pointer_half_width = 0;
};

using Matrix4 = std::array<double, 16>;

// The smallest font a frame uses while its lanes have room for it (a 640x360 frame of three
// lanes does): px, DejaVu Sans Mono.
inline constexpr int kMinFontPx = 10;  // column-major, as glLoadMatrixd takes it

class SceneLayout {
 public:
  // x_min, x_max: the positions the rail must show (every p and r_p of every lane), m.
  SceneLayout(int width, int height, int lanes, double x_min, double x_max);

  int width() const { return width_; }
  int height() const { return height_; }
  int lane_count() const { return lanes_; }

  PixelRect lane_rect(int lane) const;
  PixelRect scene_rect(int lane) const;  // the 3D view
  PixelRect hud_rect(int lane) const;    // text panel right of the 3D view
  PixelRect position_chart_rect(int lane) const;
  PixelRect friction_chart_rect(int lane) const;

  // font sizes, px
  int hud_font_px() const { return hud_font_px_; }
  int small_font_px() const { return small_font_px_; }

  const Props& props() const { return props_; }
  const Matrix4& projection_matrix() const { return projection_; }
  const Matrix4& view_matrix() const { return view_; }

  // The camera: where a world point lands in the image when drawn in lane `lane`.
  ImagePoint project(int lane, const Vec3& world) const;
  // Centre of the slider's front face when the slider is at position x.
  Vec3 slider_front_center(double x) const;
  // Middle of the reference pointer (between its tip and base) when the reference is r_p.
  Vec3 pointer_center(double r_p) const;
  // Image column (continuous, px) of the slider's front-face centre at position x.
  double slider_column(int lane, double x) const { return project(lane, slider_front_center(x)).x; }

 private:
  int width_;
  int height_;
  int lanes_;
  int lane_height_;
  int scene_height_;
  int hud_width_;
  int hud_font_px_;
  int small_font_px_;
  Props props_;
  Matrix4 projection_{};
  Matrix4 view_{};
};

}  // namespace sliderlab::render
