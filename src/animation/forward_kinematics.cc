#include <cstddef>
#include <vector>

#include "tauwalk/animation/clip.h"
#include "tauwalk/core/assert.h"

namespace tauwalk::animation {

void ForwardKinematics(const Skeleton& skeleton, const Pose& pose, std::vector<Vec3>& positions,
                       std::vector<Quat>& world_rotations) {
  const std::size_t n = skeleton.joints.size();
  TAUWALK_ASSERT(pose.rotations.size() == n);
  std::size_t end_sites = 0;
  for (const Joint& joint : skeleton.joints) end_sites += joint.has_end_site ? 1 : 0;
  if (positions.size() != n + end_sites) positions.resize(n + end_sites);
  if (world_rotations.size() != n) world_rotations.resize(n);

  // Parents come first, so each joint finds its parent's world transform already computed.
  for (std::size_t i = 0; i < n; ++i) {
    const Joint& joint = skeleton.joints[i];
    TAUWALK_ASSERT(joint.parent < static_cast<int>(i));
    if (joint.parent < 0) {
      // As in BVH: the root's position channels replace its offset.
      positions[i] = pose.root_position;
      world_rotations[i] = pose.rotations[i];
    } else {
      const Quat& parent_rotation = world_rotations[joint.parent];
      positions[i] = positions[joint.parent] + parent_rotation * joint.offset;
      world_rotations[i] = parent_rotation * pose.rotations[i];
    }
  }
  std::size_t k = n;
  for (std::size_t i = 0; i < n; ++i) {
    const Joint& joint = skeleton.joints[i];
    if (joint.has_end_site) positions[k++] = positions[i] + world_rotations[i] * joint.end_site;
  }
}

void ForwardKinematics(const Skeleton& skeleton, const Pose& pose, std::vector<Vec3>& out) {
  std::vector<Quat> world_rotations;
  ForwardKinematics(skeleton, pose, out, world_rotations);
}

}  // namespace tauwalk::animation
