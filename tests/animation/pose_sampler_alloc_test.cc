// Posing a frame allocates nothing once the Pose has its joints: every operator new of this test
// program is counted (a program of its own, as it replaces the global allocation functions).
#include <gtest/gtest.h>

#include <memory>

#include "support/counting_allocator.h"
#include "tauwalk/animation/pose_synthesis.h"
#include "tauwalk/animation/skeleton.h"
#include "tauwalk/scene/builtin_scenes.h"
#include "tauwalk/sim/simulation.h"

namespace tauwalk::animation {
namespace {

TEST(PoseSamplerAllocations, NoneOncePoseHasItsJoints) {
  const scene::SceneDesc scene = scene::StreetScene();
  const world::World world(scene);
  const record::ActorRecord actor = sim::Simulate(scene, world).value().actors.front();
  const Skeleton skeleton = MakeSkeleton(actor.body);
  PoseSampler sampler(actor, skeleton, world);
  ASSERT_GT(sampler.frame_count(), 100);
  Pose pose;
  sampler.SampleFrame(0, &pose);  // sizes pose.rotations: the one allocation
  const long before = test_support::AllocationsSoFar();
  // Frame after frame (the game's loop), times between frames, and jumps back and forth.
  for (int i = 0; i < sampler.frame_count(); ++i) sampler.SampleFrame(i, &pose);
  for (int i = 0; i < sampler.frame_count(); i += 3) {
    sampler.SampleAt((i + 0.37) / sampler.fps(), &pose);
  }
  for (int i = sampler.frame_count() - 1; i >= 0; i -= 11) sampler.SampleFrame(i, &pose);
  EXPECT_EQ(test_support::AllocationsSoFar() - before, 0);
}

}  // namespace
}  // namespace tauwalk::animation
