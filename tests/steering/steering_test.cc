#include "tauwalk/steering/steering.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "support/obstacles.h"

namespace tauwalk::steering {
namespace {

struct Fixture {
  scene::SceneDesc scene;
  std::vector<ObstacleId> avoid{ObstacleId(0)};
  body::Body body = body::MakeBody(1.75, 1.35).value();
  SteeringConfig config;
};

Fixture PostAt(Vec2 center, double radius = 0.1, double height = 3.0) {
  Fixture f;
  f.scene.obstacles.push_back(test_support::CylinderObstacle("post", center, radius, height));
  return f;
}

double SignedTurnDeg(const Vec2& from, const Vec2& to) {
  return RadToDeg(WrapAngle(DirectionToYaw(to) - DirectionToYaw(from)));
}

TEST(SteeringTest, AClearPathKeepsTheTargetDirection) {
  Fixture f = PostAt({5.0, 3.0});
  const world::World world(f.scene);
  const Vec2 h = ChooseHeading(world, f.avoid, {0, 0}, {1, 0}, {1, 0}, 8.0, f.body, f.config);
  EXPECT_NEAR(h.x(), 1.0, 1e-12);
}

TEST(SteeringTest, PassesOnTheSideOfSmallerDeviation) {
  // Slightly left of the line (left of +X is -Z): passing on the right is the smaller deviation.
  Fixture f = PostAt({4.0, -0.1});
  const world::World world(f.scene);
  const Vec2 h = ChooseHeading(world, f.avoid, {0, 0}, {1, 0}, {1, 0}, 8.0, f.body, f.config);
  EXPECT_LT(SignedTurnDeg({1, 0}, h), 0.0);  // a negative yaw turns right
  Fixture g = PostAt({4.0, 0.1});
  const world::World world_g(g.scene);
  const Vec2 k = ChooseHeading(world_g, g.avoid, {0, 0}, {1, 0}, {1, 0}, 8.0, g.body, g.config);
  EXPECT_GT(SignedTurnDeg({1, 0}, k), 0.0);
}

TEST(SteeringTest, TheChosenPathKeepsTheBodySideClearance) {
  Fixture f = PostAt({4.0, 0.0});
  const world::World world(f.scene);
  f.config.max_turn_per_step_deg = 90.0;  // see the unlimited choice
  const Vec2 h = ChooseHeading(world, f.avoid, {0, 0}, {1, 0}, {1, 0}, 8.0, f.body, f.config);
  const std::optional<world::Interval> strip = world::StripInterval(
      world.obstacle(ObstacleId(0)), {0, 0}, h, f.body.half_width() + f.config.side_clearance_m);
  EXPECT_FALSE(strip && strip->hi > 0.0);
}

TEST(SteeringTest, TurnsAtMostThirtyDegreesPerStep) {
  // Facing 90 degrees left of the target with nothing in the way: back toward it by 30 degrees.
  Fixture f = PostAt({-5.0, 5.0});
  const world::World world(f.scene);
  const Vec2 facing = YawToDirection(DegToRad(90.0));
  const Vec2 h = ChooseHeading(world, f.avoid, {0, 0}, facing, {1, 0}, 8.0, f.body, f.config);
  EXPECT_NEAR(SignedTurnDeg(facing, h), -30.0, 1e-9);
}

TEST(SteeringTest, NeverTurnsAcrossWhatItAvoids) {
  // The way round lies beyond a turn that would sweep the body into the post: the walker keeps to
  // the clear headings it can reach, or reports none.
  Fixture f = PostAt({1.2, 0.0}, 0.5);
  const world::World world(f.scene);
  bool clear = true;
  const Vec2 h =
      ChooseHeading(world, f.avoid, {0, 0}, {1, 0}, {1, 0}, 8.0, f.body, f.config, &clear);
  if (clear) {
    EXPECT_TRUE(PathIsClear(world, f.avoid, {0, 0}, h, 8.0, f.body, f.config));
  } else {
    EXPECT_EQ(h, Vec2(1, 0));
  }
}

TEST(SteeringTest, LowObstaclesNeedOnlyTheFeetClear) {
  const Fixture f = PostAt({4.0, 0.0}, 0.05, 0.1);
  const world::World world(f.scene);
  const double clearance = RequiredClearance(world.obstacle(ObstacleId(0)), f.body, f.config);
  EXPECT_LT(clearance, f.body.half_width());
}

TEST(SteeringTest, ReportsWhenNoDirectionIsClear) {
  // A wall across the whole field.
  Fixture f;
  f.scene.obstacles.push_back(test_support::BoxObstacle("wall", {1.0, 0.0}, {0.2, 60.0}, 3.0));
  f.config.max_deviation_deg = 80.0;  // turning back is not considered
  const world::World world(f.scene);
  bool clear = true;
  ChooseHeading(world, f.avoid, {0, 0}, {1, 0}, {1, 0}, 8.0, f.body, f.config, &clear);
  EXPECT_FALSE(clear);
}

}  // namespace
}  // namespace tauwalk::steering
