// The steering stage among other walkers, one footstep at a time: the step alone, turned or slowed
// for someone crossing, a stop or a wait when no step is safe, and the way out of a knot taken
// after standing long enough. The walker is described as sim/walker_step.cc describes it (a
// 1.75 m adult at the origin facing +x, turning at most 30 degrees a step); the others are
// built by hand, as they show themselves (sim::Walker::View).
#include "tauwalk/steering/among_others.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tauwalk/body/body.h"

namespace tauwalk::steering {
namespace {

// Headings are unit vectors out of a handful of flops. [unit]
constexpr double kHeadingTolerance = 1e-9;
// A step counts as turned beyond this, slowed below full speed by more than this. [rad] [fraction]
constexpr double kTurnedRad = DegToRad(1.0);
constexpr double kSlowed = 0.01;

const auto kAllClear = [](const Vec2&) { return true; };

// Alone on open ground, walking at full speed toward a target 10 m ahead.
StepAmongOthersInput Walking() {
  const body::Body b = body::MakeBody(1.75, 1.35).value();
  StepAmongOthersInput in;
  in.self.position = {0.0, 0.0};
  in.self.facing = {1.0, 0.0};
  in.self.speed = b.speed;
  in.self.radius = b.half_width();
  in.self.step_time_s = b.step_time;
  in.self.stop_distance_m = 0.5 * b.step_length;  // sim::kLandingReachSteps
  in.t_s = 5.0;
  in.yaw = 0.0;
  in.heading = {1.0, 0.0};
  in.to_target = {10.0, 0.0};
  in.turn_rad = DegToRad(30.0);
  in.normal_turn_rad = DegToRad(30.0);
  return in;
}

// The same walker standing (no footfall since it stopped), about to set off.
StepAmongOthersInput Standing() {
  StepAmongOthersInput in = Walking();
  in.standing = true;
  in.self.setting_off = true;
  in.turn_rad = DegToRad(60.0);  // setting off, the first step may turn twice as far
  return in;
}

// Someone standing `ahead` metres straight in front: no step forward leaves room to stop.
Neighbour StandingAhead(double ahead) {
  Neighbour n;
  n.position = {ahead, 0.0};
  n.radius = 0.23;
  return n;
}

double TurnRad(const Vec2& from, const Vec2& to) {
  return std::abs(WrapAngle(DirectionToYaw(to) - DirectionToYaw(from)));
}

TEST(StepAmongOthers, AloneTakesThePreferredHeadingAtFullSpeed) {
  // With no one within range the walk is the one the obstacles and the route chose.
  SteeringState state;
  StepAmongOthersInput in = Walking();
  in.heading = YawToDirection(DegToRad(10.0));  // turned for a detour already
  const OthersStep step = StepAmongOthers(state, in, {}, SocialConfig{}, kAllClear);
  EXPECT_EQ(step.action, OthersAction::kWalk);
  EXPECT_NEAR((step.heading - in.heading).norm(), 0.0, kHeadingTolerance);
  EXPECT_EQ(step.speed_fraction, 1.0);
  EXPECT_FALSE(step.took_way_out);
  EXPECT_LT(state.waiting_since_s, 0.0);
  EXPECT_FALSE(state.way_out);
}

TEST(StepAmongOthers, SomeoneAboutToCrossCloseAheadShowsInTheStep) {
  // A walker crossing from the side, 2 m ahead: the power-law energy (Karamouzas et al. 2014)
  // makes the step turn, shorten, or both; it stays a step, not a stop.
  const std::vector<Neighbour> others = {{{2.0, 1.5}, {0.0, -1.35}, 0.23}};
  SteeringState state;
  const OthersStep step = StepAmongOthers(state, Walking(), others, SocialConfig{}, kAllClear);
  EXPECT_EQ(step.action, OthersAction::kWalk);
  EXPECT_TRUE(TurnRad({1.0, 0.0}, step.heading) > kTurnedRad || step.speed_fraction < 1.0 - kSlowed)
      << step.heading.transpose() << " at " << step.speed_fraction;
  EXPECT_LE(TurnRad({1.0, 0.0}, step.heading), DegToRad(30.0) + kHeadingTolerance);
}

TEST(StepAmongOthers, StandingWithNoSafeStepItWaits) {
  // No safe step and facing its way: it stays standing, and the wait is timed from now.
  const std::vector<Neighbour> others = {StandingAhead(0.9)};
  const auto none = [](const Vec2&) { return false; };  // no turning away either
  SteeringState state;
  const OthersStep step = StepAmongOthers(state, Standing(), others, SocialConfig{}, none);
  EXPECT_EQ(step.action, OthersAction::kWait);
  EXPECT_FALSE(step.took_way_out);
  EXPECT_EQ(state.waiting_since_s, Standing().t_s);
}

TEST(StepAmongOthers, WalkingWithNoSafeStepItStopsWithAClosingStep) {
  // Walking into someone with no safe step: the feet close together, facing on as it was.
  const std::vector<Neighbour> others = {StandingAhead(0.9)};
  const auto none = [](const Vec2&) { return false; };
  SteeringState state;
  StepAmongOthersInput in = Walking();
  in.heading = YawToDirection(DegToRad(20.0));  // even with a heading turned for a detour
  const OthersStep step = StepAmongOthers(state, in, others, SocialConfig{}, none);
  EXPECT_EQ(step.action, OthersAction::kStop);
  EXPECT_NEAR((step.heading - Vec2(1.0, 0.0)).norm(), 0.0, kHeadingTolerance);
  EXPECT_EQ(state.waiting_since_s, in.t_s);
}

TEST(StepAmongOthers, StandingTurnedAwayFromItsTargetStopsTurningTowardIt) {
  // Standing with no safe step while its target lies further round than a walking step turns:
  // the closing step turns it on the spot, so that the way on is one step when it opens.
  const std::vector<Neighbour> others = {StandingAhead(0.9)};
  const auto none = [](const Vec2&) { return false; };
  SteeringState state;
  StepAmongOthersInput in = Standing();
  in.to_target = {0.0, 10.0};  // a right angle round (yaw -90 degrees: +z)
  const OthersStep step = StepAmongOthers(state, in, others, SocialConfig{}, none);
  EXPECT_EQ(step.action, OthersAction::kStop);
  EXPECT_NEAR(TurnRad({1.0, 0.0}, step.heading), in.turn_rad, kHeadingTolerance);
  EXPECT_GT(step.heading.y(), 0.0);  // toward the target's side
}

TEST(StepAmongOthers, AfterWaitingLongEnoughWithTheWayBlockedItTakesAWayOut) {
  // A knot where each waits for the next: after kWayOutAfterS standing, any safe way will do. Only
  // ways turned more than 90 degrees are clear of the obstacles here, beyond even a first step's
  // turn: the way out is remembered, and the step turns toward it on the spot.
  const std::vector<Neighbour> others = {StandingAhead(0.9)};
  const auto behind = [](const Vec2& d) { return d.x() < 0.0; };
  SteeringState state;
  StepAmongOthersInput in = Standing();
  const OthersStep first = StepAmongOthers(state, in, others, SocialConfig{}, behind);
  ASSERT_EQ(first.action, OthersAction::kWait);
  const double since = state.waiting_since_s;
  // Not yet: a little under the time.
  in.t_s = since + kWayOutAfterS - 0.05;
  const OthersStep early = StepAmongOthers(state, in, others, SocialConfig{}, behind);
  EXPECT_EQ(early.action, OthersAction::kWait);
  EXPECT_FALSE(early.took_way_out);
  EXPECT_FALSE(state.way_out);
  // Now: it takes a way out, beyond its turn, so remembered; the route is to be planned anew.
  in.t_s = since + kWayOutAfterS;
  const OthersStep out = StepAmongOthers(state, in, others, SocialConfig{}, behind);
  EXPECT_TRUE(out.took_way_out);
  ASSERT_TRUE(state.way_out);
  EXPECT_LT(state.way_out->x(), 0.0);
  EXPECT_EQ(out.action, OthersAction::kStop);  // a closing step, turning on the spot toward it
  EXPECT_NEAR(TurnRad({1.0, 0.0}, out.heading), in.turn_rad, kHeadingTolerance);
  EXPECT_GT(out.heading.dot(*state.way_out), std::cos(TurnRad({1.0, 0.0}, *state.way_out)));
  EXPECT_EQ(state.waiting_since_s, since);  // still the same wait
}

TEST(StepAmongOthers, WalkingOnEndsTheWaitSoTheWayOutWaitsAgain) {
  // SteeringState::WalkOn (a step taken): the wait and the way out are over; a new wait is timed
  // from its own start, and no way out is taken before kWayOutAfterS of it.
  const std::vector<Neighbour> others = {StandingAhead(0.9)};
  const auto behind = [](const Vec2& d) { return d.x() < 0.0; };
  SteeringState state;
  state.waiting_since_s = 1.0;
  state.way_out = Vec2(-1.0, 0.0);
  state.WalkOn();
  EXPECT_LT(state.waiting_since_s, 0.0);
  EXPECT_FALSE(state.way_out);
  StepAmongOthersInput in = Standing();
  in.t_s = 10.0;  // long after the old wait began
  const OthersStep step = StepAmongOthers(state, in, others, SocialConfig{}, behind);
  EXPECT_EQ(step.action, OthersAction::kWait);
  EXPECT_FALSE(step.took_way_out);
  EXPECT_EQ(state.waiting_since_s, 10.0);
}

TEST(TargetIsBeyondTurn, ATargetInsideTheTurningCircleOrBehindIsTurnedToOnTheSpot) {
  // People turn on the spot for a target they could reach only by walking a loop: one inside the
  // circle of normal steps each turned the most (30 degrees), or behind them.
  constexpr double kStep = 0.73, kTurnDeg = 30.0;
  const double radius = kStep / (2.0 * std::sin(0.5 * DegToRad(kTurnDeg)));  // 1.41 m
  EXPECT_FALSE(TargetIsBeyondTurn(0.0, {5.0, 0.0}, kStep, kTurnDeg));        // straight ahead
  EXPECT_FALSE(TargetIsBeyondTurn(0.0, {0.5, 0.2}, kStep, kTurnDeg));        // near, within a turn
  EXPECT_TRUE(TargetIsBeyondTurn(0.0, {-5.0, 0.0}, kStep, kTurnDeg));        // behind, however far
  // Off to the side at 60 degrees: inside the circle's chord 2 r sin(60) turned to on the spot,
  // beyond it walked to.
  const Vec2 side = YawToDirection(DegToRad(60.0));
  const double chord = 2.0 * radius * std::sin(DegToRad(60.0));
  EXPECT_TRUE(TargetIsBeyondTurn(0.0, (chord - 0.05) * side, kStep, kTurnDeg));
  EXPECT_FALSE(TargetIsBeyondTurn(0.0, (chord + 0.05) * side, kStep, kTurnDeg));
}

}  // namespace
}  // namespace tauwalk::steering
