#include "tauwalk/world/world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "support/obstacles.h"

namespace tauwalk::world {
namespace {

constexpr std::uint32_t kRandomSeed = 0x7a0;
constexpr int kRandomObstacles = 500;
constexpr int kRandomQueries = 400;

scene::ObstacleDesc BoxDesc(std::string id, Vec2 center, Vec2 size, double yaw_deg = 0.0) {
  return test_support::BoxObstacle(std::move(id), center, size, 1.0, yaw_deg);
}

scene::ObstacleDesc DiscDesc(std::string id, Vec2 center, double radius) {
  return test_support::CylinderObstacle(std::move(id), center, radius, 1.0);
}

// The kerbside scene of DESIGN.md.
scene::SceneDesc Kerbside() {
  scene::SceneDesc s;
  s.name = "kerbside";
  s.obstacles = {BoxDesc("shop", {10, 6}, {12, 4}), DiscDesc("post", {6, 1.2}, 0.08),
                 DiscDesc("can", {9, 0.1}, 0.035), BoxDesc("rail", {14, 0}, {0.06, 2.0}, 20)};
  return s;
}

// Buildings, cars, posts and cans scattered over a 100 m square, a few of them far larger.
scene::SceneDesc RandomScene() {
  std::mt19937 rng(kRandomSeed);
  std::uniform_real_distribution<double> coord(0.0, 100.0);
  std::uniform_real_distribution<double> small(0.03, 1.5);
  std::uniform_real_distribution<double> large(2.0, 15.0);
  std::uniform_real_distribution<double> yaw(-180.0, 180.0);
  std::uniform_int_distribution<int> kind(0, 9);
  scene::SceneDesc s;
  for (int i = 0; i < kRandomObstacles; ++i) {
    const std::string id = "ob" + std::to_string(i);
    const Vec2 c(coord(rng), coord(rng));
    const int k = kind(rng);
    if (k < 4) {
      s.obstacles.push_back(DiscDesc(id, c, 0.5 * small(rng)));
    } else if (k < 8) {
      s.obstacles.push_back(BoxDesc(id, c, {small(rng), small(rng)}, yaw(rng)));
    } else {
      s.obstacles.push_back(BoxDesc(id, c, {large(rng), large(rng)}, yaw(rng)));
    }
  }
  return s;
}

bool SortedUnique(const std::vector<ObstacleId>& ids) {
  return std::adjacent_find(ids.begin(), ids.end(),
                            [](ObstacleId a, ObstacleId b) { return !(a < b); }) == ids.end();
}

TEST(WorldTest, IdsAreIndicesInSceneOrder) {
  const World world(Kerbside());
  ASSERT_EQ(world.obstacles().size(), 4u);
  for (std::uint32_t i = 0; i < 4; ++i) {
    EXPECT_EQ(world.obstacles()[i].id, ObstacleId(i));
    EXPECT_EQ(&world.obstacle(ObstacleId(i)), &world.obstacles()[i]);
  }
  EXPECT_EQ(world.obstacle(ObstacleId(3)).name, "rail");
  EXPECT_TRUE(world.obstacle(ObstacleId(0)).planned);
  EXPECT_FALSE(world.obstacle(ObstacleId(1)).planned);
}

TEST(WorldTest, FindReturnsIdByName) {
  const World world(Kerbside());
  EXPECT_EQ(world.Find("shop"), ObstacleId(0));
  EXPECT_EQ(world.Find("post"), ObstacleId(1));
  EXPECT_EQ(world.Find("can"), ObstacleId(2));
  EXPECT_EQ(world.Find("rail"), ObstacleId(3));
  EXPECT_FALSE(world.Find("lamp").valid());
  EXPECT_FALSE(world.Find("").valid());
  EXPECT_FALSE(world.Find("sho").valid());
}

TEST(WorldTest, FindOnRandomWorld) {
  const World world(RandomScene());
  for (std::uint32_t i = 0; i < kRandomObstacles; i += 37) {
    EXPECT_EQ(world.Find("ob" + std::to_string(i)), ObstacleId(i));
  }
}

TEST(WorldDeathTest, ObstacleWithInvalidIdAsserts) {
  const World world(Kerbside());
  EXPECT_DEATH((void)world.obstacle(ObstacleId()), "");
  EXPECT_DEATH((void)world.obstacle(ObstacleId(4)), "");
}

TEST(WorldTest, EmptyWorldQueriesNothing) {
  const World world(scene::SceneDesc{});
  EXPECT_TRUE(world.obstacles().empty());
  EXPECT_FALSE(world.Find("x").valid());
  std::vector<ObstacleId> out = {ObstacleId(3)};
  world.QueryDisc({0, 0}, 100.0, out);
  EXPECT_TRUE(out.empty());
}

TEST(WorldTest, QueryDiscFindsNearbyObstaclesAndClearsOutput) {
  const World world(Kerbside());
  std::vector<ObstacleId> out = {ObstacleId(99)};
  world.QueryDisc({9.0, 0.0}, 0.2, out);
  EXPECT_EQ(out, std::vector<ObstacleId>{ObstacleId(2)});
  world.QueryDisc({9.0, 0.0}, 20.0, out);
  EXPECT_EQ(out,
            (std::vector<ObstacleId>{ObstacleId(0), ObstacleId(1), ObstacleId(2), ObstacleId(3)}));
  // Far outside the grid.
  world.QueryDisc({-500.0, 300.0}, 1.0, out);
  EXPECT_TRUE(out.empty());
  // A zero radius at a footprint point.
  world.QueryDisc({6.0, 1.2}, 0.0, out);
  EXPECT_EQ(out, std::vector<ObstacleId>{ObstacleId(1)});
}

TEST(WorldTest, QueryDiscIsSupersetOfBruteForceOnRandomWorld) {
  const World world(RandomScene());
  std::mt19937 rng(kRandomSeed + 1);
  std::uniform_real_distribution<double> coord(-10.0, 110.0);
  std::uniform_real_distribution<double> radius(0.0, 12.0);
  std::vector<ObstacleId> out;
  std::size_t total_found = 0;
  for (int q = 0; q < kRandomQueries; ++q) {
    const Vec2 c(coord(rng), coord(rng));
    const double r = q % 10 == 0 ? 0.0 : radius(rng);
    world.QueryDisc(c, r, out);
    ASSERT_TRUE(SortedUnique(out));
    for (const Obstacle& o : world.obstacles()) {
      if (DistanceTo(o, c) <= r) {
        EXPECT_TRUE(std::binary_search(out.begin(), out.end(), o.id))
            << "query " << q << " missed " << o.name;
        ++total_found;
      }
    }
    // Candidates are local: a bounding box that meets the query square lies within this reach.
    for (const ObstacleId id : out) {
      const Obstacle& o = world.obstacle(id);
      EXPECT_LE(DistanceTo(o, c), std::sqrt(2.0) * (r + 2.0 * o.BoundingRadius()) + 1e-9);
    }
  }
  EXPECT_GT(total_found, std::size_t(kRandomQueries));  // the queries do find things
}

TEST(WorldTest, HugeWorldStillAnswersQueries) {
  // 20,000 km across: the grid must grow its cells rather than allocate ~2.5e13 of them.
  scene::SceneDesc s;
  s.obstacles = {DiscDesc("west", {-1e7, 0.0}, 0.5), DiscDesc("east", {1e7, 1e7}, 0.5),
                 BoxDesc("mid", {0.0, 0.0}, {2.0, 2.0})};
  const World world(s);
  std::vector<ObstacleId> out;
  world.QueryDisc({-1e7, 0.0}, 1.0, out);
  EXPECT_EQ(out, std::vector<ObstacleId>{ObstacleId(0)});
  world.QueryDisc({1e7, 1e7}, 1.0, out);
  EXPECT_EQ(out, std::vector<ObstacleId>{ObstacleId(1)});
  world.QueryDisc({0.5, 0.5}, 0.1, out);
  EXPECT_EQ(out, std::vector<ObstacleId>{ObstacleId(2)});
}

TEST(WorldTest, ConcurrentQueriesMatchSerialResults) {
  const World world(RandomScene());
  std::vector<Vec2> centers;
  std::mt19937 rng(kRandomSeed + 2);
  std::uniform_real_distribution<double> coord(0.0, 100.0);
  for (int i = 0; i < 200; ++i) centers.emplace_back(coord(rng), coord(rng));
  constexpr double kRadius = 6.0;
  std::vector<std::vector<ObstacleId>> serial(centers.size());
  for (std::size_t i = 0; i < centers.size(); ++i) world.QueryDisc(centers[i], kRadius, serial[i]);

  constexpr int kThreads = 4;
  std::vector<std::vector<std::vector<ObstacleId>>> parallel(
      kThreads, std::vector<std::vector<ObstacleId>>(centers.size()));
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      for (int rep = 0; rep < 5; ++rep) {
        for (std::size_t i = 0; i < centers.size(); ++i) {
          world.QueryDisc(centers[i], kRadius, parallel[t][i]);
        }
      }
    });
  }
  for (std::thread& th : threads) th.join();
  for (int t = 0; t < kThreads; ++t) EXPECT_EQ(parallel[t], serial);
}

}  // namespace
}  // namespace tauwalk::world
