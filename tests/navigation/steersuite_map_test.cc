// The SteerSuite Dragon Age map brc100d (1948 boxes over 512 m x 492 m): the mesh builds and the
// single agent's route crosses it, keeping clear of every box. Timings are in bench/.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "navigation/navigation_test_util.h"
#include "support/external_data.h"
#include "tauwalk/navigation/navmesh.h"
#include "tauwalk/scene/steersuite_loader.h"

namespace tauwalk::navigation {
namespace {

TEST(SteerSuiteMap, Brc100dRouteCrossesTheMapClearOfEveryBox) {
  const std::string file = test_support::SteerSuiteCase("dragon_age/brc100d-1Agent.xml").string();
  if (!std::filesystem::exists(file)) GTEST_SKIP() << test_support::NoSteerSuiteCases();
  const Result<scene::SceneDesc> map = scene::LoadSteerSuiteFile(file);
  ASSERT_TRUE(map.ok()) << map.errors().front().ToString();
  ASSERT_EQ(map->obstacles.size(), 1948u);
  ASSERT_EQ(map->actors.size(), 1u);
  const world::World world(map.value());
  const Vec2 start = map->actors[0].start;
  const Vec2 goal = map->actors[0].goal;
  const std::vector<Vec2> points = {start, goal};

  const Result<NavMesh> mesh = NavMesh::Build(world, points);
  ASSERT_TRUE(mesh.ok()) << mesh.errors().front().ToString();
  EXPECT_EQ(mesh->stats().planned_obstacles, 1948);
  EXPECT_LT(mesh->stats().tiles_built, mesh->stats().tiles_x * mesh->stats().tiles_z);

  const Result<Route> route = mesh->FindRoute(start, goal);
  ASSERT_TRUE(route.ok()) << route.errors().front().ToString();
  EXPECT_TRUE(route->reaches_goal) << route->reason;
  EXPECT_EQ(route->corners.front(), start);
  EXPECT_EQ(route->corners.back(), goal);
  EXPECT_GT(route->length_m, (goal - start).norm());
  const NavMeshConfig& c = mesh->config();
  EXPECT_GE(test_support::MinClearance(world, route->corners, 0.02), c.agent_radius - c.cell_size);
}

}  // namespace
}  // namespace tauwalk::navigation
