// MeasureAnimation on clips built by hand: every expected figure follows from the rotations and
// root positions set here, not from what pose synthesis happens to produce.
#include "tauwalk/eval/animation_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "eval/eval_test_util.h"

namespace tauwalk::eval {
namespace {

using animation::Clip;
using animation::Pose;
using animation::Quat;
using animation::Skeleton;
using test_support::AdultBody;
using test_support::MakeActor;
using test_support::MakeWorld;
using test_support::Swing;

constexpr double kFps = 60.0;
constexpr double kAngleToleranceDeg = 1e-6;
constexpr double kLengthToleranceM = 1e-9;

Quat AboutX(double deg) { return Quat(Eigen::AngleAxisd(deg * kPi / 180.0, Vec3::UnitX())); }

class AnimationMetricsTest : public ::testing::Test {
 protected:
  AnimationMetricsTest()
      : skeleton_(animation::MakeSkeleton(AdultBody())),
        actor_(MakeActor("walker", {0.0875, 0.0}, {-0.0875, 0.0})),
        world_(MakeWorld({})) {}

  // `n` frames of the rest pose standing on the ground origin.
  Clip Standing(int n) const {
    Clip clip;
    clip.fps = kFps;
    Pose pose;
    pose.root_position = skeleton_.joints[0].offset;
    pose.rotations.assign(skeleton_.joints.size(), Quat::Identity());
    clip.frames.assign(n, pose);
    return clip;
  }
  void Rotate(Clip& clip, int frame, const std::string& joint, const Quat& q) const {
    clip.frames[frame].rotations[skeleton_.Find(joint)] = q;
  }
  std::vector<Vec3> Posed(const Clip& clip, int frame) const {
    std::vector<Vec3> out;
    animation::ForwardKinematics(skeleton_, clip.frames[frame], out);
    return out;
  }

  Skeleton skeleton_;
  record::ActorRecord actor_;
  world::World world_;
};

TEST_F(AnimationMetricsTest, StandingClipHasNoSkateAndStraightKnees) {
  const AnimationMetrics m = MeasureAnimation(skeleton_, Standing(30), actor_, world_);
  EXPECT_EQ(m.frames, 30);
  EXPECT_EQ(m.contacts_left, 1);
  EXPECT_EQ(m.contacts_right, 1);
  EXPECT_EQ(m.skate_mm.count, 2);
  EXPECT_EQ(m.skate_mm.max, 0.0);
  EXPECT_NEAR(m.knee_min_deg, 0.0, kAngleToleranceDeg);
  EXPECT_TRUE(m.joints_inside.empty());
  EXPECT_EQ(m.normal_steps, 0);
}

TEST_F(AnimationMetricsTest, EmptyClipMeasuresNothing) {
  const AnimationMetrics m = MeasureAnimation(skeleton_, Clip{}, actor_, world_);
  EXPECT_EQ(m.frames, 0);
  EXPECT_EQ(m.skate_mm.count, 0);
}

TEST_F(AnimationMetricsTest, KneeRotationGivesThatFlexion) {
  Clip clip = Standing(10);
  for (int f = 0; f < 10; ++f) {
    Rotate(clip, f, "LeftLeg", AboutX(30.0));
    Rotate(clip, f, "RightLeg", AboutX(30.0));
  }
  EXPECT_NEAR(MeasureAnimation(skeleton_, clip, actor_, world_).knee_min_deg, 30.0,
              kAngleToleranceDeg);
}

TEST_F(AnimationMetricsTest, SlidingPlantedFeetSkateTheirTravel) {
  // The whole body glides 10 mm along +X over the clip with the feet flat on the ground.
  Clip clip = Standing(21);
  for (int f = 0; f < 21; ++f) clip.frames[f].root_position.x() += 0.010 * f / 20.0;
  const AnimationMetrics m = MeasureAnimation(skeleton_, clip, actor_, world_);
  EXPECT_EQ(m.skate_mm.count, 2);
  EXPECT_NEAR(m.skate_mm.max, 10.0, 1e-6);
  EXPECT_NEAR(m.skate_mm.mean, 10.0, 1e-6);
}

TEST_F(AnimationMetricsTest, RaisedFootDoesNotSkate) {
  // Gliding while the feet are 1 cm up (within the contact band, above the skate band) is no skate.
  Clip clip = Standing(40);
  for (int f = 20; f < 40; ++f) {
    clip.frames[f].root_position.y() += 0.01;
    clip.frames[f].root_position.x() += 0.001 * (f - 20);
  }
  const AnimationMetrics m = MeasureAnimation(skeleton_, clip, actor_, world_);
  EXPECT_EQ(m.contacts_left, 1);
  EXPECT_NEAR(m.skate_mm.max, 0.0, 1e-9);
}

TEST_F(AnimationMetricsTest, SwingFiguresOfANormalStep) {
  // One left swing from 0.2 s to 0.6 s (frames 12 to 36); the knee bends linearly to 40 deg at
  // 0.4 s and back, the thigh swings 20 deg forward.
  actor_.footsteps = {Swing(record::Foot::kLeft, 0.2, 0.6, {0.0875, 0.0}, {0.0875, 0.7})};
  Clip clip = Standing(61);
  for (int f = 12; f <= 36; ++f) {
    const double knee = 40.0 * (1.0 - std::abs(f - 24) / 12.0);
    Rotate(clip, f, "LeftLeg", AboutX(knee));
    Rotate(clip, f, "LeftUpLeg", AboutX(-20.0));
  }
  const AnimationMetrics m = MeasureAnimation(skeleton_, clip, actor_, world_);
  EXPECT_EQ(m.normal_steps, 1);
  EXPECT_NEAR(m.knee_swing_peak_deg, 40.0, kAngleToleranceDeg);
  EXPECT_NEAR(m.knee_speed_max_deg_per_s, 40.0 / 12.0 * kFps, 1e-6);
  EXPECT_NEAR(m.hip_flexion_max_deg, 20.0, kAngleToleranceDeg);
  EXPECT_NEAR(m.hip_angle_min_deg, 0.0, kAngleToleranceDeg);
}

TEST_F(AnimationMetricsTest, MinimumToeClearanceIsTheLowestToePointInMidSwing) {
  actor_.footsteps = {Swing(record::Foot::kLeft, 0.2, 0.6, {0.0875, 0.0}, {0.0875, 0.7})};
  Clip clip = Standing(61);
  for (int f = 18; f <= 30; ++f) clip.frames[f].root_position.y() += 0.02;
  clip.frames[24].root_position.y() -= 0.005;  // the lowest moment: 1.5 cm
  const AnimationMetrics m = MeasureAnimation(skeleton_, clip, actor_, world_);
  EXPECT_NEAR(m.min_toe_clearance_m, 0.015, kLengthToleranceM);
}

TEST_F(AnimationMetricsTest, KneeLoadingPeakIsInTheFirstPartOfStance) {
  // Left lands at 0.6 s; its stance runs to the clip's end at 1 s, so loading is 0.6 to 0.66 s.
  actor_.footsteps = {Swing(record::Foot::kLeft, 0.2, 0.6, {0.0875, 0.0}, {0.0875, 0.7})};
  Clip clip = Standing(61);
  for (int f = 37; f <= 39; ++f) Rotate(clip, f, "LeftLeg", AboutX(15.0));
  Rotate(clip, 50, "LeftLeg", AboutX(25.0));  // later in stance: not loading
  const AnimationMetrics m = MeasureAnimation(skeleton_, clip, actor_, world_);
  EXPECT_NEAR(m.knee_loading_peak_deg, 15.0, kAngleToleranceDeg);
}

TEST_F(AnimationMetricsTest, PlantarflexionAtToeOffIsRelativeToRest) {
  actor_.footsteps = {Swing(record::Foot::kLeft, 0.5, 0.9, {0.0875, 0.0}, {0.0875, 0.7})};
  Clip clip = Standing(61);
  Rotate(clip, 30, "LeftFoot", AboutX(20.0));  // toes down at lift-off
  const AnimationMetrics m = MeasureAnimation(skeleton_, clip, actor_, world_);
  EXPECT_NEAR(m.ankle_toe_off_plantarflexion_deg, 20.0, kAngleToleranceDeg);
}

TEST_F(AnimationMetricsTest, CrossingSwingsAreNotNormalSteps) {
  record::Footstep step = Swing(record::Foot::kLeft, 0.2, 0.6, {0.0875, 0.0}, {0.0875, 0.7});
  step.crossing = true;
  actor_.footsteps = {step};
  EXPECT_EQ(MeasureAnimation(skeleton_, Standing(61), actor_, world_).normal_steps, 0);
}

TEST_F(AnimationMetricsTest, StanceAndDoubleSupportFromPosedContacts) {
  // Period 60 frames: the left foot is up (knee bent 90 deg) on frames 0-23, the right on 30-53.
  Clip clip = Standing(180);
  for (int f = 0; f < 180; ++f) {
    const int phase = f % 60;
    if (phase < 24) Rotate(clip, f, "LeftLeg", AboutX(90.0));
    if (phase >= 30 && phase < 54) Rotate(clip, f, "RightLeg", AboutX(90.0));
  }
  const AnimationMetrics m = MeasureAnimation(skeleton_, clip, actor_, world_);
  EXPECT_EQ(m.contacts_left, 3);
  EXPECT_EQ(m.contacts_right, 4);
  // Each full cycle: 36 of 60 frames down, 2 x 6 of them with the other foot down too.
  EXPECT_NEAR(m.stance_fraction, 0.6, 1e-12);
  EXPECT_NEAR(m.double_support_fraction, 0.2, 1e-12);
}

TEST_F(AnimationMetricsTest, CrossingClearanceFromThePosedFoot) {
  // A 5 cm box under the left foot; the body is 20 cm up through the left swing over it.
  world_ = MakeWorld({test_support::BoxObstacle("brick", {0.0875, 0.1}, {0.1, 0.3}, 0.05)});
  actor_.footsteps = {Swing(record::Foot::kLeft, 0.2, 0.6, {0.0875, -0.3}, {0.0875, 0.4}),
                      Swing(record::Foot::kRight, 0.8, 1.0, {-0.0875, -0.3}, {-0.0875, 0.4})};
  record::Crossing crossing;
  crossing.obstacle = world_.Find("brick");
  crossing.lead_step = 0;
  crossing.trail_step = 1;
  actor_.crossings = {crossing};
  Clip clip = Standing(121);
  for (int f = 12; f <= 36; ++f) clip.frames[f].root_position.y() += 0.2;
  const AnimationMetrics m = MeasureAnimation(skeleton_, clip, actor_, world_);
  ASSERT_EQ(m.crossings.size(), 1u);
  EXPECT_EQ(m.crossings[0].obstacle, "brick");
  ASSERT_TRUE(m.crossings[0].lead_clearance_m.has_value());
  EXPECT_NEAR(*m.crossings[0].lead_clearance_m, 0.2 - 0.05, kLengthToleranceM);
  // The right foot never passed over the box.
  EXPECT_FALSE(m.crossings[0].trail_clearance_m.has_value());
  EXPECT_EQ(m.lead_clearance_m.count, 1);
  EXPECT_EQ(m.trail_clearance_m.count, 0);
}

TEST_F(AnimationMetricsTest, ToeInsideABoxIsReported) {
  Clip clip = Standing(10);
  const Vec3 toe = Posed(clip, 0)[skeleton_.joints.size() + 3];  // end sites: head, hands, toes
  ASSERT_NEAR(toe.x(), 0.0875, 1e-9);                            // the left toe tip
  world_ = MakeWorld({test_support::BoxObstacle("box", {toe.x(), toe.z() + 0.004}, {0.04, 0.04}, 0.1)});
  // Only frames 3 to 5 have the toe inside: the others lift the body clear of the box.
  for (int f : {0, 1, 2, 6, 7, 8, 9}) clip.frames[f].root_position.y() += 0.2;
  const AnimationMetrics m = MeasureAnimation(skeleton_, clip, actor_, world_);
  std::vector<JointInside> toes;
  for (const JointInside& j : m.joints_inside) {
    if (j.joint == "LeftToeBase_end") toes.push_back(j);
  }
  ASSERT_EQ(toes.size(), 1u);  // one episode
  EXPECT_EQ(toes[0].obstacle, "box");
  EXPECT_EQ(toes[0].frame, 3);
  EXPECT_NEAR(toes[0].t_s, 3.0 / kFps, 1e-12);
  // 2 cm half size, toe 4 mm off the centre: 16 mm to the edge, less than the way up.
  EXPECT_NEAR(toes[0].depth_m, 0.016, 1e-9);
}

}  // namespace
}  // namespace tauwalk::eval
