#include "tauwalk/core/vec.h"

#include <gtest/gtest.h>

namespace tauwalk {
namespace {

constexpr double kTolerance = 1e-12;

TEST(VecTest, YawFollowsTheConventions) {
  // Yaw 0 faces +X; a positive yaw turns +X toward -Z (right-handed about +Y).
  EXPECT_NEAR((YawToDirection(0.0) - Vec2(1, 0)).norm(), 0.0, kTolerance);
  EXPECT_NEAR((YawToDirection(kPi / 2) - Vec2(0, -1)).norm(), 0.0, kTolerance);
  EXPECT_NEAR(DirectionToYaw({0, -1}), kPi / 2, kTolerance);
  EXPECT_NEAR((RotateByYaw({1, 0}, kPi / 2) - Vec2(0, -1)).norm(), 0.0, kTolerance);
  EXPECT_NEAR((LeftOf({1, 0}) - Vec2(0, -1)).norm(), 0.0, kTolerance);
}

TEST(VecTest, WrapAngleStaysWithinHalfATurn) {
  EXPECT_NEAR(WrapAngle(3 * kPi / 2), -kPi / 2, kTolerance);
  EXPECT_NEAR(WrapAngle(-3 * kPi / 2), kPi / 2, kTolerance);
  EXPECT_NEAR(WrapAngle(-kPi), kPi, kTolerance);
}

}  // namespace
}  // namespace tauwalk
