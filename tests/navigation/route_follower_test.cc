// The navigation stage as a walker follows its route: where it heads, when it counts a corner
// passed, the route without a navigation mesh, a goal out of reach, and the route planned anew
// from where others pushed it. Called as sim/walker*.cc calls it: Plan once, then per step
// PassCorners, Target (or WayOn), and ReplanFrom after a way out.
#include "tauwalk/navigation/route_follower.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "navigation/navigation_test_util.h"
#include "tauwalk/navigation/navmesh.h"

namespace tauwalk::navigation {
namespace {

using test_support::Box;
using test_support::Scene;

// Points along straight lines, computed in doubles: exact but for rounding. [m]
constexpr double kExact = 1e-12;
// SteeringConfig::waypoint_radius_m, as the walker passes it. [m]
constexpr double kWaypointRadiusM = 0.5;

struct Fixture {
  world::World world;
  NavMesh mesh;
};

Fixture BuildOrThrow(const scene::SceneDesc& scene, std::vector<Vec2> points) {
  world::World world(scene);
  Result<NavMesh> mesh = NavMesh::Build(world, points);
  if (!mesh.ok()) throw std::runtime_error(mesh.errors().front().ToString());
  return {std::move(world), std::move(mesh).value()};
}

void ExpectNear(const Vec2& actual, const Vec2& expected, double tolerance) {
  EXPECT_NEAR(actual.x(), expected.x(), tolerance) << actual.transpose();
  EXPECT_NEAR(actual.y(), expected.y(), tolerance) << actual.transpose();
}

TEST(RouteFollower, WithoutANavMeshTheRouteIsStraightLinesThroughTheWaypoints) {
  // No planned obstacle, no mesh: the route is the scene's own polyline (DESIGN.md, waypoints).
  const Vec2 start(0.0, 0.0), goal(0.0, 10.0);
  const std::vector<Vec2> waypoints = {{10.0, 0.0}, {10.0, 10.0}};
  RouteFollower follower;
  const PlannedRoute planned = follower.Plan(start, waypoints, goal, nullptr);
  const std::vector<Vec2> expected = {start, waypoints[0], waypoints[1], goal};
  EXPECT_EQ(planned.corners, expected);
  EXPECT_EQ(std::vector<Vec2>(follower.route().begin(), follower.route().end()), expected);
  EXPECT_FALSE(planned.unreachable);
  EXPECT_FALSE(follower.unreachable());
  EXPECT_EQ(follower.destination(), goal);
  EXPECT_FALSE(follower.on_last_leg());
  EXPECT_EQ(follower.next_corner(), waypoints[0]);
}

TEST(RouteFollower, HeadsForAPointALookAheadAlongTheRoute) {
  // Pure pursuit of the point kRouteLookAheadM along the route from the walker's projection on it,
  // so it keeps to the route's lines and rounds its corners.
  RouteFollower follower;
  const std::vector<Vec2> waypoints = {{10.0, 0.0}};
  (void)follower.Plan({0.0, 0.0}, waypoints, {10.0, 10.0}, nullptr);
  // A little off the line: projected onto it, then 0.8 m on.
  ExpectNear(follower.Target({2.0, 0.3}), {2.0 + kRouteLookAheadM, 0.0}, kExact);
  // Never past a scene waypoint, which must be visited: within 0.8 m of it, the waypoint itself.
  ExpectNear(follower.Target({9.5, 0.0}), waypoints[0], kExact);
}

TEST(RouteFollower, OnTheLastLegHeadsForTheDestinationItself) {
  // On the last leg the pursuit point is the goal, wherever the walker is (it must end there).
  RouteFollower follower;
  const Vec2 goal(10.0, 0.0);
  (void)follower.Plan({0.0, 0.0}, {}, goal, nullptr);
  ASSERT_TRUE(follower.on_last_leg());
  EXPECT_EQ(follower.next_corner(), goal);
  EXPECT_EQ(follower.Target({2.0, 0.0}), goal);
  EXPECT_EQ(follower.Target({3.0, 4.0}), goal);
  // And once past the last waypoint of a longer route, the same.
  RouteFollower via;
  const std::vector<Vec2> waypoints = {{5.0, 0.0}};
  (void)via.Plan({0.0, 0.0}, waypoints, {5.0, 5.0}, nullptr);
  via.PassCorners({5.0, 0.1}, kWaypointRadiusM);
  ASSERT_TRUE(via.on_last_leg());
  EXPECT_EQ(via.Target({5.0, 0.1}), Vec2(5.0, 5.0));
}

TEST(RouteFollower, ASceneWaypointIsPassedOnlyWithinTheWaypointRadius) {
  // A scene waypoint must be visited: being beyond it on the way to the next is not enough.
  RouteFollower follower;
  const std::vector<Vec2> waypoints = {{10.0, 0.0}};
  (void)follower.Plan({0.0, 0.0}, waypoints, {10.0, 10.0}, nullptr);
  follower.PassCorners({10.8, 0.6}, kWaypointRadiusM);  // 1 m off it, toward the goal
  EXPECT_FALSE(follower.on_last_leg());
  EXPECT_EQ(follower.next_corner(), waypoints[0]);
  follower.PassCorners({10.3, 0.2}, kWaypointRadiusM);  // 0.36 m off it
  EXPECT_TRUE(follower.on_last_leg());
}

TEST(RouteFollower, ARouteCornerIsPassedOnceBeyondItOnTheWayToTheNext) {
  // A corner of the route round a planned box can turn too sharply to come within the waypoint
  // radius: it counts as passed once the walker is past it toward the next corner, within 2 m.
  const Vec2 start(0.0, 0.3), goal(20.0, 0.0);
  const Fixture f = BuildOrThrow(Scene({Box("shop", {10.0, 0.0}, {4.0, 4.0})}), {start, goal});
  RouteFollower follower;
  const PlannedRoute planned = follower.Plan(start, {}, goal, &f.mesh);
  ASSERT_EQ(planned.corners.size(), 4u);  // start, the box's two corners on one side, the goal
  const Vec2 first = planned.corners[1], second = planned.corners[2];
  const Vec2 along = (second - first).normalized();
  const Vec2 away = (first - start).normalized();
  ASSERT_EQ(follower.next_corner(), first);
  // 1 m short of it, on the way in: not passed.
  follower.PassCorners(first - 1.0 * away, kWaypointRadiusM);
  EXPECT_EQ(follower.next_corner(), first);
  // 1 m beyond it toward the next (twice the waypoint radius, inside the 2 m): passed.
  follower.PassCorners(first + 1.0 * along, kWaypointRadiusM);
  EXPECT_EQ(follower.next_corner(), second);
  // Beyond a corner but farther than 2 m from it: not passed (pushed far off, it comes back).
  RouteFollower far;
  (void)far.Plan(start, {}, goal, &f.mesh);
  far.PassCorners(first + 2.5 * along, kWaypointRadiusM);
  EXPECT_EQ(far.next_corner(), first);
}

TEST(RouteFollower, AGoalInsideAPlannedBoxIsUnreachableAndTheRouteEndsWhereThePlannerGotClosest) {
  // An unreachable goal is a result, not an error: the route goes as close as the walker can get
  // and says why (STYLE.md, "partial" results; route.h). Stops after the failed leg are dropped.
  const Vec2 start(0.0, 0.0), inside(20.0, 1.0), beyond(30.0, 0.0);
  const Fixture f =
      BuildOrThrow(Scene({Box("warehouse", {20.0, 0.0}, {10.0, 6.0})}), {start, inside, beyond});
  RouteFollower follower;
  const std::vector<Vec2> waypoints = {inside};
  const PlannedRoute planned = follower.Plan(start, waypoints, beyond, &f.mesh);
  EXPECT_TRUE(planned.unreachable);
  EXPECT_TRUE(follower.unreachable());
  EXPECT_NE(planned.unreachable_reason.find("inside obstacle 'warehouse'"), std::string::npos)
      << planned.unreachable_reason;
  // It ends outside the warehouse's north face, the planner's closest point, and goes there.
  const double r = f.mesh.config().agent_radius, cell = f.mesh.config().cell_size;
  EXPECT_NEAR(planned.corners.back().y(), 3.0 + r, 3.0 * cell);
  EXPECT_EQ(follower.destination(), planned.corners.back());
  EXPECT_EQ(follower.route().back(), planned.corners.back());
  for (const Vec2& corner : planned.corners) EXPECT_NE(corner, beyond);
}

TEST(RouteFollower, ReplanFromOffTheRouteKeepsTheSceneWaypointsAheadAndTheDestination) {
  // Pushed off its route by others, the walker plans the leg to its next scene waypoint again from
  // where it is; the waypoints still to visit and the goal stay exactly as they were.
  const Vec2 start(0.0, 0.0), goal(0.0, 12.0);
  const std::vector<Vec2> waypoints = {{12.0, 0.0}, {12.0, 12.0}};
  const Fixture f = BuildOrThrow(Scene({Box("kiosk", {6.0, 6.0}, {3.0, 3.0})}),
                                 {start, waypoints[0], waypoints[1], goal});
  RouteFollower follower;
  (void)follower.Plan(start, waypoints, goal, &f.mesh);
  const Vec2 pushed(4.0, 2.0);
  follower.ReplanFrom(pushed);
  const std::span<const Vec2> route = follower.route();
  EXPECT_EQ(route.front(), pushed);
  EXPECT_EQ(route.back(), goal);
  EXPECT_EQ(follower.destination(), goal);
  const auto at = [&](const Vec2& p) { return std::find(route.begin(), route.end(), p); };
  ASSERT_NE(at(waypoints[0]), route.end());
  ASSERT_NE(at(waypoints[1]), route.end());
  EXPECT_LT(at(waypoints[0]), at(waypoints[1]));
  // Heading for the first waypoint again (a new leg, from where it is).
  EXPECT_FALSE(follower.on_last_leg());
  // The new leg keeps clear of the kiosk, as the first did.
  EXPECT_GE(test_support::MinClearance(f.world, std::vector<Vec2>(route.begin(), route.end())),
            f.mesh.config().agent_radius - f.mesh.config().cell_size);
  // Without a mesh there is nothing to plan on: the old route stands.
  RouteFollower straight;
  (void)straight.Plan(start, waypoints, goal, nullptr);
  straight.ReplanFrom(pushed);
  EXPECT_EQ(straight.route().front(), start);
}

TEST(RouteFollower, WayOnIsTheTargetLessWhereItIsFromAsTheRouteMovesOn) {
  // WayOn(from) = Target(from) - from, kept between calls: it must follow PassCorners and
  // ReplanFrom, not keep the way to a corner already passed.
  const Vec2 start(0.0, 0.0), goal(12.0, 12.0);
  const std::vector<Vec2> waypoints = {{12.0, 0.0}};
  const Fixture f = BuildOrThrow(Scene({}), {start, waypoints[0], goal});
  RouteFollower follower;
  (void)follower.Plan(start, waypoints, goal, &f.mesh);
  for (const Vec2& p : {Vec2(1.0, 0.0), Vec2(5.0, -0.4), Vec2(11.8, 0.1)}) {
    ExpectNear(follower.WayOn(p), follower.Target(p) - p, kExact);
  }
  // Asked again at the same place after the waypoint is passed: the way on to the goal.
  const Vec2 at_waypoint(11.8, 0.1);
  const Vec2 before = follower.WayOn(at_waypoint);
  follower.PassCorners(at_waypoint, kWaypointRadiusM);
  ASSERT_TRUE(follower.on_last_leg());
  ExpectNear(follower.WayOn(at_waypoint), goal - at_waypoint, kExact);
  EXPECT_NE(follower.WayOn(at_waypoint), before);
  // And after the route is planned anew from a point, the way on from there follows the new one.
  RouteFollower replanned;
  (void)replanned.Plan(start, waypoints, goal, &f.mesh);
  const Vec2 pushed(3.0, 3.0);
  const Vec2 old_way = replanned.WayOn(pushed);
  replanned.ReplanFrom(pushed);
  ExpectNear(replanned.WayOn(pushed), replanned.Target(pushed) - pushed, kExact);
  EXPECT_NE(replanned.WayOn(pushed), old_way);
}

}  // namespace
}  // namespace tauwalk::navigation
