#include "tauwalk/body/body.h"

#include <gtest/gtest.h>

namespace tauwalk::body {
namespace {

constexpr double kTight = 1e-12;

TEST(BodyTest, ProportionsFollowTheAnthropometryTable) {
  const Body b = MakeBody(1.75, 1.35).value();
  EXPECT_NEAR(b.eye_height, 0.936 * 1.75, kTight);
  EXPECT_NEAR(b.leg_length, 0.53 * 1.75, kTight);
  EXPECT_NEAR(b.foot_length, 0.152 * 1.75, kTight);
  EXPECT_NEAR(b.shoulder_width, 0.259 * 1.75, kTight);
  EXPECT_NEAR(b.heel_behind_centre + b.toe_ahead_of_centre, b.foot_length, kTight);
}

TEST(BodyTest, NormalGaitIsInTheHumanRanges) {
  const Body b = MakeBody(1.75, 1.35).value();
  // Step length about 0.41-0.45 H, cadence 105-120 steps/min (human-locomotion-data.md, section 3).
  EXPECT_NEAR(b.step_length / b.height, 0.415, 0.005);
  EXPECT_GE(b.cadence_steps_per_min(), 105.0);
  EXPECT_LE(b.cadence_steps_per_min(), 120.0);
  EXPECT_NEAR(b.step_length / b.step_time, 1.35, kTight);
  // Stance ~60 % of the cycle: each double support ~10 % of the cycle, ~20 % of a step.
  EXPECT_NEAR(b.double_support, 0.19, 0.02);
  EXPECT_NEAR(b.step_width, 0.10, 0.005);
}

TEST(BodyTest, FasterWalkingLengthensTheStep) {
  const Body slow = MakeBody(1.75, 1.0).value();
  const Body fast = MakeBody(1.75, 1.7).value();
  EXPECT_LT(slow.step_length, fast.step_length);
  EXPECT_LT(fast.step_time, slow.step_time);
}

TEST(BodyTest, EveryFigureCanBeOverridden) {
  scene::BodyOverrides o;
  o.eye_height = 1.6;
  o.leg_length = 0.9;
  o.foot_length = 0.27;
  o.shoulder_width = 0.46;
  o.step_length = 0.7;
  o.step_time = 0.5;
  o.step_width = 0.12;
  const Body b = MakeBody(1.75, 1.35, o).value();
  EXPECT_EQ(b.eye_height, 1.6);
  EXPECT_EQ(b.leg_length, 0.9);
  EXPECT_EQ(b.foot_length, 0.27);
  EXPECT_EQ(b.shoulder_width, 0.46);
  EXPECT_EQ(b.step_length, 0.7);
  EXPECT_EQ(b.step_time, 0.5);
  EXPECT_EQ(b.step_width, 0.12);
  EXPECT_NEAR(b.speed, 1.4, kTight);
}

TEST(BodyTest, ABodyThatCannotStandIsAnErrorNamingTheField) {
  scene::BodyOverrides o;
  o.leg_length = 2.0;  // above the eye
  const Result<Body> r = MakeBody(1.75, 1.35, o);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.errors().front().path, "/body/leg_length");
}

}  // namespace
}  // namespace tauwalk::body
