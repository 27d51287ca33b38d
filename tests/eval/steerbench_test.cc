// SteerBench-comparable scores on records built by hand: every expected value is worked out on
// paper from the definitions in steerbench.h.
#include "tauwalk/eval/steerbench.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "eval/eval_test_util.h"

namespace tauwalk::eval {
namespace {

using test_support::BoxObstacle;
using test_support::CylinderObstacle;
using test_support::Key;
using test_support::MakeActor;
using test_support::MakeRun;
using test_support::MakeWorld;

// Figures summed from positions sampled every 0.05 s: only rounding separates them from the paper.
constexpr double kTol = 1e-9;
// Acceleration divides velocity differences (rounding of ~1e-15 m/s) by 0.05 s, frame after frame.
constexpr double kAccelerationTol = 1e-9;
constexpr double kRadius = test_support::kAdultHalfWidthM;
// Its leg length, 0.53 x 1.75 m, and the step-over limit 0.4 L = 0.371 m.
constexpr double kLegLength = 0.9275;
constexpr double kStepOverLimitM = 0.4 * kLegLength;
// Heading +Z (DirectionToYaw([0, 1])). [rad]
constexpr double kYawPlusZ = -kPi / 2.0;

// Along +X from `from` at `speed` for `duration`, starting at `t0`, goal at the end of the walk.
record::ActorRecord StraightWalk(const char* name, Vec2 from, double speed, double duration,
                              double t0 = 0.0, double yaw = 0.0) {
  record::ActorRecord a = MakeActor(name, from, from);
  const Vec2 to = from + speed * duration * YawToDirection(yaw);
  a.root = {Key(t0, from, speed, yaw), Key(t0 + duration, to, 0.0, yaw)};
  a.goal = to;
  a.start_time_s = t0;
  a.time_s = t0 + duration;
  a.reached_goal = true;
  a.end_reason = record::EndReason::kReachedGoal;
  return a;
}

double Effort(double speed, double duration) {
  return (kEffortStandingJPerKgS + kEffortWalkingJSPerKgM2 * speed * speed) * duration;
}

TEST(SteerBench, ConstantSpeedWalkEffortIsMetabolicRateTimesTime) {
  // 1.2 m/s for 10 s: (2.23 + 1.26 x 1.44) x 10 = 40.444 J/kg.
  const world::World world = MakeWorld({});
  const SteerBenchScores s = ScoreSteerBench(world, MakeRun({StraightWalk("w", {0, 0}, 1.2, 10)}));
  ASSERT_EQ(s.actors.size(), 1u);
  const SteerBenchActorScore& a = s.actors[0];
  EXPECT_NEAR(a.effort_j_per_kg, Effort(1.2, 10.0), kTol);
  EXPECT_NEAR(a.effort_j_per_kg, 40.444, kTol);
  // 200 frames of 0.5 x 1.44 each.
  EXPECT_NEAR(a.kinetic_energy_sum, 144.0, kTol);
  EXPECT_NEAR(a.acceleration_sum, 0.0, kAccelerationTol);
  EXPECT_NEAR(a.total_acceleration_mps, 0.0, kAccelerationTol);
  EXPECT_NEAR(a.speed_change_mps, 0.0, kAccelerationTol);
  EXPECT_NEAR(a.degrees_turned_deg, 0.0, kTol);
  EXPECT_EQ(a.collisions(), 0);
  EXPECT_NEAR(a.composite02, 10.0 + 144.0, 1e-6);
}

TEST(SteerBench, DistanceAndTimeOfWalkNotAWholeNumberOfFrames) {
  // 1.5 m/s for 3.33 s from t = 2: 66 whole frames and a last one of 0.03 s.
  const world::World world = MakeWorld({});
  const SteerBenchActorScore a =
      ScoreSteerBench(world, MakeRun({StraightWalk("w", {1, 2}, 1.5, 3.33, 2.0)})).actors[0];
  EXPECT_NEAR(a.time_s, 3.33, kTol);
  EXPECT_NEAR(a.distance_m, 1.5 * 3.33, kTol);
  EXPECT_NEAR(a.effort_j_per_kg, Effort(1.5, 3.33), kTol);
  // The short last frame counts for 0.6 of a frame: 0.5 x 2.25 x 66.6.
  EXPECT_NEAR(a.kinetic_energy_sum, 0.5 * 2.25 * 66.6, kTol);
  EXPECT_NEAR(a.acceleration_sum, 0.0, kAccelerationTol);
}

TEST(SteerBench, VanishingLastFrameAddsNoAcceleration) {
  // 2 s and 0.1 us: the last frame is 1e-7 s long. Its velocity, a difference of positions 1e-7 s
  // apart, is still the walking one, and it weighs 2e-6 of a frame.
  const world::World world = MakeWorld({});
  const SteerBenchActorScore a =
      ScoreSteerBench(world, MakeRun({StraightWalk("w", {0, 0}, 1.35, 2.0000001)})).actors[0];
  EXPECT_NEAR(a.time_s, 2.0000001, kTol);
  EXPECT_NEAR(a.acceleration_sum, 0.0, 1e-6);
  EXPECT_NEAR(a.kinetic_energy_sum, 0.5 * 1.35 * 1.35 * 40.000002, 1e-9);
}

TEST(SteerBench, QuarterCircleTurnsNinetyDegreesAlongChords) {
  // 1 m/s for 2 s while the heading turns 90 deg: an arc of radius 4 / pi, sampled as 40 chords of
  // pi / 80 each.
  const world::World world = MakeWorld({});
  record::ActorRecord a = MakeActor("w", {0, 0}, {0, 0});
  const double radius = 2.0 / (kPi / 2.0);
  a.root = {Key(0.0, {0, 0}, 1.0, 0.0), Key(2.0, {radius, -radius}, 0.0, kPi / 2.0)};
  a.goal = {radius, -radius};
  a.time_s = 2.0;
  const SteerBenchActorScore s = ScoreSteerBench(world, MakeRun({a})).actors[0];
  const double step = kPi / 80.0;
  const double chord = 2.0 * radius * std::sin(step / 2.0);
  EXPECT_NEAR(s.degrees_turned_deg, 90.0, kTol);
  EXPECT_NEAR(s.distance_m, 40.0 * chord, kTol);
  // Each chord's velocity turns by pi / 80 from the last: |dv| = 2 |v| sin(pi / 160), 39 times.
  const double dv = 2.0 * (chord / 0.05) * std::sin(step / 2.0);
  EXPECT_NEAR(s.total_acceleration_mps, 39.0 * dv, kAccelerationTol);
  EXPECT_NEAR(s.acceleration_sum, 20.0 * 39.0 * dv, kAccelerationTol);
  EXPECT_NEAR(s.speed_change_mps, 0.0, kAccelerationTol);
  // The straight line to the goal is the quarter circle's chord, 4 sqrt(2) / pi.
  EXPECT_EQ(s.reference, ReferencePath::kStraightLine);
  EXPECT_NEAR(s.reference_length_m, radius * std::sqrt(2.0), kTol);
  EXPECT_NEAR(s.length_ratio, 40.0 * chord / (radius * std::sqrt(2.0)), kTol);
}

TEST(SteerBench, WalkThroughTallBoxIsOneCollision) {
  // Box x in [4.5, 5.5], 1 m tall (more than 0.4 L). The disc is more than 1 mm into it once the
  // root passes x = 4.5 - 0.225625: first at the sample x = 4.3, t = 4.3; deepest (a full radius)
  // inside.
  const world::World world = MakeWorld({BoxObstacle("box", {5, 0}, {1, 1}, 1.0)});
  const SteerBenchActorScore a =
      ScoreSteerBench(world, MakeRun({StraightWalk("w", {0, 0}, 1.0, 10)})).actors[0];
  EXPECT_EQ(a.collisions(), 1);
  EXPECT_EQ(a.obstacle_collisions, 1);
  EXPECT_EQ(a.actor_collisions, 0);
  ASSERT_EQ(a.collision_events.size(), 1u);
  EXPECT_EQ(a.collision_events[0].kind, SteerBenchCollisionKind::kObstacle);
  EXPECT_EQ(a.collision_events[0].with, "box");
  EXPECT_NEAR(a.collision_events[0].t_s, 4.3, kTol);
  EXPECT_NEAR(a.collision_events[0].depth_m, kRadius, kTol);
  // 50 for the collision, 10 s, 200 frames of 0.5 x 1.
  EXPECT_NEAR(a.composite02, 50.0 + 10.0 + 100.0, 1e-6);
}

TEST(SteerBench, WalkThroughLowCanIsNoCollision) {
  // A 0.12 m can is below 0.4 L: the actor may step over it, so it is not counted.
  const world::World world = MakeWorld({CylinderObstacle("can", {5, 0}, 0.035, 0.12)});
  const SteerBenchActorScore a =
      ScoreSteerBench(world, MakeRun({StraightWalk("w", {0, 0}, 1.0, 10)})).actors[0];
  EXPECT_EQ(a.collisions(), 0);
  EXPECT_TRUE(a.collision_events.empty());
}

TEST(SteerBench, OnlyObstaclesAtOrAboveTheStepOverLimitCount) {
  const world::World world =
      MakeWorld({BoxObstacle("low", {3, 0}, {0.2, 1}, kStepOverLimitM - 0.01),
                 BoxObstacle("high", {6, 0}, {0.2, 1}, kStepOverLimitM + 0.01)});
  const record::RunRecord run = MakeRun({StraightWalk("w", {0, 0}, 1.0, 10)});
  const SteerBenchScores s = ScoreSteerBench(world, run);
  EXPECT_DOUBLE_EQ(s.max_height_over_leg, 0.4);
  ASSERT_EQ(s.actors[0].collision_events.size(), 1u);
  EXPECT_EQ(s.actors[0].collision_events[0].with, "high");
  // Scored with a lower affordance limit, the low box is one the actor cannot step over either.
  SteerBenchConfig config;
  config.max_height_over_leg = 0.3;
  EXPECT_EQ(ScoreSteerBench(world, run, {}, config).actors[0].obstacle_collisions, 2);
}

TEST(SteerBench, PostBrushedTwiceIsTwoCollisions) {
  // The same post met again after leaving it is a new unique collision, as in SteerLib: two walks
  // past it, joined by a stand well away from it.
  const world::World world = MakeWorld({CylinderObstacle("post", {2, 0.3}, 0.1, 3.0)});
  record::ActorRecord a = MakeActor("w", {0, 0}, {0, 0});
  // Out along +X, a turn on the spot at (4, 0) (speed 0 while the heading turns), back along -X.
  a.root = {Key(0.0, {0, 0}, 1.0), Key(4.0, {4, 0}, 0.0), Key(5.0, {4, 0}, 1.0, kPi),
            Key(9.0, {0, 0}, 0.0, kPi)};
  a.time_s = 9.0;
  const SteerBenchActorScore s = ScoreSteerBench(world, MakeRun({a})).actors[0];
  EXPECT_EQ(s.obstacle_collisions, 2);
  ASSERT_EQ(s.collision_events.size(), 2u);
  EXPECT_LT(s.collision_events[0].t_s, 4.0);
  EXPECT_GT(s.collision_events[1].t_s, 5.0);
  // The root is 0.3 - 0.1 = 0.2 m from the post's edge as it passes: 0.026625 m into the disc.
  EXPECT_NEAR(s.collision_events[0].depth_m, kRadius - 0.2, kTol);
  EXPECT_NEAR(s.degrees_turned_deg, 180.0, kTol);
}

TEST(SteerBench, ActorsCrossingThroughEachOtherEachCountABodyOverlap) {
  // "a" along +X and "b" along +Z meet at (5, 0) at t = 5; the roots are sqrt(2) |t - 5| apart, so
  // the discs overlap by more than 1 mm for |t - 5| < (0.45325 - 0.001) / sqrt(2) = 0.3199 s.
  const world::World world = MakeWorld({});
  const SteerBenchScores s =
      ScoreSteerBench(world, MakeRun({StraightWalk("a", {0, 0}, 1.0, 10),
                                      StraightWalk("b", {5, -5}, 1.0, 10, 0.0, kYawPlusZ)}));
  ASSERT_EQ(s.actors.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    const SteerBenchActorScore& a = s.actors[i];
    EXPECT_EQ(a.actor_collisions, 1) << a.id;
    EXPECT_EQ(a.obstacle_collisions, 0) << a.id;
    ASSERT_EQ(a.collision_events.size(), 1u) << a.id;
    EXPECT_EQ(a.collision_events[0].kind, SteerBenchCollisionKind::kActor);
    EXPECT_EQ(a.collision_events[0].with, i == 0 ? "b" : "a");
    EXPECT_NEAR(a.collision_events[0].t_s, 4.7, kTol);
    EXPECT_NEAR(a.collision_events[0].depth_m, 2.0 * kRadius, kTol);
  }
  EXPECT_DOUBLE_EQ(s.mean.actor_collisions, 1.0);
  EXPECT_DOUBLE_EQ(s.mean.collisions, 1.0);
}

TEST(SteerBench, ActorsWalkingSideBySideDoNotCollide) {
  // One metre apart, far more than the two radii.
  const world::World world = MakeWorld({});
  const SteerBenchScores s = ScoreSteerBench(
      world, MakeRun({StraightWalk("a", {0, 0}, 1.0, 10), StraightWalk("b", {0, 1}, 1.0, 10)}));
  EXPECT_EQ(s.actors[0].collisions(), 0);
  EXPECT_EQ(s.actors[1].collisions(), 0);
}

TEST(SteerBench, FinishedActorIsNoLongerInTheWay) {
  // "a" stops at (5, 0) at t = 5 and leaves the run, as a SteerSuite agent that has finished; "b"
  // crosses that point at t = 8.
  const world::World world = MakeWorld({});
  const SteerBenchScores s =
      ScoreSteerBench(world, MakeRun({StraightWalk("a", {0, 0}, 1.0, 5),
                                      StraightWalk("b", {5, -8}, 1.0, 16, 0.0, kYawPlusZ)}));
  EXPECT_EQ(s.actors[0].collisions(), 0);
  EXPECT_EQ(s.actors[1].collisions(), 0);
}

TEST(SteerBench, Composite02OfHandMadeRun) {
  // "w": 1 m/s for 2 s, then 2 m/s for 1 s, brushing a 2 m post at x = 1 (root 0.2 m from its
  // edge). "s": stands for 3 s.
  const world::World world = MakeWorld({CylinderObstacle("post", {1, 0.3}, 0.1, 2.0)});
  record::ActorRecord w = MakeActor("w", {0, 0}, {0, 0});
  w.root = {Key(0.0, {0, 0}, 1.0), Key(2.0, {2, 0}, 2.0), Key(3.0, {4, 0}, 0.0)};
  w.goal = {4, 0};
  w.time_s = 3.0;
  record::ActorRecord st = MakeActor("s", {0, 5}, {0, 5});
  st.root = {Key(0.0, {0, 5}, 0.0), Key(3.0, {0, 5}, 0.0)};
  st.goal = {0, 5};
  st.time_s = 3.0;
  const SteerBenchScores s = ScoreSteerBench(world, MakeRun({w, st}));
  const SteerBenchActorScore& a = s.actors[0];
  EXPECT_EQ(a.collisions(), 1);
  EXPECT_NEAR(a.time_s, 3.0, kTol);
  EXPECT_NEAR(a.distance_m, 4.0, kTol);
  // 40 frames at 0.5 x 1 and 20 at 0.5 x 4.
  EXPECT_NEAR(a.kinetic_energy_sum, 20.0 + 40.0, kTol);
  // One frame changes velocity by 1 m/s: 1 / 0.05 s = 20 m/s^2.
  EXPECT_NEAR(a.total_acceleration_mps, 1.0, kAccelerationTol);
  EXPECT_NEAR(a.acceleration_sum, 20.0, 1e-6);
  EXPECT_NEAR(a.speed_change_mps, 1.0, kAccelerationTol);
  // (2.23 + 1.26) x 2 + (2.23 + 1.26 x 4) x 1.
  EXPECT_NEAR(a.effort_j_per_kg, 6.98 + 7.27, kTol);
  // 50 x 1 + 3 + 60 + 20.
  EXPECT_NEAR(a.composite02, 133.0, 1e-6);
  EXPECT_NEAR(Composite02(1, 3.0, 60.0, 20.0), 133.0, kTol);

  const SteerBenchActorScore& b = s.actors[1];
  EXPECT_EQ(b.collisions(), 0);
  EXPECT_NEAR(b.effort_j_per_kg, 2.23 * 3.0, kTol);
  EXPECT_NEAR(b.composite02, 3.0, kTol);
  EXPECT_NEAR(b.length_ratio, 0.0, kTol);  // no distance to go: nothing to compare with

  // The run: the weights on the means, 50 x 0.5 + 3 + 30 + 10 = 68, the mean of 133 and 3.
  EXPECT_EQ(s.mean.actors, 2);
  EXPECT_DOUBLE_EQ(s.mean.collisions, 0.5);
  EXPECT_NEAR(s.mean.kinetic_energy_sum, 30.0, kTol);
  EXPECT_NEAR(s.mean.composite02, 68.0, 1e-6);
  EXPECT_NEAR(s.mean.composite02, 0.5 * (a.composite02 + b.composite02), 1e-9);
}

TEST(SteerBench, LengthRatioUsesShortestPathWhenGivenElseStraightLineViaWaypoints) {
  const world::World world = MakeWorld({});
  const record::RunRecord run =
      MakeRun({StraightWalk("a", {0, 0}, 1.2, 10), StraightWalk("b", {0, 5}, 1.2, 10),
               StraightWalk("c", {0, 9}, 1.2, 10)});
  // "a": navigation says 15 m; "b": a waypoint at (6, 8), 3 m off the line; "c": no route at all.
  const std::vector<SteerBenchRoute> routes = {{15.0, {}}, {std::nullopt, {{6, 8}}}};
  const SteerBenchScores s = ScoreSteerBench(world, run, routes);
  EXPECT_EQ(s.actors[0].reference, ReferencePath::kShortestPath);
  EXPECT_NEAR(s.actors[0].reference_length_m, 15.0, kTol);
  EXPECT_NEAR(s.actors[0].length_ratio, 12.0 / 15.0, kTol);
  EXPECT_EQ(s.actors[1].reference, ReferencePath::kViaWaypoints);
  EXPECT_NEAR(s.actors[1].reference_length_m, 2.0 * std::sqrt(45.0), kTol);
  EXPECT_NEAR(s.actors[1].length_ratio, 12.0 / (2.0 * std::sqrt(45.0)), kTol);
  EXPECT_EQ(s.actors[2].reference, ReferencePath::kStraightLine);
  EXPECT_NEAR(s.actors[2].length_ratio, 1.0, kTol);
  EXPECT_STREQ(ReferencePathName(ReferencePath::kViaWaypoints), "straight_line_via_waypoints");
}

TEST(SteerBench, RoutesFromSceneCarryTheWaypoints) {
  scene::SceneDesc scene;
  scene.actors.resize(2);
  scene.actors[1].waypoints = {{1, 2}, {3, 4}};
  const std::vector<SteerBenchRoute> routes = RoutesFromScene(scene);
  ASSERT_EQ(routes.size(), 2u);
  EXPECT_FALSE(routes[0].shortest_path_m.has_value());
  EXPECT_TRUE(routes[0].waypoints.empty());
  ASSERT_EQ(routes[1].waypoints.size(), 2u);
  EXPECT_EQ(routes[1].waypoints[1], Vec2(3, 4));
}

TEST(SteerBench, EmptyRunScoresZero) {
  const SteerBenchScores s = ScoreSteerBench(MakeWorld({}), MakeRun({}));
  EXPECT_TRUE(s.actors.empty());
  EXPECT_EQ(s.mean.actors, 0);
  EXPECT_EQ(s.mean.composite02, 0.0);
}

TEST(SteerBench, ActorWithoutRootPathScoresZero) {
  record::ActorRecord a = MakeActor("w", {0, 0}, {0, 0.2});
  a.goal = {3, 0.1};
  const SteerBenchActorScore s = ScoreSteerBench(MakeWorld({}), MakeRun({a})).actors[0];
  EXPECT_EQ(s.time_s, 0.0);
  EXPECT_EQ(s.distance_m, 0.0);
  EXPECT_EQ(s.composite02, 0.0);
  EXPECT_NEAR(s.reference_length_m, 3.0, kTol);  // from between the stance feet
  EXPECT_EQ(s.length_ratio, 0.0);
}

}  // namespace
}  // namespace tauwalk::eval
