// BVH (Biovision hierarchy) export and a strict reader for round trips.
//
// What we write, so that line-based readers (three.js's BVHLoader, Blender, MotionBuilder,
// shared/tools/bvhcheck.py) all take it:
// - `{` and `}` alone on their lines; one keyword per line; tab indentation.
// - OFFSETs and root positions in metres, world axes (Y up; the rest pose faces +Z).
// - The root has 6 channels `Xposition Yposition Zposition Zrotation Xrotation Yrotation`, every
//   other joint 3: `Zrotation Xrotation Yrotation`. Rotations are in degrees, intrinsic, applied
//   in channel order: R = Rz(z) * Rx(x) * Ry(y), relative to the parent. The position channels
//   replace the root's OFFSET (which holds its rest position).
// - An `End Site` on every leaf joint (a zero offset if the skeleton gives none).
// - `Frames: N` equals the number of motion lines; `Frame Time:` is 1/fps with 8 decimals.
// - Numbers with `.` decimals whatever the locale (std::to_chars), fixed notation, no exponents:
//   lengths to 7 decimals (0.1 um), angles to 6.
// - Euler angles stay continuous from frame to frame (of the equivalent triples, the one nearest
//   the previous frame's), so interpolated animation curves do not spin through 360 degrees.
#pragma once

#include <string>
#include <string_view>

#include "tauwalk/animation/clip.h"
#include "tauwalk/animation/skeleton.h"
#include "tauwalk/core/result.h"

namespace tauwalk::io {

// The whole file as text. Joints are written depth first from the root (the skeleton's own order
// when it is depth first, as MakeSkeleton's is). Every frame must hold one unit rotation per joint,
// the skeleton must have exactly one root, at index 0, and joint names must be single words
// (checked by assertion: these are programming errors, not bad input).
std::string BvhToText(const animation::Skeleton& skeleton, const animation::Clip& clip);

struct BvhAnimation {
  animation::Skeleton skeleton;  // Joints in file order (depth first).
  // fps = 1 / Frame Time, or the whole rate that would be written as that Frame Time (0.01666667
  // reads as 60); root_position from the root's position channels.
  animation::Clip clip;
};

// Reads a BVH file's text. Strict: one root; the root has 3 position and 3 rotation channels, every
// other joint exactly 3 rotation channels (each set in any order); an End Site on every leaf and
// only there; exactly `Frames:` motion lines, each with one finite number per channel; a Frame Time
// > 0. Errors are kSyntax (or kUnsupported for well-formed channel layouts we do not read) with the
// line number in the message: "line 12: expected ...".
Result<BvhAnimation> ParseBvh(std::string_view text);

}  // namespace tauwalk::io
