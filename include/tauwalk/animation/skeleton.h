// The animation skeleton: joints named as DESIGN.md lists them (so Blender, three.js, MotionBuilder
// and retargeting tools recognise it), sized from the actor's body, parents before children.
//
// Rest pose (all local rotations identity): a T-pose standing on the ground origin, facing +Z, Y
// up, metres; the character's left is +X (right-handed, Y up, facing +Z). Arms are straight out
// sideways, legs straight down from the hip joints, feet flat and pointing along +Z.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "tauwalk/body/body.h"
#include "tauwalk/core/vec.h"

namespace tauwalk::animation {

struct Joint {
  std::string name;            // "Hips", "LeftUpLeg", ...
  int parent = -1;             // Index of the parent joint; -1 for the root. Always < own index.
  Vec3 offset = Vec3::Zero();  // Rest position relative to the parent (the root's: above the ground
                               // origin). [m] [parent space, Y up, facing +Z at rest]
  Vec3 end_site = Vec3::Zero();  // For leaves: the end site's offset (toe tip, head top, ...). [m]
                                 // [own joint space]
  bool has_end_site = false;
};

struct Skeleton {
  // Depth-first, parents before children: forward kinematics is one pass.
  std::vector<Joint> joints;
  int Find(const std::string& name) const;  // -1 when absent
};

// Builds the skeleton for a body (anthropometry of human-locomotion-data.md, section 4). Joints, in
// this order: Hips (root), Spine, Spine1, Spine2, Neck, Head (end site: head top), LeftShoulder,
// LeftArm, LeftForeArm, LeftHand (end site: fingertips), RightShoulder ... RightHand, LeftUpLeg,
// LeftLeg, LeftFoot (ankle), LeftToeBase (ball of the foot; end site: toe tip), RightUpLeg ...
// RightToeBase.
//
// Rest geometry, with H = body.height and F = body.foot_length:
// - Hips at (0, leg_length, 0); the hip-joint centres (Left/RightUpLeg) 0.10 H apart beside it.
// - Knee (Leg) at y = knee_height and ankle (Foot) at y = ankle_height, straight below the hip.
// - Ball (ToeBase) (kBallFromHeelRatio - kAnkleFromHeelRatio) F ahead of the ankle, at
//   y = ankle_height / 3; toe tip (1 - kBallFromHeelRatio) F ahead of the ball, at the same height.
// - Spine, Spine1, Spine2, Neck evenly from the hips up to shoulder height (0.818 H); Head at chin
//   height (0.870 H); head top at H.
// - LeftArm at (+shoulder_width / 2, 0.818 H); upper arm 0.186 H, forearm 0.146 H and hand 0.108 H
//   along +X (the right arm along -X).
// Expects a body from body::MakeBody, whose heights fall in order: leg_length > knee_height >
// ankle_height > 0 (a leg_length override below the 0.285 H knee would fold the thigh upward).
Skeleton MakeSkeleton(const body::Body& body);

// The foot's centre on the ground, from world positions of its ankle (LeftFoot / RightFoot) and
// ball (LeftToeBase / RightToeBase): the midpoint of the two, projected onto the ground. This is
// the point footsteps refer to (DESIGN.md: footstep `from` / `to`). [m] [x, z]
inline Vec2 FootCentre(const Vec3& ankle, const Vec3& ball) {
  return {0.5 * (ankle.x() + ball.x()), 0.5 * (ankle.z() + ball.z())};
}

// The root rotation that turns the rest pose (facing +Z) to face along YawToDirection(yaw_rad), the
// project's heading convention (yaw 0 faces +X, core/vec.h): a rotation about +Y by yaw + 90
// degrees.
inline Eigen::Quaterniond FacingRotation(double yaw_rad) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad + 0.5 * kPi, Vec3::UnitY()));
}

}  // namespace tauwalk::animation
