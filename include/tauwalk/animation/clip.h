// An animation clip: per frame, the root's position and every joint's local rotation.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "tauwalk/animation/skeleton.h"

namespace tauwalk::animation {

using Quat = Eigen::Quaterniond;

struct Pose {
  Vec3 root_position = Vec3::Zero();  // The root joint's position; replaces the root's rest offset.
                                      // [m] [world, Y up]
  std::vector<Quat> rotations;        // Local rotation of each joint relative to its rest
                                      // orientation, skeleton order (unit). [parent space]
};

struct Clip {
  double fps = 60.0;  // Frames per second. [1/s] [> 0]
  std::vector<Pose> frames;
};

// World positions of every joint (and, appended after them in joint order, every end site) for one
// pose: one pass over the parents-first joint list. `out` is caller-owned, resized as needed.
//
// A joint's world rotation is its parent's world rotation times its own local rotation; its
// position is the parent's position plus the parent's world rotation applied to the joint's offset.
// The root sits at pose.root_position, rotated by its local rotation. This is how BVH readers
// compose (and how shared/tools/bvhcheck.py does).
//
// This form allocates scratch space for the world rotations on each call; a frame loop should use
// the overload below, which reuses caller-owned storage.
void ForwardKinematics(const Skeleton& skeleton, const Pose& pose, std::vector<Vec3>& out);

// As above, and also returns every joint's world rotation (skeleton order; end sites have none).
// Both vectors are caller-owned and only resized when their size differs, so a reused pair
// allocates nothing.
void ForwardKinematics(const Skeleton& skeleton, const Pose& pose, std::vector<Vec3>& positions,
                       std::vector<Quat>& world_rotations);

}  // namespace tauwalk::animation
