// Small inputs for the exporters' tests (tests/io/gltf_test.cc and the consumer tests here): a
// world with one obstacle of every kind and shape, and a hand-built walking figure, so that these
// tests do not depend on the skeleton builder or pose synthesis.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "support/obstacles.h"
#include "tauwalk/animation/clip.h"
#include "tauwalk/animation/skeleton.h"
#include "tauwalk/io/gltf.h"
#include "tauwalk/scene/scene_desc.h"
#include "tauwalk/world/world.h"

namespace tauwalk::test_support {

// DESIGN.md's kerbside scene plus a crate (a middle-height yawed box).
inline scene::SceneDesc KerbsideScene() {
  scene::SceneDesc scene;
  scene.name = "kerbside";
  const auto box = [&](const char* id, Vec2 center, Vec2 size, double height, double yaw_deg) {
    scene.obstacles.push_back(test_support::BoxObstacle(id, center, size, height, yaw_deg));
  };
  const auto cylinder = [&](const char* id, Vec2 center, double radius, double height) {
    scene.obstacles.push_back(test_support::CylinderObstacle(id, center, radius, height));
  };
  box("shop", {10, 6}, {12, 4}, 6, 0);
  cylinder("post", {6, 1.2}, 0.08, 3.5);
  cylinder("can", {9, 0.1}, 0.035, 0.12);
  box("rail", {14, 0}, {0.06, 2.0}, 0.3, 20);
  box("crate", {4, -2}, {0.8, 0.5}, 0.9, -35);
  return scene;
}

// A 15-joint figure in the rest pose of animation/skeleton.h (facing +Z, left is +X): a spine to
// the head, one arm, two legs. Joints with end sites: Head, LeftHand, both ToeBases.
inline animation::Skeleton HandBuiltSkeleton() {
  animation::Skeleton s;
  const auto add = [&](const char* name, int parent, Vec3 offset) {
    s.joints.push_back({name, parent, offset, Vec3::Zero(), false});
    return static_cast<int>(s.joints.size()) - 1;
  };
  const auto end = [&](int joint, Vec3 end_site) {
    s.joints[joint].end_site = end_site;
    s.joints[joint].has_end_site = true;
  };
  const int hips = add("Hips", -1, {0, 0.93, 0});
  const int spine = add("Spine", hips, {0, 0.2, 0});
  const int neck = add("Neck", spine, {0, 0.3, 0});
  const int head = add("Head", neck, {0, 0.1, 0});
  end(head, {0, 0.22, 0});
  const int arm = add("LeftArm", neck, {0.18, -0.02, 0});
  const int fore = add("LeftForeArm", arm, {0.3, 0, 0});
  const int hand = add("LeftHand", fore, {0.25, 0, 0});
  end(hand, {0.18, 0, 0});
  for (const double side : {1.0, -1.0}) {
    const std::string prefix = side > 0 ? "Left" : "Right";
    const int up = add((prefix + "UpLeg").c_str(), hips, {side * 0.09, 0, 0});
    const int leg = add((prefix + "Leg").c_str(), up, {0, -0.43, 0});
    const int foot = add((prefix + "Foot").c_str(), leg, {0, -0.42, 0});
    const int toe = add((prefix + "ToeBase").c_str(), foot, {0, -0.05, 0.14});
    end(toe, {0, 0, 0.07});
  }
  return s;
}

// `frames` frames at `fps` of the figure walking along +Z at 1.3 m/s from `start` ([x, z]), the
// legs swinging about X and the spine twisting about Y. Rotations are unit quaternions.
inline animation::Clip HandBuiltClip(const animation::Skeleton& skeleton, int frames, double fps,
                                     Vec2 start) {
  animation::Clip clip;
  clip.fps = fps;
  for (int f = 0; f < frames; ++f) {
    const double t = f / fps;
    const double phase = 2.0 * 3.14159265358979 * t / 1.1;  // one stride per 1.1 s
    animation::Pose pose;
    pose.root_position = {start.x(), 0.93 + 0.02 * std::cos(2 * phase), start.y() + 1.3 * t};
    for (const animation::Joint& joint : skeleton.joints) {
      const auto about = [](double angle, const Vec3& axis) {
        return animation::Quat(Eigen::AngleAxisd(angle, axis));
      };
      animation::Quat q = animation::Quat::Identity();
      if (joint.name == "LeftUpLeg") q = about(0.4 * std::sin(phase), Vec3::UnitX());
      if (joint.name == "RightUpLeg") q = about(-0.4 * std::sin(phase), Vec3::UnitX());
      if (joint.name.ends_with("Leg") && !joint.name.ends_with("UpLeg")) {
        q = about(0.3 + 0.3 * std::sin(phase), Vec3::UnitX());
      }
      if (joint.name == "Spine") q = about(0.15 * std::sin(phase), Vec3::UnitY());
      // Makes the arm hang down instead of out sideways, then swing.
      if (joint.name == "LeftArm") {
        q = about(-0.4 * std::sin(phase), Vec3::UnitX()) * about(-1.3, Vec3::UnitZ());
      }
      pose.rotations.push_back(q);
    }
    clip.frames.push_back(std::move(pose));
  }
  return clip;
}

inline io::GltfActor HandBuiltActor(const std::string& name, int frames = 40, double fps = 30.0,
                                    Vec2 start = {0, 0}) {
  io::GltfActor actor;
  actor.name = name;
  actor.skeleton = HandBuiltSkeleton();
  actor.clip = HandBuiltClip(actor.skeleton, frames, fps, start);
  return actor;
}

}  // namespace tauwalk::test_support
