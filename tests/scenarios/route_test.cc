// Routes planned around the big things: a U-shaped trap is left by its mouth, an enclosed goal
// ends the walk at the closest point with a reason.
#include <gtest/gtest.h>

#include <string>

#include "scenarios/scenario_runner.h"

namespace tauwalk::test_support {
namespace {

scene::ObstacleDesc Wall(const std::string& id, Vec2 center, Vec2 size) {
  scene::ObstacleDesc w;
  w.id = id;
  w.shape = scene::Shape::kBox;
  w.center = center;
  w.size = size;
  w.height = 2.5;
  w.planned = true;  // walls are the map: known in advance however thin
  return w;
}

double WalkedLength(const record::ActorRecord& actor) {
  double length = 0.0;
  for (std::size_t i = 1; i < actor.root.size(); ++i) {
    length += (actor.root[i].position - actor.root[i - 1].position).norm();
  }
  return length;
}

double RouteLength(const record::ActorRecord& actor) {
  double length = 0.0;
  for (std::size_t i = 1; i < actor.route.size(); ++i) {
    length += (actor.route[i] - actor.route[i - 1]).norm();
  }
  return length;
}

// A U open toward the start (-x), the goal behind its bottom.
scene::SceneDesc UTrap() {
  scene::SceneDesc s;
  s.name = "u_trap";
  s.obstacles = {Wall("bottom", {8.0, 0.0}, {0.3, 6.0}), Wall("north", {6.0, -3.0}, {4.0, 0.3}),
                 Wall("south", {6.0, 3.0}, {4.0, 0.3})};
  scene::ActorDesc a;
  a.id = "walker";
  a.start = {0.0, 0.0};
  a.goal = {11.0, 0.0};
  s.actors = {a};
  return s;
}

TEST(RouteTest, AUShapedTrapIsSolvedByTheRouteNotByWandering) {
  const ScenarioRun r = RunScene(UTrap());
  ExpectCleanWalk(r);
  const record::ActorRecord& a = r.record("walker");
  // The route goes round an end of the U: corners beside it, not into it.
  ASSERT_GE(a.route.size(), 3u);
  EXPECT_GT(RouteLength(a), 11.0);
  // Walked as planned: barely longer than the route itself, with no dead end entered.
  EXPECT_LT(WalkedLength(a), RouteLength(a) * 1.1);
  for (const record::RootKey& k : a.root) {
    const bool inside_the_u = k.position.x() > 4.0 && k.position.x() < 8.0 &&
                              std::abs(k.position.y()) < 2.8;
    EXPECT_FALSE(inside_the_u) << "at " << k.position.transpose();
  }
}

TEST(RouteTest, AnEnclosedGoalEndsAtTheClosestPointWithAReason) {
  scene::SceneDesc s;
  s.name = "enclosed";
  s.obstacles = {Wall("east", {12.0, 0.0}, {0.3, 4.0}), Wall("west", {8.0, 0.0}, {0.3, 4.0}),
                 Wall("north", {10.0, -2.0}, {4.3, 0.3}), Wall("south", {10.0, 2.0}, {4.3, 0.3})};
  scene::ActorDesc a;
  a.id = "walker";
  a.start = {0.0, 0.0};
  a.goal = {10.0, 0.0};
  s.actors = {a};
  const ScenarioRun r = RunScene(s);
  const record::ActorRecord& w = r.record("walker");
  EXPECT_FALSE(w.reached_goal);
  EXPECT_EQ(w.end_reason, record::EndReason::kUnreachable);
  EXPECT_NE(w.end_detail.find("enclosed"), std::string::npos) << w.end_detail;
  // It went as near as it could, to the closest point the route reached outside the walls (2.2 m
  // wall to wall from the goal, plus the body's radius), not left standing at the start.
  EXPECT_LT((w.root.back().position - w.route.back()).norm(), 0.3);
  EXPECT_NEAR((w.route.back() - s.actors[0].goal).norm(), 2.55, 0.1);
  EXPECT_TRUE(r.actor("walker").contacts.empty());
}

}  // namespace
}  // namespace tauwalk::test_support
