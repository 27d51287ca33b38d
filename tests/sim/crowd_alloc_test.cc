// The frame loop allocates nothing once a crowd is under way: every operator new of this test
// program is counted (a program of its own, as it replaces the global allocation functions).
#include <gtest/gtest.h>

#include <string>

#include "support/counting_allocator.h"
#include "tauwalk/scene/builtin_scenes.h"
#include "tauwalk/sim/crowd.h"
#include "tauwalk/world/world.h"

namespace tauwalk::sim {
namespace {

// A block of 200 walkers, 2 m apart, walking 60 m the same way through a field of boxes their
// routes wind round: each keeps clear of the boxes and of those beside, ahead and behind, as its
// route crosses theirs.
scene::SceneDesc BlockThroughBoxes() {
  scene::SceneDesc s;
  s.name = "block";
  for (int i = 0; i < 20; ++i) {
    scene::ObstacleDesc box;
    box.id = "box_" + std::to_string(i);
    box.shape = scene::Shape::kBox;
    box.center = Vec2(30.0 + 3.0 * (i % 5) + (i / 5) % 2 * 1.5, -2.0 + 6.0 * (i / 5));
    box.size = Vec2(1.0, 1.0);
    box.height = 2.0;
    s.obstacles.push_back(box);
  }
  for (int i = 0; i < 200; ++i) {
    scene::ActorDesc a;
    a.id = "a" + std::to_string(i);
    a.start = Vec2(2.0 * (i % 10), 2.0 * (i / 10) - 10.0);
    a.goal = a.start + Vec2(60.0 + 5.0, 0.0);
    s.actors.push_back(a);
  }
  return s;
}

// 200 walkers crossing a 50 m square among 40 boxes and 60 low things to step over.
scene::SceneDesc SquareWithLowObstacles() {
  scene::CrowdGridSpec spec;
  spec.actors = 200;
  spec.boxes = 40;
  spec.low_obstacles = 60;
  spec.size_m = 50.0;
  spec.trip_m = 25.0;
  return scene::CrowdGridScene(spec);
}

struct Counted {
  long allocations = 0;            // Over the steps counted.
  long allocations_in_warmup = 0;  // Over the setting off before them.
  std::size_t crossings = 0;       // Obstacles stepped over in all (kept in the record).
};

Counted AllocationsOverSteps(const scene::SceneDesc& scene, int threads, int warmup_steps,
                             int steps, int history_steps = 0) {
  const world::World world(scene);
  SimConfig config;
  config.threads = threads;
  config.history_steps = history_steps;
  Result<Crowd> crowd = Crowd::Create(scene, world, config);
  EXPECT_TRUE(crowd.ok());
  Counted counted;
  const long before_warmup = test_support::AllocationsSoFar();
  for (int i = 0; i < warmup_steps; ++i) crowd->Step();
  counted.allocations_in_warmup = test_support::AllocationsSoFar() - before_warmup;
  const long before = test_support::AllocationsSoFar();
  for (int i = 0; i < steps; ++i) crowd->Step();
  counted.allocations = test_support::AllocationsSoFar() - before;
  for (const record::ActorRecord& a : crowd->TakeRecord().actors) counted.crossings += a.crossings.size();
  return counted;
}

TEST(CrowdAllocations, NoneOnceTheCrowdIsUnderWay) {
  for (const int threads : {1, 2}) {
    // Two seconds of setting off (buffers reach their size), then ten seconds of walking among
    // each other and the boxes.
    const Counted c = AllocationsOverSteps(BlockThroughBoxes(), threads, 120, 600);
    EXPECT_EQ(c.allocations, 0) << threads << " thread(s); " << c.allocations_in_warmup
                                << " while setting off";
  }
}

// Keeping only the last steps, the record lets the older ones go within what it reserved: no
// allocation either, over the whole walk (45 s), through many times the history kept, and the
// routes planned anew on the way.
TEST(CrowdAllocations, NoneWithABoundedHistoryOverTheWholeWalk) {
  const Counted c = AllocationsOverSteps(BlockThroughBoxes(), 1, 120, 2700, 16);
  EXPECT_EQ(c.allocations, 0) << c.allocations_in_warmup << " while setting off";
}

// Nor while stepping over things: perceiving them, deciding (the reason in words included) and
// planning the crossing steps.
TEST(CrowdAllocations, NoneWhileSteppingOverLowObstacles) {
  for (const int threads : {1, 2}) {
    const Counted c = AllocationsOverSteps(SquareWithLowObstacles(), threads, 120, 1800, 16);
    EXPECT_EQ(c.allocations, 0) << threads << " thread(s); " << c.allocations_in_warmup
                                << " while setting off";
    EXPECT_GT(c.crossings, 0u);  // There was stepping over to count.
  }
}

}  // namespace
}  // namespace tauwalk::sim
