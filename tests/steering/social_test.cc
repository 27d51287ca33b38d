#include "tauwalk/steering/social.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <span>
#include <vector>

namespace tauwalk::steering {
namespace {

const auto kAllClear = [](const Vec2&) { return true; };

// A walker at the origin heading along +X at 1.35 m/s.
SocialWalker WalkerAtOrigin() {
  SocialWalker w;
  w.position = {0.0, 0.0};
  w.preferred = {1.0, 0.0};
  w.speed = 1.35;
  w.radius = 0.23;
  return w;
}

TEST(TimeToCollision, HeadOnClosesTheGapAtTheClosingSpeed) {
  // 10 m apart, closing at 2 m/s, touching at 1 m: 4.5 s.
  EXPECT_NEAR(TimeToCollision({10.0, 0.0}, {2.0, 0.0}, 1.0), 4.5, 1e-12);
}

TEST(TimeToCollision, ParallelOrRecedingNeverMeets) {
  EXPECT_TRUE(std::isinf(TimeToCollision({10.0, 0.0}, {-1.0, 0.0}, 1.0)));
  EXPECT_TRUE(std::isinf(TimeToCollision({0.0, 3.0}, {1.0, 0.0}, 1.0)));  // passes 3 m aside
}

TEST(TimeToCollision, OverlappingIsImmediate) {
  EXPECT_EQ(TimeToCollision({0.5, 0.0}, {1.0, 0.0}, 1.0), 0.0);
}

TEST(InteractionEnergy, FallsWithTimeToCollision) {
  const SocialConfig config;
  EXPECT_GT(InteractionEnergy(0.5, config), InteractionEnergy(1.0, config));
  EXPECT_GT(InteractionEnergy(1.0, config), InteractionEnergy(3.0, config));
  EXPECT_EQ(InteractionEnergy(INFINITY, config), 0.0);
  // The power law itself: k / tau^2 * exp(-tau / tau0).
  EXPECT_NEAR(InteractionEnergy(2.0, config),
              config.energy_k / 4.0 * std::exp(-2.0 / config.tau0_s), 1e-12);
}

TEST(ChooseSocialStep, AloneKeepsThePreferredWalk) {
  const SocialChoice c =
      ChooseSocialStep(WalkerAtOrigin(), {}, DegToRad(30), SocialConfig{}, kAllClear);
  EXPECT_FALSE(c.adjusted);
  EXPECT_EQ(c.speed_fraction, 1.0);
  EXPECT_NEAR(c.heading.x(), 1.0, 1e-12);
}

TEST(ChooseSocialStep, HeadOnWalkerIsAvoidedByTurningRight) {
  const std::vector<Neighbour> others = {{{6.0, 0.0}, {-1.35, 0.0}, 0.23}};
  const SocialChoice c =
      ChooseSocialStep(WalkerAtOrigin(), others, DegToRad(30), SocialConfig{}, kAllClear);
  ASSERT_TRUE(c.adjusted);
  // Right of +X (yaw negative) is +Z in tauwalk's convention: LeftOf(+X) is -Z.
  EXPECT_GT(c.heading.y(), 0.0);
  EXPECT_GT(c.least_tau_s, TimeToCollision({6.0, 0.0}, {2.7, 0.0}, 0.56));
}

TEST(ChooseSocialStep, NeverTakesADirectionThatIsNotClear) {
  const std::vector<Neighbour> others = {{{4.0, 0.0}, {-1.35, 0.0}, 0.23}};
  // Only the preferred heading and turns to the left (negative z) are clear.
  const auto left_only = [](const Vec2& d) { return d.y() <= 1e-9; };
  const SocialChoice c =
      ChooseSocialStep(WalkerAtOrigin(), others, DegToRad(30), SocialConfig{}, left_only);
  ASSERT_TRUE(c.adjusted);
  EXPECT_LE(c.heading.y(), 1e-9);
}

TEST(ChooseSocialStep, SlowsBehindAWalkerCrossingItsPath) {
  // A walker crossing from the right, about to pass in front: the cheapest answer is to let it.
  const std::vector<Neighbour> others = {{{2.0, 1.5}, {0.0, -1.35}, 0.23}};
  const auto none = [](const Vec2&) { return false; };  // no turning at all
  const SocialChoice c =
      ChooseSocialStep(WalkerAtOrigin(), others, DegToRad(30), SocialConfig{}, none);
  ASSERT_TRUE(c.adjusted);
  EXPECT_LT(c.speed_fraction, 1.0);
}

TEST(TimeToCollisionStopping, AWalkerThatStopsShortNeverMeets) {
  // Walking at 1 m/s toward a standing walker 3 m off (touching at 0.5 m), but stopping after 1 s.
  EXPECT_TRUE(
      std::isinf(TimeToCollisionStopping({3.0, 0.0}, {1.0, 0.0}, 1.0, {0.0, 0.0}, INFINITY, 0.5)));
  // Walking on, it meets it after 2.5 s.
  EXPECT_NEAR(TimeToCollisionStopping({3.0, 0.0}, {1.0, 0.0}, INFINITY, {0.0, 0.0}, INFINITY, 0.5),
              2.5, 1e-12);
}

TEST(TimeToCollisionStopping, TheOtherWalksIntoOneStandingAtItsGoal) {
  // This walker stands after 1 s, 2 m on; the other comes along the same line from 5 m at 1 m/s
  // and touches it (0.5 m) when 2.5 m have closed: at 2.5 s.
  EXPECT_NEAR(TimeToCollisionStopping({5.0, 0.0}, {2.0, 0.0}, 1.0, {-1.0, 0.0}, INFINITY, 0.5),
              1.0 + 1.5, 1e-12);
}

TEST(ChooseSocialStep, StopsWhenEveryStepWouldMeetSomeone) {
  // Someone stands 0.9 m ahead and nothing may turn: no step leaves room to stop before touching.
  const std::vector<Neighbour> others = {{{0.9, 0.0}, {0.0, 0.0}, 0.23}};
  const auto none = [](const Vec2&) { return false; };
  const SocialChoice c =
      ChooseSocialStep(WalkerAtOrigin(), others, DegToRad(30), SocialConfig{}, none);
  EXPECT_TRUE(c.stop);
  // Far enough off, the slowest step is safe and taken.
  const std::vector<Neighbour> far = {{{2.2, 0.0}, {0.0, 0.0}, 0.23}};
  const SocialChoice d =
      ChooseSocialStep(WalkerAtOrigin(), far, DegToRad(30), SocialConfig{}, none);
  EXPECT_FALSE(d.stop);
  EXPECT_LT(d.speed_fraction, 1.0);
}

TEST(TimeToContact, FollowsEachLegInTurn) {
  // Past a standing walker 1 m to the side of the first leg (touching at 0.5 m): clear along it,
  // then the second leg turns toward it and touches half way up, 0.5 s into it.
  const std::array<Leg, 2> own = {Leg{{1.0, 0.0}, 2.0}, Leg{{0.0, 1.0}, 3.0}};
  const std::array<Leg, 1> standing = {Leg{{0.0, 0.0}}};
  EXPECT_NEAR(TimeToContact({2.0, 1.0}, own, standing, 0.5), 2.5, 1e-12);
  // Along the first leg alone (then standing at its end) the two never touch.
  EXPECT_TRUE(std::isinf(TimeToContact({2.0, 1.0}, std::span(own).first(1), standing, 0.5)));
}

TEST(ChooseSocialStep, KeepsItsDistanceBehindOneWhoMightStop) {
  // One walks 1 m ahead at the same pace: walking on, the gap never closes. But should it stop
  // as soon as it can (the rest of its step, then a closing step), the one behind at full pace
  // would run into it before standing itself, so it drops back.
  Neighbour ahead{{1.0, 0.0}, {1.35, 0.0}, 0.23};
  ahead.stopping = {Leg{{1.35, 0.0}, 0.3}, Leg{{0.65, 0.0}, 0.85}};
  const SocialChoice c =
      ChooseSocialStep(WalkerAtOrigin(), std::span(&ahead, 1), DegToRad(30), SocialConfig{},
                       kAllClear);
  EXPECT_FALSE(c.stop);
  EXPECT_LT(c.speed_fraction, 1.0);
  // One that would walk on even then, far enough ahead to keep the time gap, is followed at full
  // pace.
  ahead.position = {2.0, 0.0};
  ahead.stopping = {Leg{{1.35, 0.0}}, Leg{{1.35, 0.0}}};
  const SocialChoice d =
      ChooseSocialStep(WalkerAtOrigin(), std::span(&ahead, 1), DegToRad(30), SocialConfig{},
                       kAllClear);
  EXPECT_FALSE(d.stop);
  EXPECT_EQ(d.speed_fraction, 1.0);
}

TEST(ChooseSocialStep, GathersSpeedOverStepsAmongOthers) {
  // Slowed to 0.35 last step with someone coming: this step may be at most 0.25 faster.
  SocialWalker w = WalkerAtOrigin();
  w.fastest_fraction = 0.6;
  const std::vector<Neighbour> coming = {{{8.0, 0.0}, {-1.35, 0.0}, 0.23}};
  const SocialChoice c = ChooseSocialStep(w, coming, DegToRad(30), SocialConfig{}, kAllClear);
  EXPECT_LE(c.speed_fraction, 0.6);
  // With no one in play (walking away, side by side), the walk is the preferred one at full pace.
  const std::vector<Neighbour> away = {{{0.0, 4.0}, {1.35, 0.0}, 0.23}};
  const SocialChoice d = ChooseSocialStep(w, away, DegToRad(30), SocialConfig{}, kAllClear);
  EXPECT_FALSE(d.adjusted);
  EXPECT_EQ(d.speed_fraction, 1.0);
}

}  // namespace
}  // namespace tauwalk::steering
