#include "scene/footprint.h"

#include <cmath>

namespace tauwalk::scene {

bool FootprintContains(const ObstacleDesc& obstacle, const Vec2& point) {
  const Vec2 offset = point - obstacle.center;
  if (obstacle.shape == Shape::kCylinder) {
    return std::hypot(offset.x(), offset.y()) <= obstacle.radius;
  }
  // Into the box frame: undo the yaw. A positive yaw turns +X toward -Z (RotateByYaw), so the
  // inverse is lx = cos·dx − sin·dz, lz = sin·dx + cos·dz, exactly as bvhcheck.py writes it.
  const double yaw = DegToRad(obstacle.yaw_deg);
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double lx = c * offset.x() - s * offset.y();
  const double lz = s * offset.x() + c * offset.y();
  return std::abs(lx) <= 0.5 * obstacle.size.x() && std::abs(lz) <= 0.5 * obstacle.size.y();
}

}  // namespace tauwalk::scene
