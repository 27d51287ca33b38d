// Obstacles and scenes for tests, described as a scene file would give them.
#pragma once

#include <optional>
#include <string>
#include <utility>

#include "tauwalk/core/vec.h"
#include "tauwalk/scene/scene_desc.h"

namespace tauwalk::test_support {

// A box: its footprint centred at `center`, `size` along its own x and z, turned by `yaw_deg`.
inline scene::ObstacleDesc BoxObstacle(std::string id, Vec2 center, Vec2 size, double height,
                                       double yaw_deg = 0.0,
                                       std::optional<bool> planned = std::nullopt) {
  scene::ObstacleDesc d;
  d.id = std::move(id);
  d.shape = scene::Shape::kBox;
  d.center = center;
  d.size = size;
  d.height = height;
  d.yaw_deg = yaw_deg;
  d.planned = planned;
  return d;
}

// An upright cylinder standing on `center`.
inline scene::ObstacleDesc CylinderObstacle(std::string id, Vec2 center, double radius,
                                            double height,
                                            std::optional<bool> planned = std::nullopt) {
  scene::ObstacleDesc d;
  d.id = std::move(id);
  d.shape = scene::Shape::kCylinder;
  d.center = center;
  d.radius = radius;
  d.height = height;
  d.planned = planned;
  return d;
}

// One walker, "walker", from the origin to `goal` across open ground: the scene "open".
inline scene::SceneDesc OpenGround(Vec2 goal = {10.0, 0.0}) {
  scene::SceneDesc s;
  s.name = "open";
  scene::ActorDesc a;
  a.id = "walker";
  a.goal = goal;
  s.actors.push_back(a);
  return s;
}

}  // namespace tauwalk::test_support
