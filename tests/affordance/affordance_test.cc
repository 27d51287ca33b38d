#include "tauwalk/affordance/affordance.h"

#include "tauwalk/gait/footstep_planner.h"

#include <gtest/gtest.h>

#include "support/obstacles.h"

namespace tauwalk::affordance {
namespace {

constexpr double kDt = 1.0 / 60.0;

body::Body BodyOf(double height) { return body::MakeBody(height, 1.35).value(); }

// What the actor perceives of a box `depth` deep and `height` high, 3 m ahead.
perception::Percept PerceiveBox(const body::Body& b, double height, double depth) {
  const world::Obstacle o = world::MakeObstacle(
      test_support::BoxObstacle("box", {3.0 + 0.5 * depth, 0.0}, {depth, 2.0}, height),
      ObstacleId(0));
  perception::Eye now;
  now.height = b.eye_height;
  perception::Eye before = now;
  before.position = {-b.speed * kDt, 0.0};
  return perception::PerceiveObstacle(o, before, now, kDt, 0.12, {}).value();
}

record::Action DecideFor(double actor_height, double obstacle_height, double depth = 0.06) {
  const body::Body b = BodyOf(actor_height);
  return Decide(PerceiveBox(b, obstacle_height, depth), b, {}, gait::MaxCrossingDepthInSteps(b, {})).action;
}

TEST(AffordanceTest, BodyScaledRailIsSteppedOverByATallActorAndWalkedAroundByAShortOne) {
  // 0.33 m against leg lengths of 0.53 H: 0.33 / 1.03 = 0.32 and 0.33 / 0.80 = 0.42.
  EXPECT_EQ(DecideFor(1.95, 0.33), record::Action::kStepOver);
  EXPECT_EQ(DecideFor(1.50, 0.33), record::Action::kWalkAround);
}

TEST(AffordanceTest, ThresholdIsFourTenthsOfLegLength) {
  const double leg = BodyOf(1.75).leg_length;
  EXPECT_EQ(DecideFor(1.75, 0.39 * leg), record::Action::kStepOver);
  EXPECT_EQ(DecideFor(1.75, 0.41 * leg), record::Action::kWalkAround);
}

TEST(AffordanceTest, UsesThePerceivedHeightOverLeg) {
  const body::Body b = BodyOf(1.75);
  const Verdict v = Decide(PerceiveBox(b, 0.2, 0.06), b, {}, gait::MaxCrossingDepthInSteps(b, {}));
  EXPECT_NEAR(v.height_over_leg, 0.2 / b.leg_length, 0.002);
  EXPECT_NE(v.reason.view().find("L <"), std::string_view::npos);
}

TEST(AffordanceTest, ALowObstacleTooDeepForOneStepIsWalkedAround) {
  const body::Body b = BodyOf(1.75);
  const double limit_m = gait::MaxCrossingDepthInSteps(b, {}) * b.step_length;
  EXPECT_EQ(DecideFor(1.75, 0.1, limit_m - 0.03), record::Action::kStepOver);
  EXPECT_EQ(DecideFor(1.75, 0.1, limit_m + 0.05), record::Action::kWalkAround);
}

TEST(AffordanceTest, DepthLimitFollowsFromFootAndLongestStep) {
  const body::Body b = BodyOf(1.75);
  const gait::GaitConfig g;
  const double expected = 2.0 * ((1.0 - g.lead_fraction) * 2.0 * g.max_step_ratio -
                                 (b.heel_behind_centre + g.edge_margin_m) / b.step_length);
  EXPECT_NEAR(gait::MaxCrossingDepthInSteps(b, g), expected, 1e-12);
  // About half a metre for an adult.
  EXPECT_GT(gait::MaxCrossingDepthInSteps(b, g) * b.step_length, 0.45);
  EXPECT_LT(gait::MaxCrossingDepthInSteps(b, g) * b.step_length, 0.55);
}

}  // namespace
}  // namespace tauwalk::affordance
