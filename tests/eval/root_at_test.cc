// record::RootAt, which the metrics sample for body contacts and side clearances: straight between
// keys of one heading, a circular arc between keys whose headings differ.
#include <gtest/gtest.h>

#include <cmath>

#include "eval/eval_test_util.h"
#include "tauwalk/eval/metrics.h"
#include "tauwalk/record/locomotion_record.h"

namespace tauwalk::eval {
namespace {

using test_support::Key;
using test_support::MakeActor;

constexpr double kTol = 1e-12;

TEST(RootAt, StraightBetweenKeysOfOneHeading) {
  record::ActorRecord a = MakeActor("walker", {0.0, -0.05}, {0.0, 0.05});
  a.root = {Key(1.0, {0.0, 0.0}, 1.5), Key(3.0, {3.0, 0.0}, 0.0)};
  const record::RootKey mid = record::RootAt(a, 2.0);
  EXPECT_NEAR(mid.position.x(), 1.5, kTol);
  EXPECT_NEAR(mid.position.y(), 0.0, kTol);
  EXPECT_NEAR(mid.speed, 1.5, kTol);
  EXPECT_NEAR(mid.t, 2.0, kTol);
}

TEST(RootAt, QuarterTurnIsACircularArc) {
  // Radius 1 m: speed pi/2 m/s turning 90 degrees (toward -Z) in 1 s.
  record::ActorRecord a = MakeActor("walker", {0.0, -0.05}, {0.0, 0.05});
  a.root = {Key(0.0, {0.0, 0.0}, kPi / 2), Key(1.0, {1.0, -1.0}, 0.0, kPi / 2)};
  const record::RootKey half = record::RootAt(a, 0.5);
  EXPECT_NEAR(half.yaw, kPi / 4, kTol);
  // On the circle of centre (0, -1): (sin 45, cos 45 - 1).
  EXPECT_NEAR(half.position.x(), std::sqrt(0.5), kTol);
  EXPECT_NEAR(half.position.y(), std::sqrt(0.5) - 1.0, kTol);
  const record::RootKey almost = record::RootAt(a, 1.0 - 1e-9);
  EXPECT_NEAR(almost.position.x(), 1.0, 1e-8);
  EXPECT_NEAR(almost.position.y(), -1.0, 1e-8);
}

TEST(RootAt, ClampsToTheRecordedSpan) {
  record::ActorRecord a = MakeActor("walker", {0.0, -0.05}, {0.0, 0.05});
  a.root = {Key(1.0, {0.0, 0.0}, 1.0), Key(2.0, {1.0, 0.0}, 0.0)};
  EXPECT_NEAR(record::RootAt(a, -5.0).position.x(), 0.0, kTol);
  EXPECT_NEAR(record::RootAt(a, 50.0).position.x(), 1.0, kTol);
}

TEST(RootAt, PathLengthOfAnArcIsSpeedTimesTime) {
  // The metrics' distance is key speed x duration: a quarter circle of radius 1 m is pi/2 m.
  record::ActorRecord a = MakeActor("walker", {0.0, -0.05}, {0.0, 0.05});
  a.root = {Key(0.0, {0.0, 0.0}, kPi / 2), Key(1.0, {1.0, -1.0}, 0.0, kPi / 2)};
  const RunMetrics m = Evaluate(test_support::MakeWorld({}), test_support::MakeRun({a}));
  EXPECT_NEAR(m.actors[0].gait.distance_m, kPi / 2, kTol);
}

}  // namespace
}  // namespace tauwalk::eval
