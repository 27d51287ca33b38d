#include "tauwalk/scene/scene_desc.h"

namespace tauwalk::scene {
namespace {

// DESIGN.md: the route planner knows buildings and cars in advance, things whose footprint is at
// least this wide both ways; smaller things (lamp posts, boxes, cans) are met reactively, as in the
// paper. [m]
constexpr double kPlannedMinExtent = 1.0;

}  // namespace

bool IsPlanned(const ObstacleDesc& obstacle) {
  if (obstacle.planned.has_value()) return *obstacle.planned;
  if (obstacle.shape == Shape::kCylinder) return 2.0 * obstacle.radius >= kPlannedMinExtent;
  return obstacle.size.x() >= kPlannedMinExtent && obstacle.size.y() >= kPlannedMinExtent;
}

}  // namespace tauwalk::scene
