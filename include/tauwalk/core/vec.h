// 2-D ground-plane vectors and angles. A 2-D position is [x, z] (DESIGN.md conventions): the ground
// is the XZ plane, Y is up, and a yaw is a right-handed rotation about +Y, so yaw 0 faces +X and a
// positive yaw turns +X toward -Z.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <numbers>

namespace tauwalk {

using Vec2 = Eigen::Vector2d;  // [x, z] on the ground. [m]
using Vec3 = Eigen::Vector3d;  // [x, y, z], y up. [m]

inline constexpr double kPi = std::numbers::pi;
inline constexpr double DegToRad(double deg) { return deg * kPi / 180.0; }
inline constexpr double RadToDeg(double rad) { return rad * 180.0 / kPi; }

// Unit ground direction for a yaw: yaw 0 -> [1, 0], yaw +90 deg -> [0, -1].
inline Vec2 YawToDirection(double yaw_rad) { return {std::cos(yaw_rad), -std::sin(yaw_rad)}; }

// Yaw of a ground direction (need not be unit length). [rad] in (-pi, pi]
inline double DirectionToYaw(const Vec2& d) { return std::atan2(-d.y(), d.x()); }

// Rotates a ground vector by a yaw (about +Y).
inline Vec2 RotateByYaw(const Vec2& v, double yaw_rad) {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  return {c * v.x() + s * v.y(), -s * v.x() + c * v.y()};
}

// The ground direction 90 degrees to the left of `d` when facing along it (the side a positive yaw
// turns toward): left of +X is -Z.
inline Vec2 LeftOf(const Vec2& d) { return {d.y(), -d.x()}; }

// Wraps an angle to (-pi, pi].
inline double WrapAngle(double a) {
  a = std::remainder(a, 2.0 * kPi);
  return a <= -kPi ? a + 2.0 * kPi : a;
}

inline bool IsFinite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

}  // namespace tauwalk
