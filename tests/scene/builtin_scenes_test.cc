#include "tauwalk/scene/builtin_scenes.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "scene/scene_test_util.h"
#include "tauwalk/scene/scene_loader.h"

namespace tauwalk::scene {
namespace {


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
  EXPECT_EQ(walker.goal, Vec2(50, 0));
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

}  // namespace
}  // namespace tauwalk::scene
