// Scenes for the navigation tests: planned and unplanned boxes and discs on open ground, and the
// geometric checks a route must pass.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "support/obstacles.h"
#include "tauwalk/navigation/navmesh.h"
#include "tauwalk/scene/scene_desc.h"
#include "tauwalk/world/obstacle.h"
#include "tauwalk/world/world.h"

namespace tauwalk::test_support {

// Tall enough to be planned around whatever its footprint, unless `planned` says otherwise.
inline scene::ObstacleDesc Box(std::string id, Vec2 center, Vec2 size, double yaw_deg = 0.0,
                               std::optional<bool> planned = std::nullopt) {
  return test_support::BoxObstacle(std::move(id), center, size, 3.0, yaw_deg, planned);
}

inline scene::ObstacleDesc Disc(std::string id, Vec2 center, double radius,
                                std::optional<bool> planned = std::nullopt) {
  return test_support::CylinderObstacle(std::move(id), center, radius, 1.0, planned);
}

// A wall from `a` to `b` (its centre line), `thickness` thick: a planned box.
inline scene::ObstacleDesc Wall(std::string id, Vec2 a, Vec2 b, double thickness = 0.5) {
  const Vec2 d = b - a;
  return Box(std::move(id), 0.5 * (a + b), {d.norm(), thickness}, RadToDeg(DirectionToYaw(d)),
             true);
}

inline scene::SceneDesc Scene(std::vector<scene::ObstacleDesc> obstacles) {
  scene::SceneDesc s;
  s.name = "navigation-test";
  s.obstacles = std::move(obstacles);
  return s;
}

// The smallest distance from the route's walking lines to any planned obstacle's footprint,
// sampled every `step`, up to kClearanceCap (farther is reported as the cap). [m]
inline constexpr double kClearanceCap = 2.0;
inline double MinClearance(const world::World& world, const std::vector<Vec2>& corners,
                           double step = 0.005) {
  double clearance = kClearanceCap;
  std::vector<ObstacleId> near;
  auto check = [&](const Vec2& p) {
    world.QueryDisc(p, kClearanceCap, near);
    for (const ObstacleId id : near) {
      const world::Obstacle& o = world.obstacle(id);
      if (o.planned) clearance = std::min(clearance, world::DistanceTo(o, p));
    }
  };
  if (corners.size() == 1) check(corners.front());
  for (std::size_t k = 1; k < corners.size(); ++k) {
    const Vec2 a = corners[k - 1], b = corners[k];
    const int n = std::max(1, int(std::ceil((b - a).norm() / step)));
    for (int i = 0; i <= n; ++i) check(a + (b - a) * (double(i) / n));
  }
  return clearance;
}

// Route length recomputed from its corners. [m]
inline double Length(const std::vector<Vec2>& corners) {
  double length = 0.0;
  for (std::size_t k = 1; k < corners.size(); ++k) length += (corners[k] - corners[k - 1]).norm();
  return length;
}

}  // namespace tauwalk::test_support
