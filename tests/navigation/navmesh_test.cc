// Building the mesh: its config, its inputs, what it covers and the point queries.
#include "tauwalk/navigation/navmesh.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "navigation/navigation_test_util.h"

namespace tauwalk::navigation {
namespace {

using test_support::Box;
using test_support::Disc;
using test_support::Scene;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

bool HasErrorAt(const std::vector<Error>& errors, const std::string& path) {
  for (const Error& e : errors) {
    if (e.path == path && e.code == ErrorCode::kInvalidValue) return true;
  }
  return false;
}

TEST(NavMeshConfig, DefaultsAreValid) { EXPECT_TRUE(ValidateConfig(NavMeshConfig{}).ok()); }

TEST(NavMeshConfig, RejectsOutOfRangeFieldsByName) {
  NavMeshConfig c;
  c.agent_radius = kNan;
  c.cell_size = 0.0;
  c.margin = -1.0;
  c.snap_distance = std::numeric_limits<double>::infinity();
  c.build_threads = -2;
  const Status s = ValidateConfig(c);
  ASSERT_FALSE(s.ok());
  for (const char* field :
       {"agent_radius", "cell_size", "margin", "snap_distance", "build_threads"}) {
    EXPECT_TRUE(HasErrorAt(s.errors(), field)) << field;
  }
  EXPECT_FALSE(HasErrorAt(s.errors(), "tile_size"));
}

TEST(NavMeshConfig, RejectsCellCountsRecastCannotTake) {
  NavMeshConfig radius_too_wide;
  radius_too_wide.agent_radius = 5.0;
  radius_too_wide.cell_size = 0.05;  // 100 cells of erosion
  EXPECT_TRUE(HasErrorAt(ValidateConfig(radius_too_wide).errors(), "agent_radius"));
  NavMeshConfig tile_too_small;
  tile_too_small.tile_size = 1.0;  // 10 cells
  EXPECT_TRUE(HasErrorAt(ValidateConfig(tile_too_small).errors(), "tile_size"));
}

TEST(NavMeshBuild, RejectsBadConfig) {
  const world::World world(Scene({}));
  NavMeshConfig c;
  c.agent_radius = -0.3;
  const std::vector<Vec2> points = {Vec2(0.0, 0.0)};
  const Result<NavMesh> mesh = NavMesh::Build(world, points, c);
  ASSERT_FALSE(mesh.ok());
  EXPECT_TRUE(HasErrorAt(mesh.errors(), "agent_radius"));
}

TEST(NavMeshBuild, RejectsNonFinitePointsOfInterest) {
  const world::World world(Scene({}));
  const std::vector<Vec2> points = {Vec2(0.0, 0.0), Vec2(kNan, 1.0)};
  const Result<NavMesh> mesh = NavMesh::Build(world, points);
  ASSERT_FALSE(mesh.ok());
  EXPECT_TRUE(HasErrorAt(mesh.errors(), "points_of_interest/1"));
  EXPECT_NE(mesh.errors().front().message.find("finite"), std::string::npos);
}

TEST(NavMeshBuild, RejectsNothingToCover) {
  const world::World world(Scene({}));
  const Result<NavMesh> mesh = NavMesh::Build(world, {});
  ASSERT_FALSE(mesh.ok());
  EXPECT_NE(mesh.errors().front().message.find("nothing"), std::string::npos);
}

TEST(NavMeshBuild, RejectsAreaTooLargeForTheCells) {
  const world::World world(Scene({}));
  const std::vector<Vec2> points = {Vec2(-1e9, 0.0), Vec2(1e9, 0.0)};
  const Result<NavMesh> mesh = NavMesh::Build(world, points);
  ASSERT_FALSE(mesh.ok());
  EXPECT_NE(mesh.errors().front().message.find("tiles"), std::string::npos);
}

TEST(NavMeshBuild, CoversObstaclesAndPointsWithTheMargin) {
  const world::World world(Scene({Box("shop", {10.0, 6.0}, {12.0, 4.0}),
                                  Disc("post", {-3.0, 1.0}, 0.1)}));  // unplanned, still covered
  const std::vector<Vec2> points = {Vec2(0.0, -5.0), Vec2(25.0, 0.0)};
  NavMeshConfig c;
  c.margin = 1.5;
  const Result<NavMesh> mesh = NavMesh::Build(world, points, c);
  ASSERT_TRUE(mesh.ok()) << mesh.errors().front().ToString();
  const Bounds& b = mesh->bounds();
  EXPECT_DOUBLE_EQ(b.lo.x(), -3.1 - 1.5);
  EXPECT_DOUBLE_EQ(b.lo.y(), -5.0 - 1.5);
  EXPECT_GE(b.hi.x(), 25.0 + 1.5);
  EXPECT_LT(b.hi.x(), 25.0 + 1.5 + c.cell_size);
  EXPECT_GE(b.hi.y(), 8.0 + 1.5);
  EXPECT_EQ(mesh->stats().planned_obstacles, 1);
  EXPECT_GT(mesh->stats().polygons, 0);
  EXPECT_EQ(mesh->config().margin, 1.5);
}

TEST(NavMeshQueries, OnMeshAwayFromObstaclesOnly) {
  const world::World world(Scene({Box("shop", {10.0, 0.0}, {4.0, 4.0})}));
  const std::vector<Vec2> points = {Vec2(0.0, 0.0), Vec2(20.0, 0.0)};
  const Result<NavMesh> mesh = NavMesh::Build(world, points);
  ASSERT_TRUE(mesh.ok());
  EXPECT_TRUE(mesh->IsOnMesh({0.0, 0.0}));
  EXPECT_TRUE(mesh->IsOnMesh({7.5, 0.0}));    // 0.5 m from the wall
  EXPECT_FALSE(mesh->IsOnMesh({7.9, 0.0}));   // within the agent radius of it
  EXPECT_FALSE(mesh->IsOnMesh({10.0, 0.0}));  // inside
  EXPECT_FALSE(mesh->IsOnMesh({100.0, 0.0}));
  EXPECT_FALSE(mesh->IsOnMesh({kNan, 0.0}));

  const std::optional<Vec2> near_wall = mesh->NearestPoint({7.9, 0.5}, 1.0);
  ASSERT_TRUE(near_wall.has_value());
  EXPECT_NEAR(near_wall->x(), 8.0 - mesh->config().agent_radius, 2.0 * mesh->config().cell_size);
  EXPECT_NEAR(near_wall->y(), 0.5, 0.05);
  EXPECT_FALSE(mesh->NearestPoint({10.0, 0.0}, 1.0).has_value());  // 2 m + r from the mesh
  EXPECT_EQ(mesh->NearestPoint({1.0, 1.0}, 0.0), Vec2(1.0, 1.0));
}

TEST(NavMeshQueries, PolygonsWindCounterClockwiseAndAvoidTheObstacle) {
  const world::World world(Scene({Box("shop", {10.0, 0.0}, {4.0, 4.0})}));
  const std::vector<Vec2> points = {Vec2(0.0, 0.0), Vec2(20.0, 0.0)};
  const Result<NavMesh> mesh = NavMesh::Build(world, points);
  ASSERT_TRUE(mesh.ok());
  const std::vector<std::vector<Vec2>> polygons = mesh->Polygons();
  EXPECT_EQ(int(polygons.size()), mesh->stats().polygons);
  const double tolerance = mesh->config().agent_radius - mesh->config().cell_size;
  for (const std::vector<Vec2>& polygon : polygons) {
    EXPECT_GE(polygon.size(), 3u);
    // Counter-clockwise seen from above (+y): x to the right, -z up the page, so the signed area
    // in (x, z) is negative.
    double twice_area = 0.0;
    for (std::size_t k = 0; k < polygon.size(); ++k) {
      const Vec2& a = polygon[k];
      const Vec2& b = polygon[(k + 1) % polygon.size()];
      twice_area += a.x() * b.y() - b.x() * a.y();
    }
    EXPECT_LT(twice_area, 0.0);
    for (const Vec2& v : polygon) {
      EXPECT_GE(world::DistanceTo(world.obstacles()[0], v), tolerance) << v.transpose();
    }
  }
}

TEST(NavMeshBuild, IsMovable) {
  const world::World world(Scene({}));
  const std::vector<Vec2> points = {Vec2(0.0, 0.0), Vec2(5.0, 0.0)};
  Result<NavMesh> built = NavMesh::Build(world, points);
  ASSERT_TRUE(built.ok());
  NavMesh mesh = std::move(built).value();
  NavMesh other = std::move(mesh);
  EXPECT_TRUE(other.IsOnMesh({2.0, 0.0}));
}

}  // namespace
}  // namespace tauwalk::navigation
