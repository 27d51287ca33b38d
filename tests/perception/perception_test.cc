#include "tauwalk/perception/perception.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/obstacles.h"

namespace tauwalk::perception {
namespace {

// The invariants must equal the geometric quantities within 1 % (the acceptance figure).
constexpr double kRelativeTolerance = 0.01;
constexpr double kDt = 1.0 / 60.0;
constexpr double kEyeHeight = 1.638;  // 0.936 x 1.75 m

world::Obstacle Box(Vec2 center, Vec2 size, double height, double yaw_deg = 0.0) {
  return world::MakeObstacle(test_support::BoxObstacle("box", center, size, height, yaw_deg),
                             ObstacleId(0));
}

world::Obstacle Cylinder(Vec2 center, double radius, double height) {
  return world::MakeObstacle(test_support::CylinderObstacle("cylinder", center, radius, height),
                             ObstacleId(0));
}

Eye EyeAt(Vec2 position, Vec2 heading = {1.0, 0.0}) {
  Eye e;
  e.position = position;
  e.height = kEyeHeight;
  e.heading = heading.normalized();
  return e;
}

// Two eye poses one update apart, walking along +X at `speed`, now at the origin.
struct Approach {
  Eye before;
  Eye now;
};
Approach WalkingAlongX(double speed) { return {EyeAt({-speed * kDt, 0.0}), EyeAt({0.0, 0.0})}; }

TEST(TauTest, EqualsDistanceOverSpeedForSpeedsAndDistancesPeopleMeet) {
  const PerceptionConfig config;
  for (const double speed : {0.5, 0.8, 1.0, 1.35, 1.7, 2.0}) {
    for (const double distance : {1.0, 1.5, 3.0, 5.0, 10.0, 15.0, 19.9}) {
      // A rail whose near edge is `distance` ahead of the eye.
      const world::Obstacle rail = Box({distance + 0.03, 0.0}, {0.06, 2.0}, 0.3);
      const Approach a = WalkingAlongX(speed);
      const std::optional<Percept> p = PerceiveObstacle(rail, a.before, a.now, kDt, 0.1, config);
      ASSERT_TRUE(p.has_value()) << "speed " << speed << " distance " << distance;
      ASSERT_TRUE(p->tau_s.has_value());
      const double expected = distance / speed;
      EXPECT_NEAR(*p->tau_s, expected, kRelativeTolerance * expected)
          << "speed " << speed << " distance " << distance;
      EXPECT_TRUE(p->in_path);
    }
  }
}

TEST(TauTest, FromImagesIsExactForAConstantApproach) {
  // h' = h / z; two samples dt apart while z falls at v.
  const double h = 1.2, z = 4.0, v = 1.3;
  const double before = h / (z + v * kDt);
  const double now = h / z;
  const std::optional<double> tau = TauFromImages(before, now, kDt);
  ASSERT_TRUE(tau.has_value());
  EXPECT_NEAR(*tau, z / v, 1e-9);
}

TEST(TauTest, FarEdgeGivesDepthInSteps) {
  const PerceptionConfig config;
  const double speed = 1.35, step_time = 0.538;
  const world::Obstacle planter = Box({3.15, 0.0}, {0.3, 1.8}, 0.15);  // 3.0 .. 3.3 m ahead
  const Approach a = WalkingAlongX(speed);
  const std::optional<Percept> p = PerceiveObstacle(planter, a.before, a.now, kDt, 0.1, config);
  ASSERT_TRUE(p && p->tau_far_s);
  EXPECT_NEAR(*p->tau_far_s, 3.3 / speed, kRelativeTolerance * 3.3 / speed);
  EXPECT_NEAR(*p->depth_in_steps(step_time), 0.3 / speed / step_time, 0.01);
  EXPECT_NEAR(*p->distance_in_steps(step_time), 3.0 / speed / step_time, 0.05);
}

TEST(TauTest, IsNoContactWhenNotApproaching) {
  const PerceptionConfig config;
  const world::Obstacle post = Cylinder({5.0, 0.0}, 0.08, 3.5);
  // Standing still.
  {
    const Eye still = EyeAt({0.0, 0.0});
    const std::optional<Percept> p = PerceiveObstacle(post, still, still, kDt, 0.5, config);
    ASSERT_TRUE(p.has_value());
    EXPECT_FALSE(p->tau_s.has_value());
  }
  // Walking away (facing it, moving backwards).
  {
    const Eye before = EyeAt({0.0, 0.0});
    const Eye now = EyeAt({-1.3 * kDt, 0.0});
    const std::optional<Percept> p = PerceiveObstacle(post, before, now, kDt, 0.5, config);
    ASSERT_TRUE(p.has_value());
    EXPECT_FALSE(p->tau_s.has_value());
  }
  // Walking parallel to a wall beside the path, which is not in the way: its nearest point is
  // abeam, so nothing is approached ahead.
  {
    const world::Obstacle wall = Box({0.0, 3.0}, {40.0, 0.2}, 3.0);
    const Approach a = WalkingAlongX(1.3);
    const std::optional<Percept> p = PerceiveObstacle(wall, a.before, a.now, kDt, 0.5, config);
    if (p.has_value()) {
      EXPECT_FALSE(p->in_path);
      EXPECT_FALSE(p->tau_s.has_value());
    }
  }
}

TEST(TauTest, ObliqueApproachGivesTheTauOfThePointHeadedFor) {
  const PerceptionConfig config;
  // A long rail at 30 degrees across the path; the actor heads along a direction 20 degrees off
  // +X. The tau is that of the point where its walking line meets the rail.
  const world::Obstacle rail = Box({6.0, 0.5}, {0.05, 8.0}, 0.3, 30.0);
  const double speed = 1.4;
  const Vec2 heading = RotateByYaw({1.0, 0.0}, DegToRad(20.0));
  const Eye now = EyeAt({0.0, 0.0}, heading);
  const Eye before = EyeAt(-speed * kDt * heading, heading);
  const std::optional<Percept> p = PerceiveObstacle(rail, before, now, kDt, 0.0, config);
  ASSERT_TRUE(p && p->tau_s);
  const std::optional<world::Interval> chord = world::LineChord(rail, now.position, heading);
  ASSERT_TRUE(chord.has_value());
  const double expected = chord->lo / speed;
  EXPECT_NEAR(*p->tau_s, expected, kRelativeTolerance * expected);
}

TEST(HeightOverEyeTest, EqualsTheTrueRatio) {
  const PerceptionConfig config;
  const Approach a = WalkingAlongX(1.35);
  for (const double height : {0.03, 0.12, 0.3, 0.5, 1.1, 1.5, 1.62, 2.5, 8.0}) {
    for (const double distance : {1.0, 4.0, 12.0}) {
      const world::Obstacle o = Cylinder({distance + 0.2, 0.0}, 0.2, height);
      const std::optional<Percept> p = PerceiveObstacle(o, a.before, a.now, kDt, 0.3, config);
      ASSERT_TRUE(p.has_value());
      const double expected = height / kEyeHeight;
      EXPECT_NEAR(p->height_over_eye, expected, kRelativeTolerance * expected)
          << "height " << height << " distance " << distance;
    }
  }
}

TEST(FieldOfViewTest, ObstaclesBehindOrOutsideTheFieldAreNotSeen) {
  PerceptionConfig config;
  config.field_of_view_deg = 120.0;
  config.range_m = 10.0;
  const Approach a = WalkingAlongX(1.3);
  // 70 degrees off the heading: outside a 120 degree field.
  const world::Obstacle side =
      Cylinder({std::cos(DegToRad(70.0)) * 4.0, std::sin(DegToRad(70.0)) * 4.0}, 0.1, 1.0);
  EXPECT_FALSE(PerceiveObstacle(side, a.before, a.now, kDt, 0.3, config).has_value());
  config.field_of_view_deg = 160.0;
  EXPECT_TRUE(PerceiveObstacle(side, a.before, a.now, kDt, 0.3, config).has_value());
  // Behind.
  const world::Obstacle behind = Cylinder({-3.0, 0.0}, 0.1, 1.0);
  EXPECT_FALSE(PerceiveObstacle(behind, a.before, a.now, kDt, 0.3, config).has_value());
  // Beyond the range.
  const world::Obstacle far = Cylinder({10.5, 0.0}, 0.1, 1.0);
  EXPECT_FALSE(PerceiveObstacle(far, a.before, a.now, kDt, 0.3, config).has_value());
}

TEST(LateralTest, OffsetsAreScaledByEyeHeight) {
  const PerceptionConfig config;
  const Approach a = WalkingAlongX(1.3);
  // Left of +X is -Z: a post at z = -0.5 is 0.5 m to the left.
  const world::Obstacle post = Cylinder({4.0, -0.5}, 0.1, 2.0);
  const std::optional<Percept> p = PerceiveObstacle(post, a.before, a.now, kDt, 0.1, config);
  ASSERT_TRUE(p.has_value());
  EXPECT_FALSE(p->in_path);
  EXPECT_NEAR(p->lateral_min_over_eye, 0.4 / kEyeHeight, 1e-9);
  EXPECT_NEAR(p->lateral_max_over_eye, 0.6 / kEyeHeight, 1e-9);
}

}  // namespace
}  // namespace tauwalk::perception
