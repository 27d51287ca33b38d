#include "tauwalk/scene/builtin_scenes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "scene/scene_test_util.h"
#include "tauwalk/scene/scene_loader.h"

namespace tauwalk::scene {
namespace {


TEST(StreetScene, Validates) {
  const Status status = ValidateScene(StreetScene(), "street");
  EXPECT_TRUE(status.ok()) << test_support::Describe(status.errors());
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

TEST(CrowdGridScene, IsValidAndHoldsWhatItWasAskedFor) {
  CrowdGridSpec spec;
  spec.actors = 500;
  spec.boxes = 200;
  spec.low_obstacles = 40;
  const SceneDesc scene = CrowdGridScene(spec);
  EXPECT_EQ(scene.name, "grid-500-200-40-s1");
  const Status status = ValidateScene(scene, scene.name);
  EXPECT_TRUE(status.ok()) << test_support::Describe(status.errors());
  EXPECT_EQ(scene.actors.size(), 500u);
  EXPECT_EQ(scene.obstacles.size(), 240u);
  int boxes = 0;
  for (const ObstacleDesc& o : scene.obstacles) {
    EXPECT_LE(std::abs(o.center.x()), 0.5 * spec.size_m);
    EXPECT_LE(std::abs(o.center.y()), 0.5 * spec.size_m);
    if (o.id.rfind("box_", 0) == 0) {
      ++boxes;
      EXPECT_EQ(o.size, Vec2(1.0, 1.0));
      EXPECT_EQ(o.height, 2.0);
      EXPECT_TRUE(IsPlanned(o));  // Routed around, as DetourCrowd's agents route round them.
    } else {
      EXPECT_GE(o.height, 0.08);
      EXPECT_LE(o.height, 0.2);
      EXPECT_FALSE(IsPlanned(o));  // Met on the way, and stepped over.
    }
  }
  EXPECT_EQ(boxes, 200);
  for (const ActorDesc& a : scene.actors) {
    EXPECT_NEAR((a.goal - a.start).norm(), spec.trip_m, 1e-9) << a.id;
    EXPECT_LE(std::abs(a.goal.x()), 0.5 * spec.size_m);
    EXPECT_LE(std::abs(a.goal.y()), 0.5 * spec.size_m);
    EXPECT_EQ(a.speed, spec.speed);
  }
}

TEST(CrowdGridScene, StartsKeepTheirDistanceFromEachOtherAndTheBoxes) {
  CrowdGridSpec spec;
  spec.actors = 800;
  spec.boxes = 400;
  spec.size_m = 80.0;
  spec.trip_m = 40.0;
  const SceneDesc scene = CrowdGridScene(spec);
  ASSERT_GT(scene.actors.size(), 700u);
  for (std::size_t i = 0; i < scene.actors.size(); ++i) {
    for (std::size_t j = i + 1; j < scene.actors.size(); ++j) {
      ASSERT_GE((scene.actors[i].start - scene.actors[j].start).norm(), 1.0) << i << " " << j;
    }
    for (const ObstacleDesc& o : scene.obstacles) {
      // 1 m from the box's corner circle.
      ASSERT_GE((scene.actors[i].start - o.center).norm(), 1.0 + 0.70710678) << i << " " << o.id;
    }
  }
}

TEST(CrowdGridScene, TheSameSpecGivesTheSameSceneAndTheSeedAnother) {
  CrowdGridSpec spec;
  spec.actors = 100;
  spec.boxes = 50;
  const SceneDesc a = CrowdGridScene(spec);
  const SceneDesc b = CrowdGridScene(spec);
  ASSERT_EQ(a.actors.size(), b.actors.size());
  for (std::size_t i = 0; i < a.actors.size(); ++i) {
    EXPECT_EQ(a.actors[i].start, b.actors[i].start);
    EXPECT_EQ(a.actors[i].goal, b.actors[i].goal);
  }
  // Pinned: the generator is tauwalk's own, so these are the same on every machine and library.
  EXPECT_EQ(a.actors[0].start, Vec2(46.753707393523229, 17.593782409768522));
  spec.seed = 2;
  const SceneDesc c = CrowdGridScene(spec);
  EXPECT_NE(a.actors[0].start, c.actors[0].start);
  EXPECT_EQ(c.name, "grid-100-50-s2");
}

TEST(ParseCrowdGridName, ReadsTheNamesCrowdGridSceneGives) {
  CrowdGridSpec spec;
  spec.actors = 300;
  spec.boxes = 20;
  spec.low_obstacles = 7;
  spec.seed = 4;
  const std::optional<CrowdGridSpec> read = ParseCrowdGridName(CrowdGridScene(spec).name);
  ASSERT_TRUE(read.has_value());
  EXPECT_EQ(read->actors, 300);
  EXPECT_EQ(read->boxes, 20);
  EXPECT_EQ(read->low_obstacles, 7);
  EXPECT_EQ(read->seed, 4u);
  const std::optional<CrowdGridSpec> short_name = ParseCrowdGridName("grid-1000-100");
  ASSERT_TRUE(short_name.has_value());
  EXPECT_EQ(short_name->low_obstacles, 0);
  EXPECT_EQ(short_name->seed, 1u);
  for (const char* bad : {"grid-1000", "grid-ten-5", "grid-10-5-", "grid-10-5-s", "grid-10-5-2-3",
                          "grid--1-5", "grid-2000000-0", "street", "grid-10-5-sx"}) {
    EXPECT_FALSE(ParseCrowdGridName(bad).has_value()) << bad;
  }
}

TEST(ParseCrowdGridName, ReadsASideAndHalvesTheTripsOfASmallerSquare) {
  const std::optional<CrowdGridSpec> small = ParseCrowdGridName("grid-10000-0-w100");
  ASSERT_TRUE(small.has_value());
  EXPECT_EQ(small->actors, 10000);
  EXPECT_EQ(small->boxes, 0);
  EXPECT_EQ(small->size_m, 100.0);
  EXPECT_EQ(small->trip_m, 50.0);
  EXPECT_EQ(small->seed, 1u);
  // A larger square keeps the default trips.
  const std::optional<CrowdGridSpec> large = ParseCrowdGridName("grid-10000-0-w400");
  ASSERT_TRUE(large.has_value());
  EXPECT_EQ(large->size_m, 400.0);
  EXPECT_EQ(large->trip_m, CrowdGridSpec().trip_m);
  // Every part at once, a decimal side.
  const std::optional<CrowdGridSpec> all = ParseCrowdGridName("grid-300-20-7-w141.4-s4");
  ASSERT_TRUE(all.has_value());
  EXPECT_EQ(all->low_obstacles, 7);
  EXPECT_EQ(all->size_m, 141.4);
  EXPECT_EQ(all->trip_m, 70.7);
  EXPECT_EQ(all->seed, 4u);
  for (const char* bad : {"grid-10-5-w", "grid-10-5-w9", "grid-10-5-w1000.5", "grid-10-5-winf",
                          "grid-10-5-wnan", "grid-10-5-w1e2", "grid-10-5-w0x40", "grid-10-5-w-50",
                          "grid-10-5-w50-w60", "grid-10-5-s2-w50", "grid-10-5-w50-3",
                          "grid-10-5-w50.5.5", "grid-10-5-w50-"}) {
    EXPECT_FALSE(ParseCrowdGridName(bad).has_value()) << bad;
  }
}

TEST(CrowdGridScene, NamesItsSideAndReadsBackTheSameScene) {
  CrowdGridSpec spec;
  spec.actors = 200;
  spec.boxes = 30;
  spec.size_m = 60.5;
  spec.trip_m = 30.25;
  const SceneDesc scene = CrowdGridScene(spec);
  EXPECT_EQ(scene.name, "grid-200-30-w60.5-s1");
  const std::optional<CrowdGridSpec> read = ParseCrowdGridName(scene.name);
  ASSERT_TRUE(read.has_value());
  const SceneDesc again = CrowdGridScene(*read);
  EXPECT_EQ(again.name, scene.name);
  ASSERT_EQ(again.actors.size(), scene.actors.size());
  for (std::size_t i = 0; i < scene.actors.size(); ++i) {
    EXPECT_EQ(again.actors[i].start, scene.actors[i].start) << i;
    EXPECT_EQ(again.actors[i].goal, scene.actors[i].goal) << i;
  }
  ASSERT_EQ(again.obstacles.size(), scene.obstacles.size());
  for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
    EXPECT_EQ(again.obstacles[i].center, scene.obstacles[i].center) << i;
  }
  // The default square is not named.
  EXPECT_EQ(CrowdGridScene(*ParseCrowdGridName("grid-20-0-w200")).name, "grid-20-0-s1");
}

TEST(CrowdGridScene, ASmallerSquareHoldsTheCrowdCloserWithShorterTrips) {
  const SceneDesc scene = CrowdGridScene(*ParseCrowdGridName("grid-400-10-w40"));
  const Status status = ValidateScene(scene, scene.name);
  EXPECT_TRUE(status.ok()) << test_support::Describe(status.errors());
  EXPECT_EQ(scene.actors.size(), 400u);
  for (const ActorDesc& a : scene.actors) {
    EXPECT_NEAR((a.goal - a.start).norm(), 20.0, 1e-9) << a.id;
    for (const Vec2& p : {a.start, a.goal}) {
      EXPECT_LE(std::abs(p.x()), 20.0) << a.id;
      EXPECT_LE(std::abs(p.y()), 20.0) << a.id;
    }
  }
  for (const ObstacleDesc& o : scene.obstacles) {
    EXPECT_LE(std::abs(o.center.x()), 20.0) << o.id;
    EXPECT_LE(std::abs(o.center.y()), 20.0) << o.id;
  }
  // Starts 1 m apart fill a square only so far: more than it holds are left out.
  EXPECT_LT(CrowdGridScene(*ParseCrowdGridName("grid-2000-0-w30")).actors.size(), 1000u);
}

}  // namespace
}  // namespace tauwalk::scene
