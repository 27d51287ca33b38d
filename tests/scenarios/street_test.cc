// The built-in street, as `tauwalk run` walks it with no scene file.
#include <gtest/gtest.h>

#include "scenarios/scenario_runner.h"
#include "tauwalk/scene/builtin_scenes.h"

namespace tauwalk::test_support {
namespace {

const ScenarioRun& Street() {
  static const ScenarioRun* run = new ScenarioRun(RunScene(scene::StreetScene()));
  return *run;
}

TEST(StreetTest, ReachesTheGoalWithoutTouchingAnything) { ExpectCleanWalk(Street()); }

TEST(StreetTest, StepsOverEveryLowObjectInItsWay) {
  const ScenarioRun& r = Street();
  for (const char* name : {"drinks_can", "planter", "hose", "low_rail"}) {
    SCOPED_TRACE(name);
    const record::Decision* d = r.decision("walker", name);
    ASSERT_NE(d, nullptr);
    EXPECT_EQ(d->action, record::Action::kStepOver);
    const eval::CrossingFigures* c = r.crossing("walker", name);
    ASSERT_NE(c, nullptr);
    ExpectHumanLikeCrossing(*c, r.record("walker"));
  }
  EXPECT_EQ(r.actor("walker").step_overs, 4);
}

TEST(StreetTest, WalksAroundEveryLampPostAndLetterBoxInItsWay) {
  const ScenarioRun& r = Street();
  for (const char* name : {"lamp_post_1", "letter_box", "lamp_post_2"}) {
    SCOPED_TRACE(name);
    const record::Decision* d = r.decision("walker", name);
    ASSERT_NE(d, nullptr);
    EXPECT_EQ(d->action, record::Action::kWalkAround);
    EXPECT_EQ(r.crossing("walker", name), nullptr);
  }
  EXPECT_GE(r.actor("walker").walk_around_min_side_clearance_m, 0.29);
}

TEST(StreetTest, IgnoresWhatIsBesideThePath) {
  const ScenarioRun& r = Street();
  EXPECT_EQ(r.decision("walker", "lamp_post_3"), nullptr);
  EXPECT_EQ(r.decision("walker", "drinks_can_2"), nullptr);
  for (const char* building : {"shop_north_1", "bank_south", "flats_south"}) {
    EXPECT_EQ(r.decision("walker", building), nullptr) << building;
  }
}

TEST(StreetTest, GaitIsInTheHumanRanges) {
  const eval::GaitFigures& g = Street().actor("walker").gait;
  // human-locomotion-data.md section 3: 1.27-1.46 m/s, 105-120 steps/min, step ~0.41-0.45 H,
  // stance ~60 % of the cycle, double support ~20 %, normal minimum toe clearance 1.9 +- 0.5 cm.
  EXPECT_GT(g.speed_mps, 1.25);
  EXPECT_LT(g.speed_mps, 1.45);
  EXPECT_GT(g.cadence_steps_per_min, 105.0);
  EXPECT_LT(g.cadence_steps_per_min, 120.0);
  EXPECT_NEAR(g.step_length_median_m / 1.75, 0.415, 0.01);
  EXPECT_NEAR(g.stance_fraction, 0.60, 0.03);
  EXPECT_NEAR(g.double_support_fraction, 0.20, 0.04);
  EXPECT_NEAR(g.step_width_median_m, 0.10, 0.02);
  const double mtc = Street().actor("walker").normal_swing_min_clearance_m;
  EXPECT_GE(mtc, 0.014);
  EXPECT_LE(mtc, 0.024);
}

}  // namespace
}  // namespace tauwalk::test_support
