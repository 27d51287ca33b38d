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
  const record::RunRecord run = Simulate(scene, world, config).value();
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
  const Vec2 start = crowd->state(ActorId(0)).position;
  int steps = 0;
  while (!crowd->all_done()) {
    crowd->Step();
    ++steps;
    if (steps == 600) {
      // Ten seconds in: on its way along the street (+x), not done.
      EXPECT_GT(crowd->state(ActorId(0)).position.x(), start.x() + 8.0);
      EXPECT_GT(crowd->state(ActorId(0)).velocity.x(), 0.5);
      EXPECT_FALSE(crowd->state(ActorId(0)).done);
      // Its record so far: the footstep under way lands after now, from where the last landed.
      const record::ActorRecord& so_far = crowd->record(ActorId(0));
      ASSERT_GE(so_far.footsteps.size(), 2u);
      EXPECT_GT(so_far.footsteps.back().land_s, crowd->time_s());
      EXPECT_LE(so_far.footsteps.back().lift_s, crowd->time_s());
      EXPECT_EQ(so_far.footsteps.back().from, so_far.footsteps[so_far.footsteps.size() - 3].to);
    }
  }
  EXPECT_TRUE(crowd->state(ActorId(0)).done);
  EXPECT_NEAR(crowd->time_s(), steps * config.dt_s, 1e-9);
  record::RunRecord by_hand = crowd->TakeRecord();
  by_hand.scene_name = scene.name;
  const record::RunRecord simulated = Simulate(scene, world, config).value();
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
  EXPECT_EQ(Fnv1a(one), 0x03ecfaefa65a7a46ULL) << "new hash: 0x" << std::hex << Fnv1a(one);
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

// A crowd that keeps only the last steps of its actors walks exactly as one that keeps them all:
// every actor is where it would be at every step, and what it keeps is the tail of the whole
// record, crossings and all, numbered as in the whole walk.
TEST(CrowdTest, ABoundedHistoryWalksTheSameAndKeepsTheLastSteps) {
  const scene::SceneDesc scene = CanonicalCrowd();
  const world::World world(scene);
  SimConfig whole_config;
  whole_config.max_time_s = 20.0;
  SimConfig bounded_config = whole_config;
  bounded_config.history_steps = kShortestHistorySteps;
  Result<Crowd> whole = Crowd::Create(scene, world, whole_config);
  Result<Crowd> bounded = Crowd::Create(scene, world, bounded_config);
  ASSERT_TRUE(whole.ok());
  ASSERT_TRUE(bounded.ok());
  while (!whole->all_done()) {
    whole->Step();
    bounded->Step();
    for (std::uint32_t i = 0; i < whole->size(); ++i) {
      ASSERT_EQ(bounded->state(ActorId(i)).position, whole->state(ActorId(i)).position)
          << "actor " << i << " at " << whole->time_s() << " s";
      ASSERT_LE(bounded->record(ActorId(i)).footsteps.size(), 2u * kShortestHistorySteps + 8);
    }
  }
  EXPECT_TRUE(bounded->all_done());
  const record::RunRecord all = whole->TakeRecord();
  const record::RunRecord kept = bounded->TakeRecord();
  int crossings_kept = 0;
  int actors_with_history_let_go = 0;
  for (std::size_t i = 0; i < all.actors.size(); ++i) {
    const record::ActorRecord& a = all.actors[i];
    const record::ActorRecord& b = kept.actors[i];
    SCOPED_TRACE(a.name);
    EXPECT_EQ(a.first_footstep, 0);
    ASSERT_LE(b.footsteps.size(), 2u * kShortestHistorySteps);
    ASSERT_EQ(static_cast<std::size_t>(b.first_footstep) + b.footsteps.size(), a.footsteps.size());
    if (b.first_footstep > 0) ++actors_with_history_let_go;
    for (std::size_t k = 0; k < b.footsteps.size(); ++k) {
      EXPECT_EQ(b.footsteps[k].to, a.footsteps[static_cast<std::size_t>(b.first_footstep) + k].to);
    }
    EXPECT_LE(b.root.size(), a.root.size());
    EXPECT_EQ(b.root.back().position, a.root.back().position);
    EXPECT_EQ(b.reached_goal, a.reached_goal);
    ASSERT_LE(b.crossings.size(), a.crossings.size());
    const std::size_t skipped = a.crossings.size() - b.crossings.size();
    for (std::size_t k = 0; k < b.crossings.size(); ++k) {
      EXPECT_EQ(b.crossings[k].lead_step, a.crossings[skipped + k].lead_step);
      EXPECT_EQ(b.crossings[k].trail_step, a.crossings[skipped + k].trail_step);
      EXPECT_EQ(b.crossings[k].lead_clearance_m, a.crossings[skipped + k].lead_clearance_m);
      ++crossings_kept;
    }
  }
  // The run is long enough for the history to be let go, and has crossings to check.
  EXPECT_GT(actors_with_history_let_go, 100);
  EXPECT_GT(crossings_kept, 0);
}

TEST(CrowdTest, RefusesAHistoryTooShortToReadCrossingsFrom) {
  const scene::SceneDesc scene = scene::StreetScene();
  const world::World world(scene);
  SimConfig config;
  config.history_steps = kShortestHistorySteps - 1;
  const Result<Crowd> crowd = Crowd::Create(scene, world, config);
  ASSERT_FALSE(crowd.ok());
  EXPECT_EQ(crowd.errors()[0].path, "history_steps");
}

}  // namespace
}  // namespace tauwalk::sim
