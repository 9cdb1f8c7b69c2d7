// Placing a label clear of what is already drawn: the preferred spot when it is free, else
// the nearest free spot (sideways before up or down), always inside the bounds and `gap`
// px from every obstacle, and no spot at all when none is free.
#include "render/label_placement.h"

#include <gtest/gtest.h>

namespace sliderlab::render {
namespace {

const TextBox kBounds{0, 0, 200, 100};

TEST(LabelPlacement, FreePreferredSpotIsKept) {
  const auto spot = place_box(40, 10, 50, 20, kBounds, {{0, 60, 30, 70}}, 1);
  ASSERT_TRUE(spot);
  EXPECT_EQ(spot->x0, 50);
  EXPECT_EQ(spot->y0, 20);
  EXPECT_EQ(spot->x1, 90);
  EXPECT_EQ(spot->y1, 30);
}

TEST(LabelPlacement, BlockedSpotSlidesSidewaysPastTheObstacle) {
  // an obstacle over [60, 80] x [15, 35]: right of it (x 81, 31 px away) is nearer than
  // left of it (x 19, 31 px) or below it (y 36, 16 px down, which costs 32)
  const auto spot = place_box(40, 10, 50, 20, kBounds, {{60, 15, 80, 35}}, 1);
  ASSERT_TRUE(spot);
  EXPECT_EQ(spot->y0, 20);
  EXPECT_TRUE(spot->x0 == 81 || spot->x0 == 19) << spot->x0;
  EXPECT_FALSE(spot->intersects({59, 14, 81, 36}));
}

TEST(LabelPlacement, StaysInsideTheBounds) {
  const auto spot = place_box(40, 10, 190, -5, kBounds, {}, 1);
  ASSERT_TRUE(spot);
  EXPECT_EQ(spot->x1, 200);
  EXPECT_EQ(spot->y0, 0);
}

TEST(LabelPlacement, NoFreeSpotIsNone) {
  EXPECT_FALSE(place_box(40, 10, 50, 20, kBounds, {{-10, -10, 210, 110}}, 1));
  EXPECT_FALSE(place_box(240, 10, 0, 0, kBounds, {}, 1)) << "wider than the bounds";
}

}  // namespace
}  // namespace sliderlab::render
