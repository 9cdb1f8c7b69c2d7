// Where things go in a frame, without drawing: the camera maps the rail's travel monotonically
// across most of the 3D view, and lanes share the camera, shifted down by a lane height.
#include "render/scene_layout.h"

#include <gtest/gtest.h>

namespace sliderlab::render {
namespace {

TEST(SceneLayout, ProjectionIsMonotoneAndLanesAreStacked) {
  const SceneLayout layout(1280, 720, 3, 0, 1);
  EXPECT_LT(layout.slider_column(0, 0.2), layout.slider_column(0, 0.8));
  const double left = layout.slider_column(0, 0);
  const double right = layout.slider_column(0, 1);
  EXPECT_GT(left, 0);
  EXPECT_LT(right, layout.scene_rect(0).width);
  EXPECT_GT(right - left, 0.6 * layout.scene_rect(0).width) << "the travel fills the view";
  // lanes share the camera, shifted down by a lane height
  const ImagePoint top = layout.project(0, layout.slider_front_center(0.5));
  const ImagePoint bottom = layout.project(2, layout.slider_front_center(0.5));
  EXPECT_DOUBLE_EQ(bottom.x, top.x);
  EXPECT_DOUBLE_EQ(bottom.y - top.y, 2 * layout.lane_rect(1).y);
}

}  // namespace
}  // namespace sliderlab::render
