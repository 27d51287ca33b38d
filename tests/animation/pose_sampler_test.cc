// The frame-at-a-time sampler is SynthesizeClip's implementation: any frame, sampled in any order,
// is the clip's frame bit for bit; between frames it lies between them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <memory>
#include <vector>

#include "tauwalk/animation/pose_synthesis.h"
#include "tauwalk/animation/skeleton.h"
#include "tauwalk/body/body.h"
#include "tauwalk/scene/builtin_scenes.h"
#include "tauwalk/sim/simulation.h"

namespace tauwalk::animation {
namespace {

// Halfway between two frames the root is within this of the chord between them: its path curves
// and its sway and bob turn back between frames (2.1 mm at most on the street, where it stops).
// [m]
constexpr double kMidFrameRootToleranceM = 0.003;
// Halfway between two frames a joint is no farther than this beyond the rotation between them
// from either. Not zero: a sample between frames is the pose at its own time, not a blend of the
// frames, and a joint whose motion turns back between them (the foot, reaching its steepest just
// after toe-off) is farther from both than they are from each other: 4.3 deg at most on the
// street. [rad]
constexpr double kMidFrameSlackRad = 0.1;
// Samples a thousandth of a frame from a frame, and how close to it they are: the root moves
// about 23 um in that time at 1.4 m/s, the fastest-turning joint about 0.9 mrad on the street
// (ten times less at a ten-thousandth: motion, not a jump).
constexpr double kNearFrameOffset = 1e-3;                // [frames]
constexpr double kNearFrameRootToleranceM = 1e-4;        // [m]
constexpr double kNearFrameRotationToleranceRad = 2e-3;  // [rad]

struct Walk {
  scene::SceneDesc scene;
  std::unique_ptr<world::World> world;
  record::ActorRecord actor;
  Skeleton skeleton;
};

Walk StreetWalker() {
  Walk w;
  w.scene = scene::StreetScene();
  w.world = std::make_unique<world::World>(w.scene);
  w.actor = sim::Simulate(w.scene, *w.world).value().actors.front();
  w.skeleton = MakeSkeleton(w.actor.body);
  return w;
}

// A walker among others on a small crowd grid with low things to step over: the one with the most
// crossings, so that its head glances and its feet are raised.
Walk CrowdWalker() {
  Walk w;
  scene::CrowdGridSpec spec;
  spec.actors = 24;
  spec.boxes = 12;
  spec.low_obstacles = 30;
  spec.size_m = 40.0;
  spec.trip_m = 20.0;
  w.scene = scene::CrowdGridScene(spec);
  w.world = std::make_unique<world::World>(w.scene);
  const record::RunRecord run = sim::Simulate(w.scene, *w.world).value();
  const auto most = std::max_element(run.actors.begin(), run.actors.end(),
                                     [](const record::ActorRecord& a, const record::ActorRecord& b) {
                                       return a.crossings.size() < b.crossings.size();
                                     });
  w.actor = *most;
  w.skeleton = MakeSkeleton(w.actor.body);
  return w;
}

// Bit for bit: the same doubles, not merely close ones.
::testing::AssertionResult SamePose(const Pose& a, const Pose& b) {
  if (a.rotations.size() != b.rotations.size()) {
    return ::testing::AssertionFailure()
           << a.rotations.size() << " vs " << b.rotations.size() << " rotations";
  }
  if (a.root_position != b.root_position) {
    return ::testing::AssertionFailure()
           << "root " << a.root_position.transpose() << " vs " << b.root_position.transpose();
  }
  for (std::size_t j = 0; j < a.rotations.size(); ++j) {
    if (a.rotations[j].coeffs() != b.rotations[j].coeffs()) {
      return ::testing::AssertionFailure()
             << "joint " << j << ": " << a.rotations[j].coeffs().transpose() << " vs "
             << b.rotations[j].coeffs().transpose();
    }
  }
  return ::testing::AssertionSuccess();
}

void ExpectEveryFrameOfTheClip(const Walk& w, const PoseConfig& config) {
  const Clip clip = SynthesizeClip(w.actor, w.skeleton, *w.world, config);
  PoseSampler sampler(w.actor, w.skeleton, *w.world, config);
  ASSERT_EQ(static_cast<std::size_t>(sampler.frame_count()), clip.frames.size());
  EXPECT_EQ(sampler.fps(), clip.fps);
  EXPECT_DOUBLE_EQ(sampler.duration_s(), (sampler.frame_count() - 1) / config.fps);
  const int n = sampler.frame_count();
  Pose pose;
  // In order (each frame after the last: the cache at work) ...
  for (int i = 0; i < n; ++i) {
    sampler.SampleFrame(i, &pose);
    ASSERT_TRUE(SamePose(pose, clip.frames[static_cast<std::size_t>(i)])) << "frame " << i;
  }
  // ... and out of order, on the same sampler: backwards, then striding to and fro, so that hardly
  // any support state read is the one cached.
  for (int i = n - 1; i >= 0; i -= 7) {
    sampler.SampleFrame(i, &pose);
    ASSERT_TRUE(SamePose(pose, clip.frames[static_cast<std::size_t>(i)])) << "frame " << i;
  }
  for (int k = 0; k < n; ++k) {
    const int i = static_cast<int>((static_cast<long>(k) * 7919) % n);
    sampler.SampleFrame(i, &pose);
    ASSERT_TRUE(SamePose(pose, clip.frames[static_cast<std::size_t>(i)])) << "frame " << i;
  }
}

TEST(PoseSamplerTest, EveryFrameIsTheClipsFrameExactly) {
  const Walk street = StreetWalker();
  ASSERT_FALSE(street.actor.crossings.empty());
  ExpectEveryFrameOfTheClip(street, PoseConfig{});
}

TEST(PoseSamplerTest, EveryFrameIsTheClipsFrameExactlyAtOtherFrameRates) {
  // Other rates give other smoothing windows (one frame each way at 24 fps, six at 120).
  const Walk street = StreetWalker();
  for (const double fps : {24.0, 30.0, 120.0}) {
    PoseConfig config;
    config.fps = fps;
    SCOPED_TRACE(fps);
    ExpectEveryFrameOfTheClip(street, config);
  }
}

TEST(PoseSamplerTest, AWalkerInACrowdIsPosedAsItsClip) {
  const Walk crowd = CrowdWalker();
  ASSERT_GT(crowd.actor.footsteps.size(), 10u);
  ExpectEveryFrameOfTheClip(crowd, PoseConfig{});
}

TEST(PoseSamplerTest, SamplingAtAFramesTimeGivesThatFrame) {
  const Walk w = StreetWalker();
  PoseSampler sampler(w.actor, w.skeleton, *w.world);
  Pose at_time, at_frame;
  for (int i = 0; i < sampler.frame_count(); i += 5) {
    sampler.SampleAt(i / sampler.fps(), &at_time);
    sampler.SampleFrame(i, &at_frame);
    // t * fps may round to a hair off the frame: the same pose to rounding.
    EXPECT_LT((at_time.root_position - at_frame.root_position).norm(), 1e-9) << i;
    for (std::size_t j = 0; j < at_frame.rotations.size(); ++j) {
      EXPECT_LT(at_time.rotations[j].angularDistance(at_frame.rotations[j]), 1e-9) << i;
    }
  }
}

TEST(PoseSamplerTest, BetweenFramesThePoseLiesBetweenThem) {
  const Walk w = StreetWalker();
  PoseSampler sampler(w.actor, w.skeleton, *w.world);
  Pose before, middle, after;
  for (int i = 0; i + 1 < sampler.frame_count(); ++i) {
    sampler.SampleFrame(i, &before);
    sampler.SampleFrame(i + 1, &after);
    sampler.SampleAt((i + 0.5) / sampler.fps(), &middle);
    const Vec3 chord_mid = 0.5 * (before.root_position + after.root_position);
    EXPECT_LT((middle.root_position - chord_mid).norm(), kMidFrameRootToleranceM) << i;
    for (std::size_t j = 0; j < middle.rotations.size(); ++j) {
      const double step = before.rotations[j].angularDistance(after.rotations[j]);
      EXPECT_LE(std::max(before.rotations[j].angularDistance(middle.rotations[j]),
                         after.rotations[j].angularDistance(middle.rotations[j])),
                step + kMidFrameSlackRad)
          << "frame " << i << " joint " << w.skeleton.joints[j].name;
    }
  }
}

TEST(PoseSamplerTest, TheMotionBetweenFramesJoinsThemWithoutAJump) {
  // Just after a frame and just before the next the pose is that frame's, to within what the body
  // moves in a thousandth of a frame: the pelvis height, filtered on the grid, is not filtered
  // again half a frame over.
  const Walk w = StreetWalker();
  PoseSampler sampler(w.actor, w.skeleton, *w.world);
  Pose frame, near;
  double worst_root = 0.0, worst_rotation = 0.0;
  for (int i = 0; i < sampler.frame_count(); ++i) {
    sampler.SampleFrame(i, &frame);
    for (const double offset : {-kNearFrameOffset, kNearFrameOffset}) {
      if (i + offset < 0.0 || i + offset > sampler.frame_count() - 1) continue;
      sampler.SampleAt((i + offset) / sampler.fps(), &near);
      worst_root = std::max(worst_root, (near.root_position - frame.root_position).norm());
      for (std::size_t j = 0; j < near.rotations.size(); ++j) {
        worst_rotation =
            std::max(worst_rotation, near.rotations[j].angularDistance(frame.rotations[j]));
      }
    }
  }
  EXPECT_LT(worst_root, kNearFrameRootToleranceM);
  EXPECT_LT(worst_rotation, kNearFrameRotationToleranceRad);
}

TEST(PoseSamplerTest, TimesOutsideTheClipAreItsFirstAndLastFrames) {
  const Walk w = StreetWalker();
  PoseSampler sampler(w.actor, w.skeleton, *w.world);
  Pose outside, frame;
  sampler.SampleAt(-3.0, &outside);
  sampler.SampleFrame(0, &frame);
  EXPECT_TRUE(SamePose(outside, frame));
  sampler.SampleAt(sampler.duration_s() + 100.0, &outside);
  sampler.SampleFrame(sampler.frame_count() - 1, &frame);
  EXPECT_TRUE(SamePose(outside, frame));
}

TEST(PoseSamplerTest, AnActorThatNeverStepsStandsAsInItsClip) {
  // No footsteps: the clip is the one frame at t = 0, and the sampler agrees.
  const scene::SceneDesc scene = scene::StreetScene();
  const world::World world(scene);
  record::ActorRecord actor;
  actor.name = "stander";
  actor.body = body::MakeBody(1.75, 1.35).value();
  actor.stance_left = Vec2(0.0, 0.1);
  actor.stance_right = Vec2(0.0, -0.1);
  actor.root.push_back(record::RootKey{.t = 0.0, .position = Vec2::Zero(), .yaw = 0.0, .speed = 0.0});
  const Skeleton skeleton = MakeSkeleton(actor.body);
  const Clip clip = SynthesizeClip(actor, skeleton, world);
  PoseSampler sampler(actor, skeleton, world);
  ASSERT_EQ(sampler.frame_count(), 1);
  ASSERT_EQ(clip.frames.size(), 1u);
  Pose pose;
  sampler.SampleFrame(0, &pose);
  EXPECT_TRUE(SamePose(pose, clip.frames.front()));
  sampler.SampleAt(2.0, &pose);
  EXPECT_TRUE(SamePose(pose, clip.frames.front()));
}

}  // namespace
}  // namespace tauwalk::animation
