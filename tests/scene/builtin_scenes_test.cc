#include "tauwalk/scene/builtin_scenes.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "scene/scene_test_util.h"
#include "tauwalk/scene/scene_loader.h"

namespace tauwalk::scene {
namespace {

const ObstacleDesc* Find(const SceneDesc& scene, const std::string& id) {
  for (const ObstacleDesc& obstacle : scene.obstacles) {
    if (obstacle.id == id) return &obstacle;
  }
  return nullptr;
}

TEST(StreetScene, Validates) {
  const Status status = ValidateScene(StreetScene(), "street");
  EXPECT_TRUE(status.ok()) << testing::Describe(status.errors());
}

TEST(StreetScene, HasOneWalkerAlongTheStreet) {
  const SceneDesc street = StreetScene();
  EXPECT_EQ(street.name, "street");
  ASSERT_EQ(street.actors.size(), 1u);
  const ActorDesc& walker = street.actors[0];
  EXPECT_EQ(walker.id, "walker");
  EXPECT_EQ(walker.start, Vec2(0, 0));
  EXPECT_EQ(walker.goal, Vec2(46, 0));
  EXPECT_EQ(walker.height, 1.75);
  EXPECT_EQ(walker.speed, 1.35);
}

TEST(StreetScene, PlansTheBuildingsAndMeetsTheFurniture) {
  const SceneDesc street = StreetScene();
  ASSERT_EQ(street.obstacles.size(), 15u);
  const std::set<std::string> buildings = {"shop_north_1", "shop_north_2", "shop_north_3",
                                           "bank_south",   "cafe_south",   "flats_south"};
  for (const ObstacleDesc& obstacle : street.obstacles) {
    EXPECT_FALSE(obstacle.planned.has_value()) << obstacle.id;  // left to the default rule
    EXPECT_EQ(IsPlanned(obstacle), buildings.contains(obstacle.id)) << obstacle.id;
  }
}

TEST(StreetScene, HasTheLayoutOfTheBrief) {
  const SceneDesc street = StreetScene();
  const ObstacleDesc* hose = Find(street, "hose");
  ASSERT_NE(hose, nullptr);
  EXPECT_EQ(hose->shape, Shape::kBox);
  EXPECT_EQ(hose->center, Vec2(34, 0));
  EXPECT_EQ(hose->size, Vec2(0.03, 3.0));
  EXPECT_EQ(hose->height, 0.03);
  EXPECT_EQ(hose->yaw_deg, 15.0);
  const ObstacleDesc* letter_box = Find(street, "letter_box");
  ASSERT_NE(letter_box, nullptr);
  EXPECT_EQ(letter_box->shape, Shape::kCylinder);
  EXPECT_EQ(letter_box->center, Vec2(15, 0.2));
  EXPECT_EQ(letter_box->radius, 0.27);
  EXPECT_EQ(letter_box->height, 1.5);
  const ObstacleDesc* can = Find(street, "drinks_can");
  ASSERT_NE(can, nullptr);
  EXPECT_EQ(can->center, Vec2(10, 0.02));
  EXPECT_EQ(can->radius, 0.033);
  EXPECT_EQ(can->height, 0.12);
  const ObstacleDesc* flats = Find(street, "flats_south");
  ASSERT_NE(flats, nullptr);
  EXPECT_EQ(flats->center, Vec2(45, -6.5));
  EXPECT_EQ(flats->size, Vec2(10, 5));
  EXPECT_EQ(flats->height, 15.0);
}

}  // namespace
}  // namespace tauwalk::scene
