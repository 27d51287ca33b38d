// The step of a walker packed in a crowd (social.h: ChooseCrowdStep, LocalDensity, Crowding) and
// the steady cadence of shuffling steps (body::StepTimeAtPace).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tauwalk/body/body.h"
#include "tauwalk/steering/social.h"

namespace tauwalk::steering {
namespace {

const auto kAllClear = [](const Vec2&) { return true; };

// A walker at the origin heading along +X at 1.35 m/s, packed in, with `to_go_m` of its way left.
SocialWalker PackedWalker(double to_go_m = 10.0) {
  SocialWalker w;
  w.position = {0.0, 0.0};
  w.preferred = {1.0, 0.0};
  w.facing = {1.0, 0.0};
  w.speed = 1.35;
  w.radius = 0.23;
  w.step_time_s = 0.53;
  w.crowding = 1.0;
  w.stream = 1.0;
  w.to_go_m = to_go_m;
  return w;
}

// One standing at `at`, facing +X, with `to_go_m` of its way left.
Neighbour StandingAt(const Vec2& at, double to_go_m = 9.0) {
  Neighbour n;
  n.position = at;
  n.radius = 0.23;
  n.facing = {1.0, 0.0};
  n.to_go_m = to_go_m;
  return n;
}

TEST(ChooseCrowdStep, FollowsTheOneAheadAtAPaceSetByTheGap) {
  const SocialConfig config;
  const auto pace_behind = [&](double gap_m) {
    const std::vector<Neighbour> ahead = {StandingAt({gap_m, 0.0})};
    return ChooseCrowdStep(PackedWalker(), ahead, 0.0, config, kAllClear);
  };
  const SocialChoice far = pace_behind(4.0);
  const SocialChoice near = pace_behind(1.0);
  const SocialChoice close = pace_behind(0.6);
  EXPECT_FALSE(far.stop);
  EXPECT_EQ(far.speed_fraction, 1.0);
  ASSERT_FALSE(near.stop);
  ASSERT_FALSE(close.stop);
  // The nearer the one ahead, the slower; and the step with the closing step after it stays
  // behind its back (one behind the other, bodies come closer than their width).
  EXPECT_LT(near.speed_fraction, far.speed_fraction);
  EXPECT_LT(close.speed_fraction, near.speed_fraction);
  const double step_m =
      close.speed_fraction * 1.35 *
      body::StepTimeAtPace(0.53, close.speed_fraction, body::kLongestPackedStepTimeS);
  EXPECT_LE(1.5 * step_m, 0.6 - 0.6 * 0.46 + 1e-9);
}

// One walking at `at` along +X at `speed`, whose step ends in `rest_of_step_s`; stopping then, it
// stands there.
Neighbour WalkingAt(const Vec2& at, double speed, double rest_of_step_s, double to_go_m = 9.0) {
  Neighbour n = StandingAt(at, to_go_m);
  n.velocity = {speed, 0.0};
  n.stopping = {Leg{n.velocity, rest_of_step_s}, Leg{}};
  return n;
}

TEST(ChooseCrowdStep, KeepsItsHeadwayToTheOneAheadInItsLaneOnly) {
  // Lanes in a bottleneck are about half a body apart, staggered like a zipper: the one ahead in
  // the walker's own lane sets its pace by the gap, the one as far ahead in the next lane only has
  // to leave room for the bodies.
  const SocialConfig config;
  const auto pace_behind = [&](double lateral_m) {
    const std::vector<Neighbour> ahead = {WalkingAt({0.7, lateral_m}, 1.0, 0.4)};
    return ChooseCrowdStep(PackedWalker(), ahead, 0.0, config, kAllClear);
  };
  const SocialChoice same_lane = pace_behind(0.05);
  const SocialChoice next_lane = pace_behind(0.35);
  ASSERT_FALSE(same_lane.stop);
  ASSERT_FALSE(next_lane.stop);
  // The time gap to the one ahead's back, 0.7 m less its depth: no faster than that allows.
  EXPECT_LE(same_lane.speed_fraction * 1.35 * config.time_gap_s, 0.7 - 0.6 * 0.46 + 1e-9);
  EXPECT_GT(next_lane.speed_fraction, same_lane.speed_fraction) << next_lane.speed_fraction;
  // Nor is it held to a time gap from the next lane's body, which its line passes 0.18 m into.
  EXPECT_GT(next_lane.speed_fraction * 1.35 * config.time_gap_s, 0.7 - 0.18)
      << next_lane.speed_fraction;
}

TEST(ChooseCrowdStep, OneComingUpFromBehindDoesNotHoldItUp) {
  // One a little behind in the next lane, walking faster, would stop ahead of the walker's
  // shoulder: keeping clear is that one's concern, as a follower's. The same one a little ahead
  // is in the way of the step and the closing step that could follow it.
  const SocialConfig config;
  const std::vector<Neighbour> behind = {WalkingAt({-0.1, 0.35}, 1.3, 0.45)};
  const SocialChoice c = ChooseCrowdStep(PackedWalker(), behind, 0.0, config, kAllClear);
  ASSERT_FALSE(c.stop);
  EXPECT_EQ(c.speed_fraction, 1.0);
  const std::vector<Neighbour> ahead = {WalkingAt({0.3, 0.35}, 1.3, 0.45)};
  const SocialChoice held = ChooseCrowdStep(PackedWalker(), ahead, 0.0, config, kAllClear);
  EXPECT_TRUE(held.stop || held.speed_fraction < 1.0);
}

TEST(ChooseCrowdStep, StopsWithNoRoomForTheSlowestStep) {
  const std::vector<Neighbour> ahead = {StandingAt({0.35, 0.0})};
  const SocialChoice c = ChooseCrowdStep(PackedWalker(), ahead, 0.0, SocialConfig{}, kAllClear);
  EXPECT_TRUE(c.stop);
}

TEST(ChooseCrowdStep, WhoHasLessOfTheWayToGoGoesFirst) {
  // Two pressed shoulder to shoulder, each turning a little toward the other to make for one door:
  // each would press into the other. The one with less of its way to go steps on; the other
  // waits behind it.
  SocialWalker first = PackedWalker(5.0);
  first.preferred = YawToDirection(DegToRad(-20.0));  // toward +Z, where the other stands
  SocialWalker second = PackedWalker(5.5);
  second.position = {0.0, 0.42};
  second.preferred = YawToDirection(DegToRad(20.0));  // toward -Z
  ASSERT_GT(first.preferred.y(), 0.0);
  ASSERT_LT(second.preferred.y(), 0.0);
  const Neighbour second_seen = StandingAt(second.position, second.to_go_m);
  const Neighbour first_seen = StandingAt(first.position, first.to_go_m);
  const SocialConfig config;
  EXPECT_FALSE(ChooseCrowdStep(first, {&second_seen, 1}, 0.0, config, kAllClear).stop);
  EXPECT_TRUE(ChooseCrowdStep(second, {&first_seen, 1}, 0.0, config, kAllClear).stop);
  // With the ways to go the other way round, the other goes first.
  SocialWalker first_behind = first;
  first_behind.to_go_m = 6.0;
  EXPECT_TRUE(ChooseCrowdStep(first_behind, {&second_seen, 1}, 0.0, config, kAllClear).stop);
}

TEST(ChooseCrowdStep, TouchingBodiesSlidePastEachOther) {
  // Pressed shoulder to shoulder, walking on alongside does not press further in; stepping into
  // the other does.
  const std::vector<Neighbour> beside = {StandingAt({0.0, 0.40})};
  const SocialConfig config;
  EXPECT_FALSE(ChooseCrowdStep(PackedWalker(), beside, 0.0, config, kAllClear).stop);
  SocialWalker into = PackedWalker();
  into.preferred = Vec2(0.5, 1.0).normalized();
  EXPECT_TRUE(ChooseCrowdStep(into, beside, 0.0, config, kAllClear).stop);
}

TEST(ChooseCrowdStep, TurnsToWhereThereIsRoom) {
  // One standing just ahead and a little to its left leaves room straight on for a shuffle only;
  // turned to the right, a walker packed in steps on faster, and that costs less.
  const std::vector<Neighbour> ahead = {StandingAt({0.35, 0.3})};
  const SocialChoice c =
      ChooseCrowdStep(PackedWalker(), ahead, DegToRad(60), SocialConfig{}, kAllClear);
  ASSERT_FALSE(c.stop);
  EXPECT_LT(c.heading.y(), -0.2);
}

TEST(Crowding, GrowsWithTheDensityAround) {
  const SocialConfig config;
  EXPECT_NEAR(LocalDensity({0.0, 0.0}, {}), 1.0 / kPi, 1e-12);
  std::vector<Neighbour> around;
  for (int i = 0; i < 8; ++i) {
    const double a = 2.0 * kPi * i / 8.0;
    around.push_back(StandingAt({0.6 * std::cos(a), 0.6 * std::sin(a)}));
  }
  around.push_back(StandingAt({5.0, 0.0}));  // Too far to count.
  EXPECT_NEAR(LocalDensity({0.0, 0.0}, around), 9.0 / kPi, 1e-12);
  const Vec2 east{1.0, 0.0};
  EXPECT_EQ(Crowding({0.0, 0.0}, east, {}, config), 0.0);
  EXPECT_EQ(Crowding({0.0, 0.0}, east, around, config), 1.0);
  EXPECT_NEAR(CrowdingAt(1.5, config), 0.5, 1e-12);
}

// A stream is made of those going the walker's way: the same eight, half of them coming the other
// way, crowd it half as much.
TEST(Crowding, CountsThoseGoingTheSameWay) {
  std::vector<Neighbour> around;
  for (int i = 0; i < 8; ++i) {
    const double a = 2.0 * kPi * i / 8.0;
    Neighbour n = StandingAt({0.6 * std::cos(a), 0.6 * std::sin(a)});
    n.facing = i % 2 == 0 ? Vec2(1.0, 0.0) : Vec2(-1.0, 0.0);
    around.push_back(n);
  }
  EXPECT_NEAR(StreamDensity({0.0, 0.0}, {1.0, 0.0}, around), 5.0 / kPi, 1e-12);
  EXPECT_NEAR(StreamDensity({0.0, 0.0}, {-1.0, 0.0}, around), 5.0 / kPi, 1e-12);
  // Crossing their way (facing north), it is in no stream of theirs.
  EXPECT_NEAR(StreamDensity({0.0, 0.0}, {0.0, 1.0}, around), 1.0 / kPi, 1e-12);
}

TEST(StepTimeAtPace, KeepsTheWalkRatioThenASteadyCadence) {
  EXPECT_DOUBLE_EQ(body::StepTimeAtPace(0.53, 1.0), 0.53);
  EXPECT_NEAR(body::StepTimeAtPace(0.53, 0.81), 0.53 / 0.9, 1e-12);
  EXPECT_EQ(body::StepTimeAtPace(0.53, 0.1), body::kLongestStepTimeS);
  EXPECT_EQ(body::StepTimeAtPace(0.9, 0.1), 0.9);  // Never shorter than the normal step.
}

}  // namespace
}  // namespace tauwalk::steering
