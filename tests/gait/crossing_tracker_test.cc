// The gait stage as a walker carries it over what it steps over: the length of each coming step,
// the lines the feet take over a narrow obstacle, the swings raised over it, and when both feet
// are past. The footfalls are simulated by hand as sim/walker_step.cc makes them on a straight
// walk along +x at constant speed: at each footfall the pelvis is half a normal step behind the
// foot that has just landed, the eye moves on at the body's speed, each planned length is added
// to the pelvis, and the swinging foot lands half a normal step ahead of where the pelvis gets.
#include "tauwalk/gait/crossing_tracker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

#include "support/obstacles.h"
#include "tauwalk/gait/swing.h"
#include "tauwalk/world/world.h"

namespace tauwalk::gait {
namespace {

constexpr double kDt = 1.0 / 60.0;  // SimConfig's step. [s]
// The plan meets the fractions exactly on what the eye perceives (tau is exactly d / v at
// constant approach); what is left is the feet's lines turning in over the crossing. [fraction]
constexpr double kFractionTolerance = 0.01;
// Lengths out of the planner and clearances out of the swing, in doubles. [m]
constexpr double kLengthTolerance = 1e-9;
constexpr double kClearanceTolerance = 1e-6;
constexpr double kHalfStepsReach = 0.5;  // sim::kLandingReachSteps
const Vec2 kHeading{1.0, 0.0};

using test_support::BoxObstacle;
using test_support::CylinderObstacle;

scene::SceneDesc SceneOf(std::vector<scene::ObstacleDesc> obstacles) {
  scene::SceneDesc s;
  s.name = "crossing";
  s.obstacles = std::move(obstacles);
  return s;
}

// A walker walking along z = 0, stepping over `hurdles`, one footfall at a time.
struct Walk {
  explicit Walk(const world::World& w) : world(w), tracker(w.obstacles().size()) {
    const double reach = kHalfStepsReach * body.step_length;
    const Vec2 left = LeftOf(kHeading);
    // Walking already (a few footfalls in), the left foot just landed half a step ahead.
    planted[0] = Vec2(reach, 0.0) + 0.5 * body.step_width * left;
    planted[1] = Vec2(reach - body.step_length, 0.0) - 0.5 * body.step_width * left;
  }

  // Plans the coming step at this footfall and takes it, as Walker::CommitStep does: its length,
  // its landing (with the lateral offset), its swing shaped over what it passes.
  StepLengthChoice Step() {
    StepStart start;
    start.eye_before = {pelvis - body.speed * kDt, 0.0};
    start.eye_now = {pelvis, 0.0};
    start.heading = kHeading;
    start.dt_s = kDt;
    start.foot_along_m = (planted[record::FootIndex(last_landed)] - start.eye_now).dot(kHeading);
    start.last_landed = last_landed;
    start.footfalls = footfalls;
    const StepLengthChoice choice =
        tracker.ChooseStepLength(start, hurdles, world, body, config, perception);
    if (choice.walk_around) return choice;
    const record::Foot swing = record::Other(last_landed);
    const Vec2 planted_now = planted[record::FootIndex(last_landed)];
    pelvis += choice.length_m;
    record::Footstep step;
    step.foot = swing;
    step.from = planted[record::FootIndex(swing)];
    step.to = Vec2(pelvis + kHalfStepsReach * body.step_length, 0.0) +
              tracker.LateralOffset(swing, footfalls + 1, body) * LeftOf(kHeading);
    step.apex_m = config.normal_clearance_over_leg * body.leg_length;
    step.hold_begin = 0.3;
    step.hold_end = 0.7;
    tracker.ShapeSwing(step, world, body, config, scratch);
    record.footsteps.push_back(step);
    tracker.StepPlanned((step.to - planted_now).dot(kHeading));
    // The footfall.
    planted[record::FootIndex(swing)] = step.to;
    last_landed = swing;
    ++footfalls;
    tracker.Landed();
    return choice;
  }

  // Whether both feet are past `id` now; if so lets it go, as Walker::LetGoPassedObstacles does.
  bool PassIfPast(ObstacleId id) {
    if (!CrossingTracker::BothFeetPast(world.obstacle(id), {pelvis, 0.0}, kHeading, planted,
                                       body)) {
      return false;
    }
    tracker.Passed(id);
    std::erase(hurdles, id);
    return true;
  }

  const world::World& world;
  body::Body body = body::MakeBody(1.75, 1.35).value();
  GaitConfig config;
  perception::PerceptionConfig perception;
  CrossingTracker tracker;
  std::vector<ObstacleId> hurdles;
  record::ActorRecord record;
  std::vector<ObstacleId> scratch;
  double pelvis = 0.0;
  Vec2 planted[2];
  record::Foot last_landed = record::Foot::kLeft;
  int footfalls = 4;
};

// Walks `w` over `id` until both feet are past it (at most `steps`); the steps' lengths.
std::vector<double> WalkOver(Walk& w, ObstacleId id, int steps = 30) {
  std::vector<double> lengths;
  for (int i = 0; i < steps && !w.PassIfPast(id); ++i) {
    const StepLengthChoice c = w.Step();
    EXPECT_FALSE(c.walk_around) << "at step " << i;
    if (c.walk_around) break;
    lengths.push_back(c.length_m);
  }
  return lengths;
}

TEST(CrossingTracker, NothingAheadIsANormalStep) {
  // With nothing to step over the step is the body's normal one (walk ratio, body.h).
  const world::World world(SceneOf({}));
  Walk w(world);
  for (int i = 0; i < 3; ++i) {
    const StepLengthChoice c = w.Step();
    EXPECT_FALSE(c.walk_around);
    EXPECT_NEAR(c.length_m, w.body.step_length, kLengthTolerance);
  }
  EXPECT_FALSE(w.tracker.timing_a_crossing());
}

TEST(CrossingTracker, StepsOverCanWithTheLeadAtFourFifthsAndTheTrailAtAThirdOfTheirSwings) {
  // Lead 80 %, trail 35 % of the swing over the obstacle (Sparrow et al. 1996, via the paper,
  // section 3); the approach changed only in its last two steps, every step within 0.6-1.4 normal.
  const world::World world(SceneOf({CylinderObstacle("can", {6.3, 0.0}, 0.035, 0.12)}));
  Walk w(world);
  w.hurdles = {ObstacleId(0)};
  const std::vector<double> lengths = WalkOver(w, ObstacleId(0));
  ASSERT_TRUE(w.hurdles.empty()) << "never passed it";
  const std::optional<record::Crossing> c =
      CrossingFromSwings(world.obstacle(ObstacleId(0)), w.record, w.body);
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->lead_fraction, w.config.lead_fraction, kFractionTolerance);
  EXPECT_NEAR(c->trail_fraction, w.config.trail_fraction, kFractionTolerance);
  // The approach is normal up to its last two steps (people keep their adjustments there, Chen et
  // al. 1994, footstep_planner.cc); then the two approach steps, the lead's and the trail's.
  ASSERT_GE(c->lead_step, 2);
  for (int i = 0; i < c->lead_step - 2; ++i) {
    EXPECT_NEAR(lengths[static_cast<std::size_t>(i)], w.body.step_length, kLengthTolerance) << i;
  }
  bool approach_changed = false;
  for (const double length : lengths) {
    EXPECT_GE(length, w.config.min_step_ratio * w.body.step_length - kLengthTolerance);
    EXPECT_LE(length, w.config.max_step_ratio * w.body.step_length + kLengthTolerance);
  }
  for (int i = c->lead_step - 2; i < c->lead_step; ++i) {
    approach_changed = approach_changed || std::abs(lengths[static_cast<std::size_t>(i)] -
                                                    w.body.step_length) > kLengthTolerance;
  }
  EXPECT_TRUE(approach_changed);  // at 6.3 m the normal gait would not meet the fractions
  // No foot landed on it.
  for (const record::Footstep& s : w.record.footsteps) {
    const bool short_of_it = s.to.x() + w.body.toe_ahead_of_centre <= 6.3 - 0.035;
    const bool beyond_it = s.to.x() - w.body.heel_behind_centre >= 6.3 + 0.035;
    EXPECT_TRUE(short_of_it || beyond_it) << s.to.transpose();
  }
}

TEST(CrossingTracker, ShapeSwingRaisesTheLeadByItsClearanceAndTheTrailByItsOwn) {
  // Toe clearance over an obstacle: lead 0.18 L, trail 0.15 L (Kuo et al. 2022, Table 1); a swing
  // that passes nothing keeps the minimum toe clearance of a normal swing (Moosabhoy & Gard 2006).
  const world::World world(SceneOf({CylinderObstacle("can", {6.3, 0.0}, 0.035, 0.12)}));
  Walk w(world);
  w.hurdles = {ObstacleId(0)};
  (void)WalkOver(w, ObstacleId(0));
  const std::optional<record::Crossing> c =
      CrossingFromSwings(world.obstacle(ObstacleId(0)), w.record, w.body);
  ASSERT_TRUE(c);
  ASSERT_GE(c->trail_step, 0);
  const auto& steps = w.record.footsteps;
  const record::Footstep& lead = steps[static_cast<std::size_t>(c->lead_step)];
  const record::Footstep& trail = steps[static_cast<std::size_t>(c->trail_step)];
  const double leg = w.body.leg_length;
  EXPECT_TRUE(lead.crossing);
  EXPECT_TRUE(trail.crossing);
  EXPECT_NEAR(lead.apex_m, 0.12 + w.config.lead_clearance_over_leg * leg, kClearanceTolerance);
  EXPECT_NEAR(trail.apex_m, 0.12 + w.config.trail_clearance_over_leg * leg, kClearanceTolerance);
  EXPECT_NEAR(c->lead_clearance_m, w.config.lead_clearance_over_leg * leg, kClearanceTolerance);
  EXPECT_NEAR(c->trail_clearance_m, w.config.trail_clearance_over_leg * leg, kClearanceTolerance);
  EXPECT_NE(c->lead, trail.foot);  // the two feet, one after the other
  for (std::size_t i = 0; i < steps.size(); ++i) {
    if (static_cast<int>(i) == c->lead_step || static_cast<int>(i) == c->trail_step) continue;
    EXPECT_FALSE(steps[i].crossing) << i;
    EXPECT_NEAR(steps[i].apex_m, w.config.normal_clearance_over_leg * leg, kClearanceTolerance)
        << i;
  }
}

TEST(CrossingTracker, LateralOffsetBringsTheFeetInOnANarrowObstacleOnceItsCrossingIsLocked) {
  // A can narrower than the step width would pass between the feet's lines: once its crossing is
  // locked, for the four footfalls around it the feet close in on its middle; not otherwise.
  const world::World world(SceneOf({CylinderObstacle("can", {6.3, 0.0}, 0.035, 0.12)}));
  Walk w(world);
  const double half = 0.5 * w.body.step_width;
  EXPECT_EQ(w.tracker.LateralOffset(record::Foot::kLeft, 5, w.body), half);
  EXPECT_EQ(w.tracker.LateralOffset(record::Foot::kRight, 5, w.body), -half);
  w.hurdles = {ObstacleId(0)};
  while (!w.tracker.timing_a_crossing() && w.footfalls < 30) (void)w.Step();
  ASSERT_TRUE(w.tracker.timing_a_crossing());
  (void)WalkOver(w, ObstacleId(0));
  const std::optional<record::Crossing> c =
      CrossingFromSwings(world.obstacle(ObstacleId(0)), w.record, w.body);
  ASSERT_TRUE(c);
  // The lead and trail swings land with both lines over the can (its half width 0.035 m), and
  // the normal steps well before land at half the step width.
  const auto& steps = w.record.footsteps;
  for (const int i : {c->lead_step, c->trail_step}) {
    const record::Footstep& s = steps[static_cast<std::size_t>(i)];
    EXPECT_LT(std::abs(s.to.y()), 0.035) << i;
    EXPECT_TRUE(CrossingFraction(world.obstacle(ObstacleId(0)), s.from, s.to)) << i;
  }
  EXPECT_NEAR(std::abs(steps.front().to.y()), half, kLengthTolerance);
  // Passed, the feet go back to their lines.
  EXPECT_FALSE(w.tracker.timing_a_crossing());
  EXPECT_EQ(w.tracker.LateralOffset(record::Foot::kLeft, w.footfalls + 1, w.body), half);
}

TEST(CrossingTracker, AWideRailKeepsTheFeetOnTheirLines) {
  // Both lines already run over a rail across the path: nothing to close in on.
  const world::World world(SceneOf({BoxObstacle("rail", {6.3, 0.0}, {0.06, 2.0}, 0.2)}));
  Walk w(world);
  w.hurdles = {ObstacleId(0)};
  (void)WalkOver(w, ObstacleId(0));
  ASSERT_TRUE(w.hurdles.empty());
  for (const record::Footstep& s : w.record.footsteps) {
    EXPECT_NEAR(std::abs(s.to.y()), 0.5 * w.body.step_width, kLengthTolerance);
  }
  const std::optional<record::Crossing> c =
      CrossingFromSwings(world.obstacle(ObstacleId(0)), w.record, w.body);
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->lead_fraction, w.config.lead_fraction, kFractionTolerance);
  EXPECT_NEAR(c->trail_fraction, w.config.trail_fraction, kFractionTolerance);
}

TEST(CrossingTracker, AHurdleNoPlacementClearsComesBackToBeWalkedAround) {
  // Deeper than one crossing step can clear (MaxCrossingDepthInSteps: about 0.5 m for an adult):
  // the gait says so, with its reason, before the feet reach it.
  const world::World world(SceneOf({BoxObstacle("planter", {6.5, 0.0}, {1.0, 2.0}, 0.1)}));
  Walk w(world);
  w.hurdles = {ObstacleId(0)};
  std::optional<StepLengthChoice> refused;
  for (int i = 0; i < 20 && !refused; ++i) {
    const StepLengthChoice c = w.Step();
    if (c.walk_around) refused = c;
  }
  ASSERT_TRUE(refused);
  EXPECT_EQ(*refused->walk_around, ObstacleId(0));
  EXPECT_EQ(refused->why, "no foot placement clears it");
  // Still short of it: the feet have not reached its near edge (6.0 m).
  EXPECT_LT(w.planted[0].x() + w.body.toe_ahead_of_centre, 6.0);
  EXPECT_LT(w.planted[1].x() + w.body.toe_ahead_of_centre, 6.0);
}

TEST(CrossingTracker, BothFeetArePastOnlyOnceTheRearHeelIsBeyondTheFarEdge) {
  // An obstacle is done with when the rear foot's heel has cleared its far edge, not its centre.
  const world::World world(SceneOf({CylinderObstacle("can", {5.0, 0.0}, 0.035, 0.12)}));
  const body::Body b = body::MakeBody(1.75, 1.35).value();
  const world::Obstacle& can = world.obstacle(ObstacleId(0));
  const double far_edge = 5.035;
  const Vec2 pelvis(far_edge + b.heel_behind_centre + 0.5, 0.0);
  const auto feet_with_rear_at = [&](double rear_x) {
    return CrossingTracker::BothFeetPast(can, pelvis, kHeading,
                                         {Vec2(rear_x, 0.05), Vec2(rear_x + 0.7, -0.05)}, b);
  };
  EXPECT_TRUE(feet_with_rear_at(far_edge + b.heel_behind_centre + 0.01));
  EXPECT_FALSE(feet_with_rear_at(far_edge + b.heel_behind_centre - 0.01));
  EXPECT_FALSE(feet_with_rear_at(5.0 + 0.01));  // the centre past the can's middle is not enough
}

TEST(CrossingFromSwings, ReadsTheLeadAndTrailFromTheSwingsThatPassedOverIt) {
  // The first swing over an obstacle leads, the second trails; the fraction is where along each
  // swing (by distance) the foot centre is over its middle (DESIGN.md, footstep positions).
  const world::World world(SceneOf({BoxObstacle("rail", {1.0, 0.0}, {0.06, 2.0}, 0.2)}));
  const body::Body b = body::MakeBody(1.75, 1.35).value();
  record::ActorRecord r;
  const auto swing = [](record::Foot foot, double from, double to, double z) {
    record::Footstep s;
    s.foot = foot;
    s.from = {from, z};
    s.to = {to, z};
    s.apex_m = 0.4;  // well over the rail all the way
    s.hold_begin = 0.0;
    s.hold_end = 1.0;
    return s;
  };
  r.footsteps = {swing(record::Foot::kRight, -0.7, 0.2, -0.05),  // short of it
                 swing(record::Foot::kLeft, 0.0, 1.25, 0.05),    // over it at 0.8
                 swing(record::Foot::kRight, 0.2, 1.8, -0.05),   // over it at 0.5
                 swing(record::Foot::kLeft, 1.25, 2.0, 0.05)};   // beyond it
  const std::optional<record::Crossing> c = CrossingFromSwings(world.obstacle(ObstacleId(0)), r, b);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->lead, record::Foot::kLeft);
  EXPECT_EQ(c->lead_step, 1);
  EXPECT_EQ(c->trail_step, 2);
  EXPECT_NEAR(c->lead_fraction, 0.8, 1e-9);
  EXPECT_NEAR(c->trail_fraction, 0.5, 1e-9);
  EXPECT_NEAR(c->lead_clearance_m, 0.2, 1e-9);  // apex 0.4 over a 0.2 m top
  // With a bounded history the indices are those of the whole walk.
  r.first_footstep = 10;
  const std::optional<record::Crossing> d = CrossingFromSwings(world.obstacle(ObstacleId(0)), r, b);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->lead_step, 11);
  EXPECT_EQ(d->trail_step, 12);
  // No swing over it: no crossing.
  r.footsteps = {r.footsteps.front()};
  EXPECT_FALSE(CrossingFromSwings(world.obstacle(ObstacleId(0)), r, b));
}

}  // namespace
}  // namespace tauwalk::gait
