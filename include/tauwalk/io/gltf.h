// glTF 2.0 export: the obstacles and every animated actor in one binary file (.glb), as DESIGN.md's
// `scene.glb`, for Blender, game engines, three.js and the web viewer.
//
// What the file holds (world axes map to glTF's unchanged: Y up, right-handed, metres):
// - Obstacles: one node per obstacle, named as in the scene, at its footprint centre on the ground
//   and turned by its yaw about +Y (a box's mesh is in its own frame, so the node rotation is the
//   yaw), with a mesh with normals: a box, or a cylinder of kCylinderSegments sides. One material
//   per kind: grey for buildings and tall things (planned, or at least kTallHeight high), muted
//   green for the rest above kKneeHeight, orange for the low ones an actor may step over.
// - Actors: a node named after the actor (the armature, no transform) holds the joint nodes, which
//   mirror the Skeleton: same names, same parents, rest offsets as translations. A skinned mesh
//   node
//   `<actor>_body` sits at the scene root without a transform, as glTF requires: a simple body of
//   one tapered box per bone segment (parent joint to child joint, leaf to end site), every vertex
//   wholly weighted to the segment's parent joint. Inverse bind matrices come from the rest pose.
// - Animation: one glTF animation, kAnimationName, with every actor's channels (importers play one
//   animation at a time; Blender makes only the first active), LINEAR: each actor's root joint
//   translation (Pose::root_position) and every joint's rotation at every frame, frame i at i / fps
//   seconds (actors may differ in fps and length). Quaternions are written unit length and
//   sign-continuous from frame to frame.
//
// What the Khronos glTF-Validator insists on, and we do: min/max on POSITION and animation input
// accessors, no `target` on animation or inverse-bind-matrix buffer views, unit quaternions, every
// buffer view 4-byte aligned. The same input gives the same bytes.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "tauwalk/animation/clip.h"
#include "tauwalk/animation/skeleton.h"
#include "tauwalk/core/result.h"
#include "tauwalk/world/world.h"

namespace tauwalk::io {

inline constexpr int kCylinderSegments = 24;  // Sides of a cylinder's mesh.
inline constexpr double kTallHeight = 2.0;    // From this height an obstacle is drawn grey. [m]
inline constexpr double kKneeHeight = 0.5;    // Up to this height an obstacle is drawn orange. [m]
inline constexpr const char* kAnimationName = "walk";  // The one animation, when there are actors.

// One animated actor to export.
struct GltfActor {
  std::string name;              // Names the armature node and `<name>_body`. [non-empty]
  animation::Skeleton skeleton;  // One root, at index 0; parents before children.
  animation::Clip clip;          // At least one frame; one rotation per joint in every frame.
};

// The whole .glb file. Errors (kInvalidValue, `path` naming the actor and field, e.g.
// "/actors/0/clip/frames/12/rotations/3"): an empty name or skeleton, a joint whose parent is not
// an earlier joint, fps not finite and > 0, no frames, a frame with the wrong number of rotations,
// a value that is not finite, a zero quaternion.
Result<std::vector<std::uint8_t>> WriteGlb(const world::World& world,
                                           std::span<const GltfActor> actors);

}  // namespace tauwalk::io
