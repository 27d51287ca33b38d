// Step-over behaviours: each scene in scenes/ is walked end to end and measured from its footsteps.
#include <gtest/gtest.h>

#include "scenarios/scenario_runner.h"

namespace tauwalk::test_support {
namespace {

TEST(StepOverTest, StepsOverCan) {
  const ScenarioRun r = RunSceneFile("can.json");
  ExpectCleanWalk(r);
  const record::Decision* d = r.decision("walker", "drinks_can");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->action, record::Action::kStepOver);
  const eval::CrossingFigures* c = r.crossing("walker", "drinks_can");
  ASSERT_NE(c, nullptr);
  ExpectHumanLikeCrossing(*c, r.record("walker"));
}

TEST(StepOverTest, StepsOverAHoseLyingAtAnAngle) {
  const ScenarioRun r = RunSceneFile("hose.json");
  ExpectCleanWalk(r);
  const eval::CrossingFigures* c = r.crossing("walker", "hose");
  ASSERT_NE(c, nullptr);
  ExpectHumanLikeCrossing(*c, r.record("walker"));
}

TEST(StepOverTest, TallerActorStepsOverWhatShorterWalksAround) {
  // The same 0.33 m rail: 0.33 / 1.03 = 0.32 leg lengths for a 1.95 m actor, 0.33 / 0.80 = 0.42
  // for a 1.50 m one.
  const ScenarioRun r = RunSceneFile("rail_body_scaled.json");
  ExpectCleanWalk(r);
  const record::Decision* tall = r.decision("tall", "rail_tall_lane");
  const record::Decision* shorter = r.decision("short", "rail_short_lane");
  ASSERT_NE(tall, nullptr);
  ASSERT_NE(shorter, nullptr);
  EXPECT_EQ(tall->action, record::Action::kStepOver);
  EXPECT_NEAR(tall->height_over_leg, 0.32, 0.005);
  EXPECT_EQ(shorter->action, record::Action::kWalkAround);
  EXPECT_NEAR(shorter->height_over_leg, 0.42, 0.005);
  const eval::CrossingFigures* c = r.crossing("tall", "rail_tall_lane");
  ASSERT_NE(c, nullptr);
  ExpectHumanLikeCrossing(*c, r.record("tall"));
  EXPECT_EQ(r.crossing("short", "rail_short_lane"), nullptr);
  EXPECT_GE(r.actor("short").walk_around_min_side_clearance_m, 0.0);
}

TEST(StepOverTest, JustBelowFourTenthsOfLegLengthIsSteppedOverJustAboveIsWalkedAround) {
  const ScenarioRun r = RunSceneFile("threshold.json");
  ExpectCleanWalk(r);
  const record::Decision* below = r.decision("below", "box_0_39_leg");
  const record::Decision* above = r.decision("above", "box_0_41_leg");
  ASSERT_NE(below, nullptr);
  ASSERT_NE(above, nullptr);
  EXPECT_EQ(below->action, record::Action::kStepOver);
  EXPECT_NEAR(below->height_over_leg, 0.39, 0.002);
  EXPECT_EQ(above->action, record::Action::kWalkAround);
  EXPECT_NEAR(above->height_over_leg, 0.41, 0.002);
  ExpectHumanLikeCrossing(*r.crossing("below", "box_0_39_leg"), r.record("below"));
  EXPECT_EQ(r.crossing("above", "box_0_41_leg"), nullptr);
}

TEST(StepOverTest, LowButTooDeepForOneStepIsWalkedAround) {
  const ScenarioRun r = RunSceneFile("deep_platform.json");
  ExpectCleanWalk(r);
  const record::Decision* d = r.decision("walker", "platform");
  ASSERT_NE(d, nullptr);
  EXPECT_LT(d->height_over_leg, 0.4);
  EXPECT_EQ(d->action, record::Action::kWalkAround);
  EXPECT_EQ(r.crossing("walker", "platform"), nullptr);
}

TEST(StepOverTest, CansCloseTogetherAreSteppedOverInSequenceWithoutTouching) {
  const ScenarioRun r = RunSceneFile("close_cans.json");
  ExpectCleanWalk(r);
  const eval::CrossingFigures* first = r.crossing("walker", "can_1");
  const eval::CrossingFigures* second = r.crossing("walker", "can_2");
  ASSERT_NE(first, nullptr);
  ASSERT_NE(second, nullptr);
  ExpectHumanLikeCrossing(*first, r.record("walker"));
  // 0.9 m apart, the second can comes too soon for 0.80 / 0.35 with steps of 0.6-1.4 normal
  // lengths; it is still crossed by both feet, each clearing it.
  ASSERT_GE(second->trail_step, 0);
  EXPECT_GT(second->lead_clearance_m, 0.1);
  EXPECT_GT(second->trail_clearance_m, 0.1);
  const record::ActorRecord& walker = r.record("walker");
  const double nominal = walker.body.step_length;
  for (std::size_t i = 1; i < walker.footsteps.size(); ++i) {
    const double step = (walker.footsteps[i].to - walker.footsteps[i - 1].to).norm();
    if (i + 1 == walker.footsteps.size()) break;  // the closing step brings the feet together
    EXPECT_GE(step, 0.6 * nominal - 0.01) << "step " << i;
    EXPECT_LE(step, 1.4 * nominal + 0.01) << "step " << i;
  }
}

}  // namespace
}  // namespace tauwalk::test_support
