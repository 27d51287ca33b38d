#include "tauwalk/animation/skeleton.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tauwalk/animation/clip.h"
#include "tauwalk/body/body.h"

namespace tauwalk::animation {
namespace {

// Lengths are sums and differences of the anthropometric ratios: exact up to rounding.
constexpr double kTight = 1e-9;

const std::vector<std::string> kExpectedNames = {
    "Hips",         "Spine",     "Spine1",      "Spine2",      "Neck",          "Head",
    "LeftShoulder", "LeftArm",   "LeftForeArm", "LeftHand",    "RightShoulder", "RightArm",
    "RightForeArm", "RightHand", "LeftUpLeg",   "LeftLeg",     "LeftFoot",      "LeftToeBase",
    "RightUpLeg",   "RightLeg",  "RightFoot",   "RightToeBase"};

body::Body Body175() { return body::MakeBody(1.75, 1.35).value(); }

// Rest-pose world positions (joints, then end sites).
std::vector<Vec3> RestPositions(const Skeleton& s) {
  Pose pose;
  pose.root_position = s.joints[0].offset;
  pose.rotations.assign(s.joints.size(), Quat::Identity());
  std::vector<Vec3> out;
  ForwardKinematics(s, pose, out);
  return out;
}

// The world position of joint `name`'s end site at rest.
Vec3 EndSite(const Skeleton& s, const std::vector<Vec3>& rest, const std::string& name) {
  std::size_t k = s.joints.size();
  for (const Joint& joint : s.joints) {
    if (!joint.has_end_site) continue;
    if (joint.name == name) return rest[k];
    ++k;
  }
  ADD_FAILURE() << name << " has no end site";
  return Vec3::Zero();
}

TEST(SkeletonTest, HasTheStandardNamesInDepthFirstOrder) {
  const Skeleton s = MakeSkeleton(Body175());
  ASSERT_EQ(s.joints.size(), kExpectedNames.size());
  for (std::size_t i = 0; i < s.joints.size(); ++i) EXPECT_EQ(s.joints[i].name, kExpectedNames[i]);
  EXPECT_EQ(s.joints[0].parent, -1);
  for (std::size_t i = 1; i < s.joints.size(); ++i) {
    EXPECT_GE(s.joints[i].parent, 0) << s.joints[i].name;
    EXPECT_LT(s.joints[i].parent, static_cast<int>(i)) << s.joints[i].name;
  }
  // Depth first (pre-order): each joint's parent is the previous joint or one of its ancestors,
  // which is what lets a BVH writer keep the skeleton's own order.
  for (std::size_t i = 1; i < s.joints.size(); ++i) {
    int a = static_cast<int>(i) - 1;
    while (a >= 0 && a != s.joints[i].parent) a = s.joints[a].parent;
    EXPECT_EQ(a, s.joints[i].parent) << s.joints[i].name;
  }
}

TEST(SkeletonTest, ParentsAreTheAnatomicalOnes) {
  const Skeleton s = MakeSkeleton(Body175());
  auto parent_of = [&](const std::string& name) {
    const int i = s.Find(name);
    EXPECT_GE(i, 0) << name;
    return i < 0 || s.joints[i].parent < 0 ? std::string() : s.joints[s.joints[i].parent].name;
  };
  EXPECT_EQ(parent_of("Spine"), "Hips");
  EXPECT_EQ(parent_of("Neck"), "Spine2");
  EXPECT_EQ(parent_of("Head"), "Neck");
  EXPECT_EQ(parent_of("LeftShoulder"), "Spine2");
  EXPECT_EQ(parent_of("RightShoulder"), "Spine2");
  EXPECT_EQ(parent_of("LeftHand"), "LeftForeArm");
  EXPECT_EQ(parent_of("LeftUpLeg"), "Hips");
  EXPECT_EQ(parent_of("RightUpLeg"), "Hips");
  EXPECT_EQ(parent_of("LeftToeBase"), "LeftFoot");
  EXPECT_EQ(parent_of("RightFoot"), "RightLeg");
}

TEST(SkeletonTest, FindReturnsIndexOrMinusOne) {
  const Skeleton s = MakeSkeleton(Body175());
  EXPECT_EQ(s.Find("Hips"), 0);
  EXPECT_EQ(s.Find("RightToeBase"), static_cast<int>(s.joints.size()) - 1);
  EXPECT_EQ(s.Find("Chest"), -1);
  EXPECT_EQ(s.Find(""), -1);
}

TEST(SkeletonTest, EndSitesOnExactlyTheLeaves) {
  const Skeleton s = MakeSkeleton(Body175());
  std::vector<bool> has_child(s.joints.size(), false);
  for (const Joint& joint : s.joints) {
    if (joint.parent >= 0) has_child[joint.parent] = true;
  }
  std::vector<std::string> with_end_site;
  for (std::size_t i = 0; i < s.joints.size(); ++i) {
    EXPECT_EQ(s.joints[i].has_end_site, !has_child[i]) << s.joints[i].name;
    if (s.joints[i].has_end_site) with_end_site.push_back(s.joints[i].name);
  }
  EXPECT_EQ(with_end_site, (std::vector<std::string>{"Head", "LeftHand", "RightHand", "LeftToeBase",
                                                     "RightToeBase"}));
}

TEST(SkeletonTest, SegmentLengthsFollowTheAnthropometry) {
  const body::Body b = Body175();
  const double h = b.height;
  const Skeleton s = MakeSkeleton(b);
  const std::vector<Vec3> p = RestPositions(s);
  auto at = [&](const std::string& name) { return p[s.Find(name)]; };
  for (const std::string side : {"Left", "Right"}) {
    SCOPED_TRACE(side);
    // human-locomotion-data.md section 4: thigh 0.245 H, shank 0.246 H, upper arm 0.186 H, forearm
    // 0.146 H, hand 0.108 H.
    EXPECT_NEAR((at(side + "Leg") - at(side + "UpLeg")).norm(), 0.245 * h, kTight);
    EXPECT_NEAR((at(side + "Foot") - at(side + "Leg")).norm(), 0.246 * h, kTight);
    EXPECT_NEAR((at(side + "ForeArm") - at(side + "Arm")).norm(), 0.186 * h, kTight);
    EXPECT_NEAR((at(side + "Hand") - at(side + "ForeArm")).norm(), 0.146 * h, kTight);
    EXPECT_NEAR((EndSite(s, p, side + "Hand") - at(side + "Hand")).norm(), 0.108 * h, kTight);
    // Standing heights: hip joint L, knee, ankle, shoulder 0.818 H.
    EXPECT_NEAR(at(side + "UpLeg").y(), b.leg_length, kTight);
    EXPECT_NEAR(at(side + "Leg").y(), b.knee_height, kTight);
    EXPECT_NEAR(at(side + "Foot").y(), b.ankle_height, kTight);
    EXPECT_NEAR(at(side + "Arm").y(), 0.818 * h, kTight);
    // Hip joints and shoulders at half their widths from the centre line.
    EXPECT_NEAR(std::abs(at(side + "UpLeg").x()), 0.5 * 0.10 * b.height, kTight);
    EXPECT_NEAR(std::abs(at(side + "Arm").x()), 0.5 * b.shoulder_width, kTight);
  }
  EXPECT_NEAR(at("Hips").y(), b.leg_length, kTight);
  EXPECT_NEAR(at("Neck").y(), 0.818 * h, kTight);
  // The head (0.130 H) spans the chin (0.870 H) to the top at H.
  EXPECT_NEAR(at("Head").y(), 0.870 * h, kTight);
  EXPECT_NEAR(EndSite(s, p, "Head").y(), h, kTight);
  EXPECT_NEAR((EndSite(s, p, "Head") - at("Head")).norm(), 0.130 * h, kTight);
  // The spine rises straight up the centre line.
  for (const char* name : {"Hips", "Spine", "Spine1", "Spine2", "Neck", "Head"}) {
    EXPECT_NEAR(at(name).x(), 0.0, kTight) << name;
    EXPECT_NEAR(at(name).z(), 0.0, kTight) << name;
  }
}

TEST(SkeletonTest, FootGeometryPutsTheFootCentreWhereFootstepsAre) {
  const body::Body b = Body175();
  const double f = b.foot_length;
  const Skeleton s = MakeSkeleton(b);
  const std::vector<Vec3> p = RestPositions(s);
  for (const std::string side : {"Left", "Right"}) {
    SCOPED_TRACE(side);
    const Vec3 ankle = p[s.Find(side + "Foot")];
    const Vec3 ball = p[s.Find(side + "ToeBase")];
    const Vec3 toe = EndSite(s, p, side + "ToeBase");
    const Vec3 hip = p[s.Find(side + "UpLeg")];
    // Ankle straight below the hip joint; the foot points forward (+Z) in the hip's sagittal plane.
    EXPECT_NEAR(ankle.x(), hip.x(), kTight);
    EXPECT_NEAR(ankle.z(), 0.0, kTight);
    EXPECT_NEAR(ball.x(), ankle.x(), kTight);
    EXPECT_NEAR(toe.x(), ankle.x(), kTight);
    // Ball (kBall - kAnkle) F ahead of the ankle, a third of the ankle height above the ground.
    EXPECT_NEAR(ball.z() - ankle.z(), (body::kBallFromHeelRatio - body::kAnkleFromHeelRatio) * f,
                kTight);
    EXPECT_NEAR(ball.y(), b.ankle_height / 3.0, kTight);
    EXPECT_GT(ball.y(), 0.0);
    // Toe tip (1 - kBall) F ahead of the ball: heel to toe tip is the foot length.
    EXPECT_NEAR(toe.z() - ball.z(), (1.0 - body::kBallFromHeelRatio) * f, kTight);
    const double heel_z = ankle.z() - body::kAnkleFromHeelRatio * f;
    EXPECT_NEAR(toe.z() - heel_z, f, kTight);
    // The foot centre (midpoint of ankle and ball on the ground) is heel_behind_centre ahead of the
    // heel and toe_ahead_of_centre behind the toe tip: the body's figures for footsteps.
    const Vec2 centre = FootCentre(ankle, ball);
    EXPECT_NEAR(centre.x(), hip.x(), kTight);
    EXPECT_NEAR(centre.y() - heel_z, b.heel_behind_centre, kTight);
    EXPECT_NEAR(toe.z() - centre.y(), b.toe_ahead_of_centre, kTight);
  }
}

TEST(SkeletonTest, LeftIsPlusXWhenFacingPlusZ) {
  const Skeleton s = MakeSkeleton(Body175());
  const std::vector<Vec3> p = RestPositions(s);
  for (const char* part :
       {"Shoulder", "Arm", "ForeArm", "Hand", "UpLeg", "Leg", "Foot", "ToeBase"}) {
    const Vec3 left = p[s.Find(std::string("Left") + part)];
    const Vec3 right = p[s.Find(std::string("Right") + part)];
    EXPECT_GT(left.x(), 0.0) << part;
    EXPECT_LT(right.x(), 0.0) << part;
    // Mirror images across the sagittal plane.
    EXPECT_NEAR(left.x(), -right.x(), kTight) << part;
    EXPECT_NEAR(left.y(), right.y(), kTight) << part;
    EXPECT_NEAR(left.z(), right.z(), kTight) << part;
  }
  // Facing +Z: the toes point forward. Right-handed with Y up, forward x up = right, so left = +X.
  const Vec3 forward = Vec3::UnitZ();
  EXPECT_GT(p[s.Find("LeftToeBase")].z(), p[s.Find("LeftFoot")].z());
  EXPECT_GT(Vec3::UnitY().cross(forward).dot(p[s.Find("LeftUpLeg")] - p[s.Find("Hips")]), 0.0);
}

TEST(SkeletonTest, ScalesWithHeightAndFollowsOverrides) {
  const Skeleton tall = MakeSkeleton(body::MakeBody(2.0, 1.35).value());
  const Skeleton small = MakeSkeleton(body::MakeBody(1.0, 1.35).value());
  for (std::size_t i = 0; i < tall.joints.size(); ++i) {
    EXPECT_TRUE(tall.joints[i].offset.isApprox(2.0 * small.joints[i].offset, kTight) ||
                tall.joints[i].offset.norm() < kTight)
        << tall.joints[i].name;
  }
  scene::BodyOverrides o;
  o.leg_length = 0.95;
  o.foot_length = 0.28;
  const body::Body b = body::MakeBody(1.75, 1.35, o).value();
  const Skeleton s = MakeSkeleton(b);
  const std::vector<Vec3> p = RestPositions(s);
  EXPECT_NEAR(p[s.Find("Hips")].y(), 0.95, kTight);
  EXPECT_NEAR(EndSite(s, p, "LeftToeBase").z() - p[s.Find("LeftFoot")].z(),
              (1.0 - body::kAnkleFromHeelRatio) * 0.28, kTight);
}

}  // namespace
}  // namespace tauwalk::animation
