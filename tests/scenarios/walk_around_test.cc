// Walk-around behaviours.
#include <gtest/gtest.h>

#include <cmath>

#include "scenarios/scenario_runner.h"
#include "tauwalk/record/locomotion_record.h"

namespace tauwalk::test_support {
namespace {

// The body's side keeps 0.30 m from what it walks around (Hackney & Cinelli 2013).
constexpr double kSideClearanceM = 0.30;
constexpr double kClearanceToleranceM = 0.01;

// Largest heading change from one footstep to the next. [deg]
double LargestTurnPerStep(const record::ActorRecord& a) {
  double largest = 0.0;
  for (std::size_t i = 1; i < a.footsteps.size(); ++i) {
    largest = std::max(
        largest, std::abs(RadToDeg(WrapAngle(a.footsteps[i].to_yaw - a.footsteps[i - 1].to_yaw))));
  }
  return largest;
}

void ExpectWalkedAround(const ScenarioRun& r, const std::string& obstacle) {
  ExpectCleanWalk(r);
  const record::Decision* d = r.decision("walker", obstacle);
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->action, record::Action::kWalkAround);
  // Decided a few seconds ahead, by time-to-contact.
  EXPECT_GT(d->tau_s, 2.0);
  EXPECT_LE(d->tau_s, 3.0);
  EXPECT_EQ(r.crossing("walker", obstacle), nullptr);
  EXPECT_GE(r.actor("walker").walk_around_min_side_clearance_m,
            kSideClearanceM - kClearanceToleranceM);
  EXPECT_LE(LargestTurnPerStep(r.record("walker")), 30.0 + 1e-6);
}

TEST(WalkAroundTest, WalksAroundLetterBox) {
  const ScenarioRun r = RunSceneFile("letter_box.json");
  ExpectWalkedAround(r, "letter_box");
  // The box stands 0.15 m to the right of the line (+z is to the right when walking along +x), so
  // the smaller deviation passes it on the left, at z < 0.
  const record::ActorRecord& walker = r.record("walker");
  const record::RootKey abreast = record::RootAt(walker, walker.root.front().t + 7.0 / walker.body.speed);
  EXPECT_LT(abreast.position.y(), 0.0);
}

TEST(WalkAroundTest, WalksAroundLampPost) {
  const ScenarioRun r = RunSceneFile("lamp_post.json");
  ExpectWalkedAround(r, "lamp_post");
}

TEST(WalkAroundTest, HeadsBackToTheGoalAfterwards) {
  const ScenarioRun r = RunSceneFile("letter_box.json");
  const record::ActorRecord& walker = r.record("walker");
  // The last footsteps point at the goal again.
  const record::Footstep& last = walker.footsteps[walker.footsteps.size() - 3];
  const Vec2 to_goal = walker.goal - last.to;
  EXPECT_LT(std::abs(RadToDeg(WrapAngle(DirectionToYaw(to_goal) - last.to_yaw))), 10.0);
}

}  // namespace
}  // namespace tauwalk::test_support
