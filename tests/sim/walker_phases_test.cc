// The walker's phase machine as the crowd's owner sees it, step by step through Crowd: standing
// until its start time, then walking; out of time, it stops where it is and is done.
#include <gtest/gtest.h>

#include "support/obstacles.h"
#include "tauwalk/sim/crowd.h"

namespace tauwalk::sim {
namespace {

using test_support::OpenGround;

// Steps `crowd` until its time reaches `t` (or everyone is done).
void StepUntil(Crowd& crowd, double t) {
  while (crowd.time_s() < t - 1e-9 && !crowd.all_done()) crowd.Step();
}

TEST(WalkerPhases, AWalkerWithAStartTimeStandsAtItsStartUntilThen) {
  // ActorDesc::start_time: before it the actor stands at its start, not moving, not done, with no
  // footstep planned; from it on it walks.
  scene::SceneDesc s = OpenGround({10.0, 0.0});
  s.actors[0].start = {1.0, 2.0};
  s.actors[0].start_time = 2.0;
  const world::World world(s);
  Result<Crowd> crowd = Crowd::Create(s, world, SimConfig{});
  ASSERT_TRUE(crowd.ok());
  const ActorId walker(0);
  for (const double t : {0.5, 1.0, 1.95}) {
    StepUntil(crowd.value(), t);
    const ActorState state = crowd->state(walker);
    EXPECT_EQ(state.position, s.actors[0].start) << "at " << t;
    EXPECT_EQ(state.velocity, Vec2::Zero()) << "at " << t;
    EXPECT_FALSE(state.done) << "at " << t;
    EXPECT_TRUE(crowd->record(walker).footsteps.empty()) << "at " << t;
  }
  StepUntil(crowd.value(), 3.0);
  const record::ActorRecord& so_far = crowd->record(walker);
  ASSERT_FALSE(so_far.footsteps.empty());
  EXPECT_GE(so_far.footsteps.front().lift_s, s.actors[0].start_time);
  EXPECT_GT(crowd->state(walker).position.x(), s.actors[0].start.x());
}

TEST(WalkerPhases, OutOfTimeItStopsWhereItIsAndIsDone) {
  // SimConfig::max_time_s: the first step planned from then on is not taken; the walk ends there,
  // short of the goal, for the time limit (not blocked, not unreachable).
  const scene::SceneDesc s = OpenGround({30.0, 0.0});
  const world::World world(s);
  SimConfig config;
  config.max_time_s = 3.0;
  Result<Crowd> crowd = Crowd::Create(s, world, config);
  ASSERT_TRUE(crowd.ok());
  StepUntil(crowd.value(), 10.0);
  ASSERT_TRUE(crowd->all_done());
  const record::RunRecord run = crowd->TakeRecord();
  const record::ActorRecord& a = run.actors[0];
  EXPECT_EQ(a.end_reason, record::EndReason::kTimeLimit);
  EXPECT_FALSE(a.reached_goal);
  // It ends at the footfall that came at or after the limit, within a step of it.
  EXPECT_GE(a.time_s, config.max_time_s);
  EXPECT_LE(a.time_s, config.max_time_s + a.body.step_time * 1.5);
  // Standing where it got to, on its way.
  ASSERT_FALSE(a.root.empty());
  EXPECT_EQ(a.root.back().speed, 0.0);
  EXPECT_GT(a.root.back().position.x(), 2.0);
  EXPECT_LT(a.root.back().position.x(), 30.0 - 5.0);
  for (const record::Footstep& f : a.footsteps) EXPECT_LE(f.lift_s, a.time_s);
}

}  // namespace
}  // namespace tauwalk::sim
