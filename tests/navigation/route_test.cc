// Routes as behaviours: open ground, around a building, past what the plan ignores, out of a
// trap, and the ways a goal can be out of reach. (The helpers throw on an unexpected error, which
// GoogleTest reports as a failure of the test.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "navigation/navigation_test_util.h"
#include "tauwalk/navigation/navmesh.h"

namespace tauwalk::navigation {
namespace {

using test_support::Box;
using test_support::Disc;
using test_support::MinClearance;
using test_support::Scene;
using test_support::Wall;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// What the mesh promises: routes keep the agent radius from planned obstacles, less what a cell
// of rasterization can cost.
double ClearanceTolerance(const NavMeshConfig& c) { return c.agent_radius - c.cell_size; }

struct Fixture {
  world::World world;
  NavMesh mesh;
};

Fixture BuildOrThrow(const scene::SceneDesc& scene, std::vector<Vec2> points,
                     const NavMeshConfig& config = {}) {
  world::World world(scene);
  Result<NavMesh> mesh = NavMesh::Build(world, points, config);
  if (!mesh.ok()) throw std::runtime_error(mesh.errors().front().ToString());
  return {std::move(world), std::move(mesh).value()};
}

Route RouteOrThrow(const NavMesh& mesh, const Vec2& from, const Vec2& to) {
  Result<Route> route = mesh.FindRoute(from, to);
  if (!route.ok()) throw std::runtime_error(route.errors().front().ToString());
  return std::move(route).value();
}

TEST(FindRoute, WalksStraightAcrossOpenGround) {
  const Vec2 from(0.0, 0.0), to(20.0, 5.0);
  const Fixture f = BuildOrThrow(Scene({}), {from, to});
  const Route route = RouteOrThrow(f.mesh, from, to);
  ASSERT_EQ(route.corners.size(), 2u);
  EXPECT_EQ(route.corners.front(), from);  // exactly: on the mesh, the ends are not rounded
  EXPECT_EQ(route.corners.back(), to);
  EXPECT_TRUE(route.reaches_goal);
  EXPECT_EQ(route.end, RouteEnd::kGoal);
  EXPECT_TRUE(route.reason.empty());
  EXPECT_DOUBLE_EQ(route.length_m, (to - from).norm());
  EXPECT_EQ(route.goal_gap_m, 0.0);
}

TEST(FindRoute, WalksAroundPlannedBoxWithStringPulledCorners) {
  const Vec2 from(0.0, 0.3), to(20.0, 0.0);
  const Fixture f = BuildOrThrow(Scene({Box("shop", {10.0, 0.0}, {4.0, 4.0})}), {from, to});
  const Route route = RouteOrThrow(f.mesh, from, to);
  EXPECT_TRUE(route.reaches_goal);
  EXPECT_EQ(route.corners.front(), from);
  EXPECT_EQ(route.corners.back(), to);
  // String-pulled: two turns, at the box's two corners on the side it passes.
  ASSERT_EQ(route.corners.size(), 4u);
  const double side = route.corners[1].y() > 0.0 ? 1.0 : -1.0;
  const double r = f.mesh.config().agent_radius, cell = f.mesh.config().cell_size;
  for (const Vec2& corner : {route.corners[1], route.corners[2]}) {
    EXPECT_GT(side * corner.y(), 2.0 + r - 3.0 * cell);
    EXPECT_LT(side * corner.y(), 2.0 + r + 3.0 * cell);
  }
  for (const Vec2& corner : route.corners) {
    EXPECT_TRUE(f.mesh.NearestPoint(corner, 1e-3).has_value()) << corner.transpose();
  }
  EXPECT_NEAR(route.corners[1].x(), 8.0, r + 3.0 * cell);
  EXPECT_NEAR(route.corners[2].x(), 12.0, r + 3.0 * cell);
  EXPECT_GE(MinClearance(f.world, route.corners), ClearanceTolerance(f.mesh.config()));
  EXPECT_NEAR(route.length_m, test_support::Length(route.corners), 1e-9);
  EXPECT_LT(route.length_m, 21.0);
}

TEST(FindRoute, WalksAroundYawedBoxAndPlannedDisc) {
  const Vec2 from(0.0, 0.0), to(30.0, 0.0);
  const Fixture f = BuildOrThrow(
      Scene({Box("kiosk", {10.0, 0.2}, {3.0, 3.0}, 45.0), Disc("fountain", {20.0, -0.3}, 2.0)}),
      {from, to});
  const Route route = RouteOrThrow(f.mesh, from, to);
  EXPECT_TRUE(route.reaches_goal);
  EXPECT_GE(route.corners.size(), 3u);
  EXPECT_GE(MinClearance(f.world, route.corners), ClearanceTolerance(f.mesh.config()));
}

TEST(FindRoute, IgnoresUnplannedObstacles) {
  const Vec2 from(0.0, 0.0), to(20.0, 0.0);
  // Posts, cans and a low box on the line (small: unplanned by default), and a wide rail marked
  // unplanned in the scene: the plan walks through them, steering meets them later.
  const Fixture f =
      BuildOrThrow(Scene({Disc("post", {5.0, 0.0}, 0.08), Disc("can", {9.0, 0.0}, 0.035),
                          Box("letterbox", {13.0, 0.0}, {0.5, 0.4}),
                          Box("rail", {16.0, 0.0}, {0.06, 3.0}, 0.0, false)}),
                   {from, to});
  EXPECT_EQ(f.mesh.stats().planned_obstacles, 0);
  const Route route = RouteOrThrow(f.mesh, from, to);
  EXPECT_TRUE(route.reaches_goal);
  EXPECT_EQ(route.corners, (std::vector<Vec2>{from, to}));
}

TEST(FindRoute, LeavesUShapedTrapByItsMouth) {
  // A U open toward -x: the start stands in its mouth, the goal behind its bottom. The straight
  // way runs into the bottom; the route must come out of the mouth and round an arm.
  const Vec2 from(12.0, 0.0), to(20.0, 0.0);
  const Fixture f = BuildOrThrow(
      Scene({Wall("bottom", {15.0, -5.0}, {15.0, 5.0}), Wall("north arm", {7.0, 5.0}, {15.25, 5.0}),
             Wall("south arm", {7.0, -5.0}, {15.25, -5.0})}),
      {from, to});
  const Route route = RouteOrThrow(f.mesh, from, to);
  EXPECT_TRUE(route.reaches_goal) << route.reason;
  EXPECT_EQ(route.corners.back(), to);
  double min_x = kInf;
  for (const Vec2& c : route.corners) min_x = std::min(min_x, c.x());
  EXPECT_LT(min_x, 7.0);  // out of the mouth
  EXPECT_GE(MinClearance(f.world, route.corners), ClearanceTolerance(f.mesh.config()));
  // Out to the arm's end (7.1 m), round it and along its outside (9.7 m), down to the goal
  // (7.1 m): about 23.9 m.
  EXPECT_GT(route.length_m, 23.0);
  EXPECT_LT(route.length_m, 25.0);
}

TEST(FindRoute, EnclosedGoalEndsAtTheClosestReachablePoint) {
  // A closed ring of walls, 10 m across, around the goal, which stands 2 m from the west wall.
  const Vec2 from(0.0, 0.0), to(17.0, 0.0);
  const Fixture f = BuildOrThrow(
      Scene({Wall("west", {15.0, -5.25}, {15.0, 5.25}), Wall("east", {25.0, -5.25}, {25.0, 5.25}),
             Wall("north", {15.0, 5.0}, {25.0, 5.0}), Wall("south", {15.0, -5.0}, {25.0, -5.0})}),
      {from, to});
  EXPECT_TRUE(f.mesh.IsOnMesh(to));  // the yard inside is walkable, just not from outside
  const Route route = RouteOrThrow(f.mesh, from, to);
  EXPECT_FALSE(route.reaches_goal);
  EXPECT_EQ(route.end, RouteEnd::kGoalEnclosed);
  EXPECT_NE(route.reason.find("enclosed"), std::string::npos) << route.reason;
  EXPECT_EQ(route.corners.front(), from);
  // The closest point outside: in front of the west wall's outer face, level with the goal.
  const double r = f.mesh.config().agent_radius, cell = f.mesh.config().cell_size;
  const Vec2 end = route.corners.back();
  EXPECT_NEAR(end.x(), 14.75 - r, 3.0 * cell);
  EXPECT_NEAR(end.y(), 0.0, 3.0 * cell);
  EXPECT_NEAR(route.goal_gap_m, (end - to).norm(), 1e-12);
  EXPECT_GE(MinClearance(f.world, route.corners), ClearanceTolerance(f.mesh.config()));
}

TEST(FindRoute, GoalInsideBuildingIsNotReached) {
  const Vec2 from(0.0, 0.0), to(20.0, 1.0);
  const Fixture f = BuildOrThrow(Scene({Box("warehouse", {20.0, 0.0}, {10.0, 6.0})}), {from, to});
  EXPECT_FALSE(f.mesh.IsOnMesh(to));
  const Route route = RouteOrThrow(f.mesh, from, to);
  EXPECT_FALSE(route.reaches_goal);
  EXPECT_EQ(route.end, RouteEnd::kGoalInObstacle);
  EXPECT_NE(route.reason.find("inside obstacle 'warehouse'"), std::string::npos) << route.reason;
  // The closest walkable point: outside the north face (2 m from the goal), the radius out.
  const double r = f.mesh.config().agent_radius, cell = f.mesh.config().cell_size;
  EXPECT_NEAR(route.corners.back().y(), 3.0 + r, 3.0 * cell);
  EXPECT_NEAR(route.goal_gap_m, 2.0 + r, 3.0 * cell);
  EXPECT_GE(MinClearance(f.world, route.corners), ClearanceTolerance(f.mesh.config()));
}

TEST(FindRoute, GoalInGapNarrowerThanAgentIsOffMesh) {
  // Two buildings 0.3 m apart: the gap is narrower than the agent (2 x 0.3 m).
  const Vec2 from(0.0, 0.0), to(20.0, 0.0);
  const Fixture f = BuildOrThrow(
      Scene({Box("left", {20.0, 4.15}, {6.0, 8.0}), Box("right", {20.0, -4.15}, {6.0, 8.0})}),
      {from, to});
  const Route route = RouteOrThrow(f.mesh, from, to);
  EXPECT_FALSE(route.reaches_goal);
  EXPECT_EQ(route.end, RouteEnd::kGoalOffMesh);
  EXPECT_NE(route.reason.find("too narrow"), std::string::npos) << route.reason;
  EXPECT_NEAR(route.corners.back().x(), 17.0 - f.mesh.config().agent_radius, 0.3);
}

TEST(FindRoute, GoalOutsideBoundsEndsAtTheMeshEdge) {
  const Vec2 from(0.0, 0.0);
  const Fixture f = BuildOrThrow(Scene({}), {from, Vec2(10.0, 0.0)});
  const Route route = RouteOrThrow(f.mesh, from, {100.0, 0.0});
  EXPECT_FALSE(route.reaches_goal);
  EXPECT_EQ(route.end, RouteEnd::kGoalOffMesh);
  EXPECT_NE(route.reason.find("outside the mesh bounds"), std::string::npos) << route.reason;
  EXPECT_LE(route.corners.back().x(), f.mesh.bounds().hi.x());
  EXPECT_GT(route.corners.back().x(), f.mesh.bounds().hi.x() - 1.0);
}

TEST(FindRoute, HandlesHugeFiniteCoordinates) {
  const Vec2 from(0.0, 0.0);
  const Fixture f = BuildOrThrow(Scene({}), {from, Vec2(10.0, 0.0)});
  const Route route = RouteOrThrow(f.mesh, from, {1e300, -1e300});
  EXPECT_EQ(route.end, RouteEnd::kGoalOffMesh);
  EXPECT_NEAR(route.corners.back().x(), f.mesh.bounds().hi.x(), 1.0);
  EXPECT_NEAR(route.corners.back().y(), f.mesh.bounds().lo.y(), 1.0);
  EXPECT_FALSE(f.mesh.FindRoute({-1e300, 0.0}, from).ok());
  EXPECT_FALSE(f.mesh.IsOnMesh({1e300, 0.0}));
  EXPECT_FALSE(f.mesh.NearestPoint({1e300, 0.0}, 100.0).has_value());
}

TEST(FindRoute, StartBesideWallIsSnappedOntoMesh) {
  // 0.1 m from the wall: inside the band the mesh keeps clear, within the snap distance.
  const Vec2 from(7.9, 0.0), to(0.0, 0.0);
  const Fixture f = BuildOrThrow(Scene({Box("shop", {10.0, 0.0}, {4.0, 4.0})}), {from, to});
  EXPECT_FALSE(f.mesh.IsOnMesh(from));
  const Route route = RouteOrThrow(f.mesh, from, to);
  EXPECT_TRUE(route.reaches_goal);
  EXPECT_LT(route.corners.front().x(), 7.9);
  EXPECT_GT(route.corners.front().x(), 8.0 - f.mesh.config().agent_radius - 0.3);
}

TEST(FindRoute, GoalBesideWallCountsAsReached) {
  const Vec2 from(0.0, 0.0), to(7.95, 0.0);
  const Fixture f = BuildOrThrow(Scene({Box("shop", {10.0, 0.0}, {4.0, 4.0})}), {from, to});
  const Route route = RouteOrThrow(f.mesh, from, to);
  EXPECT_TRUE(route.reaches_goal);
  EXPECT_GT(route.goal_gap_m, 0.0);
  EXPECT_LE(route.goal_gap_m, f.mesh.config().snap_distance);
}

TEST(FindRoute, SameStartAndGoalIsOnePoint) {
  const Vec2 p(1.0, 2.0);
  const Fixture f = BuildOrThrow(Scene({}), {p});
  const Route route = RouteOrThrow(f.mesh, p, p);
  EXPECT_TRUE(route.reaches_goal);
  EXPECT_EQ(route.corners, std::vector<Vec2>{p});
  EXPECT_EQ(route.length_m, 0.0);
}

TEST(FindRoute, RejectsNonFinitePoints) {
  const Fixture f = BuildOrThrow(Scene({}), {Vec2(0.0, 0.0), Vec2(10.0, 0.0)});
  const Result<Route> bad_from = f.mesh.FindRoute({kNan, 0.0}, {1.0, 0.0});
  ASSERT_FALSE(bad_from.ok());
  EXPECT_EQ(bad_from.errors().front().code, ErrorCode::kInvalidValue);
  EXPECT_EQ(bad_from.errors().front().path, "from");
  const Result<Route> bad_to = f.mesh.FindRoute({0.0, 0.0}, {1.0, kInf});
  ASSERT_FALSE(bad_to.ok());
  EXPECT_EQ(bad_to.errors().front().path, "to");
  EXPECT_NE(bad_to.errors().front().message.find("finite"), std::string::npos);
}

TEST(FindRoute, RejectsStartInsidePlannedObstacle) {
  const Fixture f = BuildOrThrow(Scene({Box("shop", {10.0, 0.0}, {4.0, 4.0})}), {Vec2(0.0, 0.0)});
  const Result<Route> route = f.mesh.FindRoute({10.0, 0.5}, {0.0, 0.0});
  ASSERT_FALSE(route.ok());
  EXPECT_EQ(route.errors().front().path, "from");
  EXPECT_NE(route.errors().front().message.find("inside obstacle 'shop'"), std::string::npos)
      << route.errors().front().message;
}

TEST(FindRoute, RejectsStartOutsideBounds) {
  const Fixture f = BuildOrThrow(Scene({}), {Vec2(0.0, 0.0)});
  const Result<Route> route = f.mesh.FindRoute({50.0, 0.0}, {0.0, 0.0});
  ASSERT_FALSE(route.ok());
  EXPECT_NE(route.errors().front().message.find("outside the mesh bounds"), std::string::npos);
}

// Bit-for-bit comparison of two routes.
bool SameBits(const Route& a, const Route& b) {
  if (a.corners.size() != b.corners.size() || a.reason != b.reason || a.end != b.end) return false;
  for (std::size_t k = 0; k < a.corners.size(); ++k) {
    if (std::memcmp(a.corners[k].data(), b.corners[k].data(), 2 * sizeof(double)) != 0) {
      return false;
    }
  }
  return std::memcmp(&a.length_m, &b.length_m, sizeof(double)) == 0;
}

TEST(FindRoute, IsDeterministicAcrossBuildsThreadsAndCallers) {
  std::vector<scene::ObstacleDesc> obstacles;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      obstacles.push_back(Box("b" + std::to_string(i) + "_" + std::to_string(j),
                              {8.0 * i + 2.0 * (j % 2), 8.0 * j}, {4.0, 3.0}, 15.0 * (i + j)));
    }
  }
  const Vec2 from(-4.0, -4.0), to(46.0, 44.0);
  NavMeshConfig one_thread;
  one_thread.tile_size = 8.0;  // many tiles
  NavMeshConfig two_threads = one_thread;
  two_threads.build_threads = 2;
  const Fixture a = BuildOrThrow(Scene(obstacles), {from, to}, one_thread);
  const Fixture b = BuildOrThrow(Scene(obstacles), {from, to}, two_threads);
  const Route ra = RouteOrThrow(a.mesh, from, to);
  const Route rb = RouteOrThrow(b.mesh, from, to);
  EXPECT_TRUE(ra.reaches_goal);
  EXPECT_TRUE(SameBits(ra, rb));
  EXPECT_EQ(a.mesh.Polygons(), b.mesh.Polygons());

  std::vector<Route> parallel(4);
  std::vector<std::thread> callers;
  for (Route& r : parallel) callers.emplace_back([&]() { r = RouteOrThrow(a.mesh, from, to); });
  for (std::thread& t : callers) t.join();
  for (const Route& r : parallel) EXPECT_TRUE(SameBits(ra, r));
  EXPECT_GE(MinClearance(a.world, ra.corners), ClearanceTolerance(one_thread));
}

}  // namespace
}  // namespace tauwalk::navigation
