#include "support/obstacles.h"
#include "tauwalk/sim/simulation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tauwalk/eval/metrics.h"
#include "tauwalk/scene/builtin_scenes.h"
#include "tauwalk/scene/scene_loader.h"

namespace tauwalk::sim {
namespace {

using test_support::OpenGround;

TEST(SimulationTest, TheReadmeQuickStartRuns) {
  Result<scene::SceneDesc> scene =
      scene::LoadSceneFile(std::string(TAUWALK_SOURCE_DIR) + "/scenes/can.json");
  ASSERT_TRUE(scene.ok());
  const world::World world(scene.value());
  Result<record::RunRecord> run = Simulate(scene.value(), world);
  ASSERT_TRUE(run.ok());
  const eval::RunMetrics metrics = eval::Evaluate(world, run.value());
  EXPECT_EQ(metrics.actors_reached_goal, 1);
  EXPECT_FALSE(run->actors[0].footsteps.empty());
}

TEST(SimulationTest, StartsFromStandingAndStopsWithTheFeetTogetherAtTheGoal) {
  const scene::SceneDesc s = OpenGround();
  const world::World world(s);
  const record::RunRecord run = Simulate(s, world).value();
  const record::ActorRecord& a = run.actors[0];
  ASSERT_GE(a.footsteps.size(), 4u);
  EXPECT_TRUE(a.reached_goal);
  // The first swing leaves from the stance, one foot beside the other.
  EXPECT_EQ(a.footsteps[0].from, a.stance_right);
  // Feet together at the end: the last two landings are level along the walking direction.
  const record::Footstep& last = a.footsteps.back();
  const record::Footstep& before = a.footsteps[a.footsteps.size() - 2];
  EXPECT_NEAR(last.to.x(), before.to.x(), 1e-6);
  EXPECT_NEAR((record::RootAt(a, a.time_s).position - s.actors[0].goal).norm(), 0.0, 0.05);
  EXPECT_EQ(record::RootAt(a, a.time_s + 1.0).position, record::RootAt(a, a.time_s).position);
}

TEST(SimulationTest, FeetAlternateAndEachSwingStartsWhereThatFootLanded) {
  const scene::SceneDesc s = scene::StreetScene();
  const world::World world(s);
  const record::RunRecord run = Simulate(s, world).value();
  const record::ActorRecord& a = run.actors[0];
  for (std::size_t i = 2; i < a.footsteps.size(); ++i) {
    EXPECT_NE(a.footsteps[i].foot, a.footsteps[i - 1].foot) << i;
    EXPECT_EQ(a.footsteps[i].from, a.footsteps[i - 2].to) << i;
    EXPECT_LT(a.footsteps[i - 1].land_s, a.footsteps[i].land_s) << i;
    // The swinging foot lifts off after the other has landed: double support.
    EXPECT_GT(a.footsteps[i].lift_s, a.footsteps[i - 1].land_s) << i;
  }
}

TEST(SimulationTest, WaypointsAreVisitedInOrder) {
  scene::SceneDesc s = OpenGround({0.0, 0.0});
  s.actors[0].waypoints = {{6.0, 0.0}, {6.0, 6.0}};
  const world::World world(s);
  const record::ActorRecord a = Simulate(s, world).value().actors[0];
  EXPECT_TRUE(a.reached_goal);
  double closest_first = 1e9, closest_second = 1e9, t_first = 0, t_second = 0;
  for (double t = 0.0; t < a.time_s; t += 0.02) {
    const Vec2 p = record::RootAt(a, t).position;
    if ((p - Vec2(6, 0)).norm() < closest_first) {
      closest_first = (p - Vec2(6, 0)).norm();
      t_first = t;
    }
    if ((p - Vec2(6, 6)).norm() < closest_second) {
      closest_second = (p - Vec2(6, 6)).norm();
      t_second = t;
    }
  }
  EXPECT_LT(closest_first, 0.6);
  EXPECT_LT(closest_second, 0.6);
  EXPECT_LT(t_first, t_second);
}

TEST(SimulationTest, StartTimeDelaysTheWalk) {
  scene::SceneDesc s = OpenGround();
  s.actors[0].start_time = 2.0;
  const world::World world(s);
  const record::ActorRecord a = Simulate(s, world).value().actors[0];
  EXPECT_GE(a.footsteps.front().lift_s, 2.0);
}

TEST(SimulationTest, AGoalBehindAWallEndsBlockedNotStuck) {
  scene::SceneDesc s = OpenGround({12.0, 0.0});
  scene::ObstacleDesc wall;
  wall.id = "wall";
  wall.shape = scene::Shape::kBox;
  wall.center = {6.0, 0.0};
  wall.size = {0.3, 80.0};
  wall.height = 3.0;
  s.obstacles.push_back(wall);
  const world::World world(s);
  const record::ActorRecord a = Simulate(s, world).value().actors[0];
  EXPECT_FALSE(a.reached_goal);
  EXPECT_NE(a.end_reason, record::EndReason::kReachedGoal);
  const eval::RunMetrics m = eval::Evaluate(world, Simulate(s, world).value());
  EXPECT_TRUE(m.actors[0].contacts.empty());
}

TEST(SimulationTest, RejectsAConfigurationOutOfRange) {
  const scene::SceneDesc s = OpenGround();
  const world::World world(s);
  SimConfig config;
  config.dt_s = 0.5;
  const Result<record::RunRecord> run = Simulate(s, world, config);
  ASSERT_FALSE(run.ok());
  EXPECT_EQ(run.errors().front().path, "dt_s");
}

}  // namespace
}  // namespace tauwalk::sim
