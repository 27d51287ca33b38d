#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "tauwalk/animation/clip.h"
#include "tauwalk/animation/skeleton.h"
#include "tauwalk/body/body.h"

namespace tauwalk::animation {
namespace {

constexpr double kTight = 1e-9;

Quat About(const Vec3& axis, double deg) { return Quat(Eigen::AngleAxisd(DegToRad(deg), axis)); }

class ForwardKinematicsTest : public ::testing::Test {
 protected:
  ForwardKinematicsTest()
      : body_(body::MakeBody(1.75, 1.35).value()), skeleton_(MakeSkeleton(body_)) {
    rest_.root_position = skeleton_.joints[0].offset;
    rest_.rotations.assign(skeleton_.joints.size(), Quat::Identity());
  }
  int J(const std::string& name) const {
    const int i = skeleton_.Find(name);
    EXPECT_GE(i, 0) << name;
    return i;
  }
  std::vector<Vec3> Fk(const Pose& pose) const {
    std::vector<Vec3> out;
    ForwardKinematics(skeleton_, pose, out);
    return out;
  }

  body::Body body_;
  Skeleton skeleton_;
  Pose rest_;
};

TEST_F(ForwardKinematicsTest, RestPoseIsTheSumOfOffsets) {
  const std::vector<Vec3> p = Fk(rest_);
  std::size_t end_sites = 0;
  for (const Joint& joint : skeleton_.joints) end_sites += joint.has_end_site ? 1 : 0;
  ASSERT_EQ(p.size(), skeleton_.joints.size() + end_sites);
  for (std::size_t i = 0; i < skeleton_.joints.size(); ++i) {
    Vec3 sum = Vec3::Zero();
    for (int j = static_cast<int>(i); j >= 0; j = skeleton_.joints[j].parent) {
      sum += skeleton_.joints[j].offset;
    }
    EXPECT_TRUE(p[i].isApprox(sum, kTight)) << skeleton_.joints[i].name;
  }
}

TEST_F(ForwardKinematicsTest, RootPositionReplacesTheRootOffset) {
  Pose pose = rest_;
  pose.root_position = {1.0, 2.0, 3.0};
  const std::vector<Vec3> rest = Fk(rest_);
  const std::vector<Vec3> moved = Fk(pose);
  const Vec3 shift = pose.root_position - rest_.root_position;
  for (std::size_t i = 0; i < rest.size(); ++i) {
    EXPECT_TRUE(moved[i].isApprox(rest[i] + shift, kTight));
  }
}

TEST_F(ForwardKinematicsTest, FlexedHipSwingsTheKneeForward) {
  // Hip flexion of 90 degrees (about -X: +Y turns toward +Z) puts the thigh horizontal, pointing
  // forward; the straight shank follows.
  Pose pose = rest_;
  pose.rotations[J("LeftUpLeg")] = About(Vec3::UnitX(), -90.0);
  const std::vector<Vec3> p = Fk(pose);
  const std::vector<Vec3> r = Fk(rest_);
  const Vec3 hip = p[J("LeftUpLeg")];
  const double thigh = body_.leg_length - body_.knee_height;
  const double shank = body_.knee_height - body_.ankle_height;
  EXPECT_TRUE(hip.isApprox(r[J("LeftUpLeg")], kTight));
  EXPECT_NEAR((p[J("LeftLeg")] - (hip + Vec3(0.0, 0.0, thigh))).norm(), 0.0, kTight);
  EXPECT_NEAR((p[J("LeftFoot")] - (hip + Vec3(0.0, 0.0, thigh + shank))).norm(), 0.0, kTight);
  // The other leg does not move.
  for (const char* name : {"RightUpLeg", "RightLeg", "RightFoot", "RightToeBase"}) {
    EXPECT_TRUE(p[J(name)].isApprox(r[J(name)], kTight)) << name;
  }
}

TEST_F(ForwardKinematicsTest, RotationsComposeDownTheChain) {
  // Hip flexed 90 degrees, knee flexed 90 degrees back (about +X): the shank hangs vertical again
  // from the forward knee, and the foot keeps its rest orientation.
  Pose pose = rest_;
  pose.rotations[J("LeftUpLeg")] = About(Vec3::UnitX(), -90.0);
  pose.rotations[J("LeftLeg")] = About(Vec3::UnitX(), 90.0);
  std::vector<Vec3> p;
  std::vector<Quat> world;
  ForwardKinematics(skeleton_, pose, p, world);
  const Vec3 knee = p[J("LeftLeg")];
  const double shank = body_.knee_height - body_.ankle_height;
  EXPECT_NEAR((p[J("LeftFoot")] - (knee - Vec3(0.0, shank, 0.0))).norm(), 0.0, kTight);
  EXPECT_TRUE(world[J("LeftFoot")].isApprox(Quat::Identity(), kTight));
  EXPECT_NEAR(world[J("LeftUpLeg")].angularDistance(About(Vec3::UnitX(), -90.0)), 0.0, kTight);
  const Vec3 ball_from_ankle = skeleton_.joints[J("LeftToeBase")].offset;
  EXPECT_TRUE((p[J("LeftToeBase")] - p[J("LeftFoot")]).isApprox(ball_from_ankle, kTight));
}

TEST_F(ForwardKinematicsTest, YawedRootTurnsTheLeftSideToMinusZ) {
  // A +90 degree yaw turns the body from facing +Z to facing +X; walking along +X, left is -Z
  // (docs/conventions.md).
  Pose pose = rest_;
  pose.rotations[0] = About(Vec3::UnitY(), 90.0);
  const std::vector<Vec3> p = Fk(pose);
  const Vec3 hips = p[0];
  const Vec3 left_hip = p[J("LeftUpLeg")] - hips;
  EXPECT_NEAR(left_hip.z(), -0.5 * 0.10 * body_.height, kTight);
  EXPECT_NEAR(left_hip.x(), 0.0, kTight);
  EXPECT_GT(p[J("LeftToeBase")].x(), p[J("LeftFoot")].x());
}

TEST_F(ForwardKinematicsTest, FacingRotationMatchesTheYawConvention) {
  // The toes point along YawToDirection(yaw) and the left hip lies on LeftOf(that direction).
  for (const double yaw_deg : {0.0, 30.0, 90.0, -135.0, 180.0}) {
    SCOPED_TRACE(yaw_deg);
    const double yaw = DegToRad(yaw_deg);
    Pose pose = rest_;
    pose.rotations[0] = FacingRotation(yaw);
    const std::vector<Vec3> p = Fk(pose);
    const Vec3 toes = p[J("LeftToeBase")] - p[J("LeftFoot")];
    const Vec2 forward = Vec2(toes.x(), toes.z()).normalized();
    EXPECT_TRUE(forward.isApprox(YawToDirection(yaw), kTight));
    EXPECT_NEAR(toes.y(), skeleton_.joints[J("LeftToeBase")].offset.y(), kTight);
    const Vec3 left = p[J("LeftUpLeg")] - p[0];
    const Vec2 side = Vec2(left.x(), left.z()).normalized();
    EXPECT_TRUE(side.isApprox(LeftOf(YawToDirection(yaw)), kTight));
  }
}

TEST_F(ForwardKinematicsTest, EndSitesFollowTheirJoints) {
  Pose pose = rest_;
  // The elbow bends the forearm and hand (along +X at rest) about +Y: +X turns toward -Z.
  pose.rotations[J("LeftForeArm")] = About(Vec3::UnitY(), 90.0);
  const std::vector<Vec3> p = Fk(pose);
  // End sites come after the joints, in joint order: Head, LeftHand, RightHand, LeftToeBase, ...
  const std::size_t left_hand_end = skeleton_.joints.size() + 1;
  const Vec3 hand = p[J("LeftHand")];
  EXPECT_NEAR(p[left_hand_end].x(), hand.x(), kTight);
  EXPECT_NEAR(p[left_hand_end].z() - hand.z(), -0.108 * body_.height, kTight);
}

TEST_F(ForwardKinematicsTest, ReusedBuffersKeepTheirSize) {
  std::vector<Vec3> p;
  std::vector<Quat> world;
  ForwardKinematics(skeleton_, rest_, p, world);
  const Vec3* data = p.data();
  const Quat* world_data = world.data();
  ForwardKinematics(skeleton_, rest_, p, world);
  EXPECT_EQ(p.data(), data);
  EXPECT_EQ(world.data(), world_data);
}

}  // namespace
}  // namespace tauwalk::animation
