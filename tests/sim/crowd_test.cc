#include "tauwalk/sim/crowd.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "tauwalk/eval/metrics.h"
#include "tauwalk/io/trace_json.h"
#include "tauwalk/scene/builtin_scenes.h"
#include "tauwalk/sim/simulation.h"

namespace tauwalk::sim {
namespace {

// The canonical crowd: 200 actors crossing a 50 m square among 40 boxes and 20 low obstacles,
// 20 s of it.
scene::SceneDesc CanonicalCrowd() {
  scene::CrowdGridSpec spec;
  spec.actors = 200;
  spec.boxes = 40;
  spec.low_obstacles = 20;
  spec.size_m = 50.0;
  spec.trip_m = 25.0;
  return scene::CrowdGridScene(spec);
}

std::string TraceOf(const scene::SceneDesc& scene, int threads) {
  const world::World world(scene);
  SimConfig config;
  config.max_time_s = 20.0;
  config.threads = threads;
  const RunRecord run = Simulate(scene, world, config).value();
  return io::TraceToJson(world, run, eval::Evaluate(world, run));
}

std::uint64_t Fnv1a(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

TEST(CrowdTest, SteppedByHandItGivesWhatSimulateGives) {
  const scene::SceneDesc scene = scene::StreetScene();
  const world::World world(scene);
  const SimConfig config;
  Result<Crowd> crowd = Crowd::Create(scene, world, config);
  ASSERT_TRUE(crowd.ok());
  EXPECT_EQ(crowd->size(), 1u);
  const Vec2 start = crowd->state(0).position;
  int steps = 0;
  while (!crowd->all_done()) {
    crowd->Step();
    ++steps;
    if (steps == 600) {
      // Ten seconds in: on its way along the street (+x), not done.
      EXPECT_GT(crowd->state(0).position.x(), start.x() + 8.0);
      EXPECT_GT(crowd->state(0).velocity.x(), 0.5);
      EXPECT_FALSE(crowd->state(0).done);
    }
  }
  EXPECT_TRUE(crowd->state(0).done);
  EXPECT_NEAR(crowd->time_s(), steps * config.dt_s, 1e-9);
  RunRecord by_hand = crowd->TakeRecord();
  by_hand.scene_name = scene.name;
  const RunRecord simulated = Simulate(scene, world, config).value();
  EXPECT_EQ(io::TraceToJson(world, by_hand, eval::Evaluate(world, by_hand)),
            io::TraceToJson(world, simulated, eval::Evaluate(world, simulated)));
}

TEST(CrowdTest, TheSameBytesOnOneTwoAndThreeThreads) {
  const scene::SceneDesc scene = CanonicalCrowd();
  const std::string one = TraceOf(scene, 1);
  EXPECT_EQ(TraceOf(scene, 2), one);
  EXPECT_EQ(TraceOf(scene, 3), one);
  // The golden hash of the canonical run: a change to it is a change of behaviour, to be made on
  // purpose (the failure prints the new value).
  EXPECT_EQ(Fnv1a(one), 0x39000d23f60cc896ULL) << "new hash: 0x" << std::hex << Fnv1a(one);
}

TEST(CrowdTest, RefusesAThreadCountOutOfRange) {
  const scene::SceneDesc scene = scene::StreetScene();
  const world::World world(scene);
  SimConfig config;
  config.threads = -1;
  const Result<Crowd> crowd = Crowd::Create(scene, world, config);
  ASSERT_FALSE(crowd.ok());
  EXPECT_EQ(crowd.errors()[0].path, "threads");
}

}  // namespace
}  // namespace tauwalk::sim
