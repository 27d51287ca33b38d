#include "tauwalk/scene/scene_desc.h"

#include <gtest/gtest.h>

namespace tauwalk::scene {
namespace {

ObstacleDesc Box(double sx, double sz) {
  ObstacleDesc box;
  box.shape = Shape::kBox;
  box.size = {sx, sz};
  return box;
}

ObstacleDesc Cylinder(double radius) {
  ObstacleDesc cylinder;
  cylinder.shape = Shape::kCylinder;
  cylinder.radius = radius;
  return cylinder;
}

TEST(IsPlanned, PlansBoxesAtLeastOneMetreBothWays) {
  EXPECT_TRUE(IsPlanned(Box(14, 4)));  // a building
  EXPECT_TRUE(IsPlanned(Box(1, 1)));   // the limit is included
  EXPECT_FALSE(IsPlanned(Box(0.99, 5)));
  EXPECT_FALSE(IsPlanned(Box(3, 0.06)));  // a long low rail is still met reactively
}

TEST(IsPlanned, PlansCylindersAtLeastOneMetreAcross) {
  EXPECT_TRUE(IsPlanned(Cylinder(0.5)));
  EXPECT_FALSE(IsPlanned(Cylinder(0.49)));
  EXPECT_FALSE(IsPlanned(Cylinder(0.08)));  // a lamp post
}

TEST(IsPlanned, PrefersTheExplicitFlag) {
  ObstacleDesc building = Box(14, 4);
  building.planned = false;
  EXPECT_FALSE(IsPlanned(building));
  ObstacleDesc post = Cylinder(0.08);
  post.planned = true;
  EXPECT_TRUE(IsPlanned(post));
}

TEST(IsPlanned, IgnoresTheOtherShapesFields) {
  ObstacleDesc cylinder = Cylinder(0.1);
  cylinder.size = {5, 5};
  EXPECT_FALSE(IsPlanned(cylinder));
  ObstacleDesc box = Box(0.2, 0.2);
  box.radius = 3;
  EXPECT_FALSE(IsPlanned(box));
}

}  // namespace
}  // namespace tauwalk::scene
