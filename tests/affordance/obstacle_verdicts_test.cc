// The affordance stage as a walker carries it: what it decides about the obstacles it perceives,
// when, and what becomes of a decision once the obstacle is passed, walked around or found not to
// be steppable after all. Percepts are made as sim/walker.cc makes them: perception::PerceiveAll
// through the feet's corridor from two eye positions one update apart, walking along +x.
#include "tauwalk/affordance/obstacle_verdicts.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "support/obstacles.h"
#include "tauwalk/gait/crossing_tracker.h"
#include "tauwalk/gait/footstep_planner.h"
#include "tauwalk/world/world.h"

namespace tauwalk::affordance {
namespace {

constexpr double kDt = 1.0 / 60.0;  // SimConfig's step. [s]
// Perceived heights are body-scaled image quantities, exact but for the projection's rounding.
constexpr double kHeightOverLegTolerance = 0.002;
// SteeringConfig::side_clearance_m: kept between the body's side and what it walks around. [m]
constexpr double kSideClearanceM = 0.30;

using test_support::BoxObstacle;
using test_support::CylinderObstacle;

body::Body BodyOf(double height) { return body::MakeBody(height, 1.35).value(); }

// What a body makes of obstacles, as sim::InitWalker works it out.
BodyLimits LimitsOf(const body::Body& b) {
  BodyLimits limits;
  limits.body_corridor_half_m = b.half_width() + kSideClearanceM;
  limits.max_depth_in_steps = gait::MaxCrossingDepthInSteps(b, {});
  return limits;
}

scene::SceneDesc SceneOf(std::vector<scene::ObstacleDesc> obstacles) {
  scene::SceneDesc s;
  s.name = "verdicts";
  s.obstacles = std::move(obstacles);
  return s;
}

// One walker walking along +x at its speed, its eye at `x`.
struct Walk {
  explicit Walk(const world::World& w) : world(w) {}

  const world::World& world;
  body::Body body = BodyOf(1.75);
  BodyLimits limits = LimitsOf(body);
  AffordanceConfig config;
  ObstacleVerdicts verdicts{world.obstacles().size()};
  std::vector<record::Decision> decisions;
  std::vector<perception::Percept> percepts;
  std::vector<ObstacleId> scratch;

  // Perceives from `x` (and where the eye was an update before) and decides, at time `t`.
  void LookFrom(double x, double t = 0.0) {
    perception::Eye now;
    now.position = {x, 0.0};
    now.height = body.eye_height;
    perception::Eye before = now;
    before.position = {x - body.speed * kDt, 0.0};
    perception::PerceiveAll(world, before, now, kDt,
                            gait::CrossingTracker::FeetCorridorHalfWidth(body), {}, percepts,
                            scratch);
    verdicts.Decide(percepts, body, limits, config, t, decisions);
  }
  // Where the eye is when the near edge at `near_x` is `tau` away.
  double EyeAtTau(double near_x, double tau) const { return near_x - tau * body.speed; }
};

TEST(ObstacleVerdicts, DecidesOnceAboutAnObstacleInTheWayWhenTauFallsUnderTheDecisionTau) {
  // Decide when tau < decision_tau_s (3 s: path changes begin 1.5-3 s ahead, Hackney & Cinelli),
  // not before, and once: the verdict stands as the walker comes closer.
  const world::World world(SceneOf({CylinderObstacle("can", {10.0, 0.0}, 0.035, 0.12)}));
  Walk w(world);
  const double near_x = 10.0 - 0.035;
  w.LookFrom(w.EyeAtTau(near_x, w.config.decision_tau_s + 0.05), 1.0);
  EXPECT_TRUE(w.decisions.empty());
  EXPECT_FALSE(w.verdicts.of(ObstacleId(0)));
  w.LookFrom(w.EyeAtTau(near_x, w.config.decision_tau_s - 0.05), 1.1);
  ASSERT_EQ(w.decisions.size(), 1u);
  const record::Decision& d = w.decisions.front();
  EXPECT_EQ(d.obstacle, ObstacleId(0));
  EXPECT_EQ(d.action, record::Action::kStepOver);
  EXPECT_EQ(d.t_s, 1.1);
  EXPECT_LT(d.tau_s, w.config.decision_tau_s);
  EXPECT_NEAR(d.height_over_leg, 0.12 / w.body.leg_length, kHeightOverLegTolerance);
  EXPECT_EQ(w.verdicts.of(ObstacleId(0)), record::Action::kStepOver);
  EXPECT_TRUE(w.verdicts.steps_over(ObstacleId(0)));
  ASSERT_EQ(w.verdicts.to_step_over().size(), 1u);
  EXPECT_TRUE(w.verdicts.to_walk_around().empty());
  // Closer still: no second decision.
  w.LookFrom(w.EyeAtTau(near_x, 1.0), 1.2);
  EXPECT_EQ(w.decisions.size(), 1u);
}

TEST(ObstacleVerdicts, ALowObstacleBesideTheFeetIsNotInTheWayATallOneBesideTheBodyIs) {
  // Below the knee an obstacle is in the way only where the feet go; above it, where the body and
  // the clearance it keeps go (Hackney & Cinelli's 0.30 m lateral protective zone).
  const world::World world(
      SceneOf({CylinderObstacle("can", {8.0, 0.30}, 0.035, 0.12),         // 0.27 m aside
               CylinderObstacle("letter_box", {8.0, -0.60}, 0.20, 1.20),  // 0.40 m aside
               CylinderObstacle("far_post", {8.0, 1.20}, 0.10, 3.50)}));  // 1.10 m aside
  Walk w(world);
  ASSERT_GT(0.30 - 0.035, gait::CrossingTracker::FeetCorridorHalfWidth(w.body));
  ASSERT_LT(0.60 - 0.20, w.limits.body_corridor_half_m);
  ASSERT_GT(1.20 - 0.10, w.limits.body_corridor_half_m);
  w.LookFrom(w.EyeAtTau(7.8, 2.0));
  ASSERT_EQ(w.decisions.size(), 1u);
  EXPECT_EQ(w.decisions.front().obstacle, world.Find("letter_box"));
  EXPECT_EQ(w.decisions.front().action, record::Action::kWalkAround);
  EXPECT_FALSE(w.verdicts.of(world.Find("can")));
  EXPECT_FALSE(w.verdicts.of(world.Find("far_post")));
}

TEST(ObstacleVerdicts, BodyScaledRailIsSteppedOverByATallWalkerAndWalkedAroundByAShortOne) {
  // Step over when H / L < 0.4 (Gillies & Dodgson section 4; L = 0.53 H, human data anthropometry):
  // a 0.33 m rail is 0.32 L for a 1.95 m walker and 0.42 L for a 1.50 m one.
  const world::World world(SceneOf({BoxObstacle("rail", {10.03, 0.0}, {0.06, 2.0}, 0.33)}));
  for (const auto& [height, action] :
       {std::pair{1.95, record::Action::kStepOver}, std::pair{1.50, record::Action::kWalkAround}}) {
    Walk w(world);
    w.body = BodyOf(height);
    w.limits = LimitsOf(w.body);
    w.LookFrom(w.EyeAtTau(10.0, 2.0));
    ASSERT_EQ(w.decisions.size(), 1u) << height;
    EXPECT_EQ(w.decisions.front().action, action) << height;
    EXPECT_NEAR(w.decisions.front().height_over_leg, 0.33 / w.body.leg_length,
                kHeightOverLegTolerance)
        << height;
    EXPECT_FALSE(w.decisions.front().reason.view().empty());
  }
}

TEST(ObstacleVerdicts, AHurdleNoPlacementClearsIsWalkedAroundInsteadWithItsReason) {
  // The gait may find no foot placement for what was to be stepped over (gait::CrossingTracker):
  // it moves from the step-over list to the detour list, and the record says why.
  const world::World world(SceneOf({CylinderObstacle("can", {10.0, 0.0}, 0.035, 0.12)}));
  Walk w(world);
  w.LookFrom(w.EyeAtTau(9.965, 2.0));
  ASSERT_TRUE(w.verdicts.steps_over(ObstacleId(0)));
  w.verdicts.WalkAroundInstead(world.obstacle(ObstacleId(0)), w.body, 4.5,
                               "no foot placement clears it", w.decisions);
  EXPECT_TRUE(w.verdicts.to_step_over().empty());
  ASSERT_EQ(w.verdicts.to_walk_around().size(), 1u);
  EXPECT_EQ(w.verdicts.to_walk_around().front(), ObstacleId(0));
  EXPECT_EQ(w.verdicts.of(ObstacleId(0)), record::Action::kWalkAround);
  EXPECT_FALSE(w.verdicts.steps_over(ObstacleId(0)));
  ASSERT_EQ(w.decisions.size(), 2u);
  const record::Decision& d = w.decisions.back();
  EXPECT_EQ(d.action, record::Action::kWalkAround);
  EXPECT_EQ(d.t_s, 4.5);
  EXPECT_EQ(d.reason.view(), "no foot placement clears it");
  EXPECT_NEAR(d.height_over_leg, 0.12 / w.body.leg_length, 1e-12);  // from the geometry now
}

TEST(ObstacleVerdicts, AWalkedAroundObstacleReleasedIsDecidedAfreshWhenMetAgain) {
  // Let go once out of the way; should the walker meet it again it is perceived and decided anew.
  const world::World world(SceneOf({CylinderObstacle("post", {10.0, 0.0}, 0.08, 3.5)}));
  Walk w(world);
  w.LookFrom(w.EyeAtTau(9.92, 2.0));
  ASSERT_EQ(w.verdicts.of(ObstacleId(0)), record::Action::kWalkAround);
  w.verdicts.ReleaseWalkedAround([](ObstacleId) { return false; });  // still in the way
  EXPECT_EQ(w.verdicts.to_walk_around().size(), 1u);
  w.LookFrom(w.EyeAtTau(9.92, 1.5));
  EXPECT_EQ(w.decisions.size(), 1u);  // kept: not decided twice
  w.verdicts.ReleaseWalkedAround([](ObstacleId) { return true; });
  EXPECT_TRUE(w.verdicts.to_walk_around().empty());
  EXPECT_FALSE(w.verdicts.of(ObstacleId(0)));
  w.LookFrom(w.EyeAtTau(9.92, 1.2), 3.0);
  ASSERT_EQ(w.decisions.size(), 2u);
  EXPECT_EQ(w.decisions.back().action, record::Action::kWalkAround);
  EXPECT_EQ(w.decisions.back().t_s, 3.0);
}

TEST(ObstacleVerdicts, ASteppedOverObstaclePassedStaysDecided) {
  // An obstacle is stepped over once: past both feet it leaves the list, its verdict stands.
  const world::World world(SceneOf({CylinderObstacle("can", {10.0, 0.0}, 0.035, 0.12)}));
  Walk w(world);
  w.LookFrom(w.EyeAtTau(9.965, 2.0));
  ASSERT_EQ(w.verdicts.to_step_over().size(), 1u);
  w.verdicts.PassSteppedOver([](ObstacleId) { return false; });
  EXPECT_EQ(w.verdicts.to_step_over().size(), 1u);
  w.verdicts.PassSteppedOver([](ObstacleId) { return true; });
  EXPECT_TRUE(w.verdicts.to_step_over().empty());
  EXPECT_EQ(w.verdicts.of(ObstacleId(0)), record::Action::kStepOver);
  w.LookFrom(w.EyeAtTau(9.965, 1.0));
  EXPECT_EQ(w.decisions.size(), 1u);
}

TEST(ObstacleVerdicts, NothingIsDecidedWithoutContact) {
  // tau is h'/(dh'/dt): an eye that does not approach sees no contact, and so no time to act.
  const world::World world(SceneOf({CylinderObstacle("post", {3.0, 0.0}, 0.08, 3.5)}));
  Walk w(world);
  w.body.speed = 0.0;  // standing: the same image twice
  w.LookFrom(2.0);
  EXPECT_TRUE(w.decisions.empty());
  EXPECT_FALSE(w.verdicts.of(ObstacleId(0)));
}

}  // namespace
}  // namespace tauwalk::affordance
