#include "tauwalk/gait/swing.h"

#include <gtest/gtest.h>

#include "support/obstacles.h"

namespace tauwalk::gait {
namespace {

constexpr double kTolerance = 1e-9;

world::Obstacle Rail(double x, double depth, double height) {
  return world::MakeObstacle(test_support::BoxObstacle("rail", {x, 0.0}, {depth, 2.0}, height),
                             ObstacleId(0));
}

record::Footstep Swing(double from, double to, double apex, double hold_begin, double hold_end) {
  record::Footstep s;
  s.from = {from, 0.05};
  s.to = {to, 0.05};
  s.apex_m = apex;
  s.hold_begin = hold_begin;
  s.hold_end = hold_end;
  return s;
}

TEST(SwingTest, SoleRisesHoldsAndFallsContinuously) {
  const record::Footstep s = Swing(0.0, 1.5, 0.4, 0.3, 0.6);
  EXPECT_EQ(SoleHeightAt(s, 0.0), 0.0);
  EXPECT_EQ(SoleHeightAt(s, 1.0), 0.0);
  EXPECT_NEAR(SoleHeightAt(s, 0.3), 0.4, kTolerance);
  EXPECT_NEAR(SoleHeightAt(s, 0.45), 0.4, kTolerance);
  EXPECT_NEAR(SoleHeightAt(s, 0.6), 0.4, kTolerance);
  double previous = 0.0;
  for (double u = 0.0; u <= 1.0; u += 0.001) {
    const double h = SoleHeightAt(s, u);
    EXPECT_LT(std::abs(h - previous), 0.01) << u;  // no jumps
    previous = h;
  }
}

TEST(SwingTest, NormalSwingPeaksAtMidSwing) {
  const record::Footstep s = Swing(0.0, 1.4, 0.02, 0.5, 0.5);
  EXPECT_NEAR(SoleHeightAt(s, 0.5), 0.02, kTolerance);
  EXPECT_LT(SoleHeightAt(s, 0.25), 0.02);
}

TEST(SwingTest, CrossingFractionIsTheMiddleOfTheChord) {
  const world::Obstacle rail = Rail(1.28, 0.06, 0.3);
  const std::optional<double> f = CrossingFraction(rail, {0.0, 0.0}, {1.6, 0.0});
  ASSERT_TRUE(f.has_value());
  EXPECT_NEAR(*f, 0.8, kTolerance);
  EXPECT_FALSE(CrossingFraction(rail, {0.0, 0.0}, {1.0, 0.0}).has_value());
}

TEST(SwingTest, ClearanceIsTheLowestSoleOverTheObstacle) {
  const body::Body b = body::MakeBody(1.75, 1.35).value();
  const world::Obstacle rail = Rail(1.28, 0.06, 0.3);
  record::Footstep s = Swing(0.0, 1.6, 0.45, 0.0, 0.0);
  const std::optional<world::Interval> over = FootOverInterval(rail, s, b);
  ASSERT_TRUE(over.has_value());
  // The foot is over the rail from when its toe reaches the near edge to when its heel leaves the
  // far edge.
  EXPECT_NEAR(over->lo * 1.6, 1.25 - b.toe_ahead_of_centre, 1e-9);
  EXPECT_NEAR(over->hi * 1.6, 1.31 + b.heel_behind_centre, 1e-9);
  s.hold_begin = over->lo;
  s.hold_end = over->hi;
  EXPECT_NEAR(*SwingClearance(rail, s, b), 0.15, kTolerance);
  // A swing that holds too late dips into the rail.
  s.hold_begin = over->lo + 0.1;
  s.hold_end = over->hi;
  EXPECT_LT(*SwingClearance(rail, s, b), 0.15);
}

}  // namespace
}  // namespace tauwalk::gait
