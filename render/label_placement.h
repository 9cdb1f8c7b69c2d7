// Where a label goes when it must not cover anything already in the frame: the free spot
// nearest the one it prefers. Pure geometry in image px, no GL and no fonts.
//
//   candidates: the preferred spot, and spots just beside, above and below each obstacle
//   (so a label slides past what is in the way), clamped into the bounds
//   choice: the free candidate nearest the preferred spot (a step up or down costs twice a
//   step sideways, so labels stay on their arrow's row where they can)
#pragma once

#include <optional>
#include <vector>

namespace sliderlab::render {

struct TextBox {
  double x0 = 0;  // left, px
  double y0 = 0;  // top, px
  double x1 = 0;  // right
  double y1 = 0;  // bottom
  // open intervals: boxes that only touch do not intersect
  bool intersects(const TextBox& o) const {
    return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1;
  }
};

// The top-left corner for a width × height box nearest `preferred` (its top-left corner)
// that lies inside bounds and keeps `gap` px from every obstacle; nullopt if none does.
std::optional<TextBox> place_box(double width, double height, double preferred_x,
                                 double preferred_y, const TextBox& bounds,
                                 const std::vector<TextBox>& obstacles, double gap);

}  // namespace sliderlab::render
