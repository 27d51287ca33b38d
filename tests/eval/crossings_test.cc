// Crossings measured from the footsteps: fractions, clearances, the steps adjusted before them.
#include <gtest/gtest.h>

#include <vector>

#include "eval/eval_test_util.h"
#include "tauwalk/eval/metrics.h"

namespace tauwalk::eval {
namespace {

using record::Foot;
using test_support::BoxObstacle;
using test_support::CylinderObstacle;
using test_support::Key;
using test_support::MakeActor;
using test_support::MakeRun;
using test_support::MakeWorld;
using test_support::Raised;
using test_support::Swing;

constexpr double kFractionTol = 1e-9;  // chord midpoints of axis-aligned boxes are exact
constexpr double kClearanceTol = 1e-9;

// 3x^2 - 2x^3, the rise of gait::SoleHeightAt, worked by hand in the tests below.
double SmoothStep(double x) { return x * x * (3.0 - 2.0 * x); }

// A kerb-like box 0.1 m deep (x), 1 m wide (z), 0.15 m high at the origin, crossed left foot first.
//   lead (left) -1.28 -> 0.32 over x in [-0.05, 0.05]: chord middle 1.28 m into a 1.6 m swing =
//   0.80; trail (right) -0.56 -> 1.04: 0.56 / 1.6 = 0.35.
record::ActorRecord BoxCrossing() {
  record::ActorRecord a = MakeActor("walker", {-2.0, -0.05}, {-2.0, 0.05});
  a.goal = {1.76, 0.0};
  a.footsteps = {
      Swing(Foot::kRight, 0.0, 0.4, {-2.0, 0.05}, {-0.56, 0.05}),
      Swing(Foot::kLeft, 0.5, 0.9, {-2.0, -0.05}, {-1.28, -0.05}),
      Raised(Swing(Foot::kLeft, 1.0, 1.5, {-1.28, -0.05}, {0.32, -0.05}, 0.30), 0.6, 0.95),
      Raised(Swing(Foot::kRight, 1.6, 2.1, {-0.56, 0.05}, {1.04, 0.05}, 0.27), 0.2, 0.5),
      Swing(Foot::kLeft, 2.2, 2.6, {0.32, -0.05}, {1.76, -0.05}),
      Swing(Foot::kRight, 2.7, 3.0, {1.04, 0.05}, {1.76, 0.05}),
  };
  a.root = {Key(0.0, {-2.0, 0.0}, 1.2533), Key(3.0, {1.76, 0.0}, 0.0)};
  a.time_s = 3.0;
  // What the planner claims; the metrics must measure, not copy this.
  record::Crossing claimed;
  claimed.lead_step = 0;
  claimed.lead_fraction = 0.5;
  claimed.lead_clearance_m = 1.0;
  a.crossings = {claimed};
  return a;
}

TEST(Crossings, BoxCrossingFractionsAndClearancesFromFootsteps) {
  const world::World world = MakeWorld({BoxObstacle("kerb", {0.0, 0.0}, {0.1, 1.0}, 0.15)});
  const RunMetrics metrics = Evaluate(world, MakeRun({BoxCrossing()}));
  const ActorMetrics& m = metrics.actors[0];
  ASSERT_EQ(m.crossings.size(), 1u);
  const CrossingFigures& c = m.crossings[0];
  EXPECT_EQ(c.obstacle_name, "kerb");
  EXPECT_EQ(c.obstacle, world.Find("kerb"));
  EXPECT_DOUBLE_EQ(c.obstacle_height_m, 0.15);
  EXPECT_EQ(c.lead_step, 2);
  EXPECT_EQ(c.trail_step, 3);
  EXPECT_NEAR(c.lead_fraction, 0.80, kFractionTol);
  EXPECT_NEAR(c.trail_fraction, 0.35, kFractionTol);
  // Lead: some part of the foot is over the box while its centre is in [-0.05 - toe, 0.05 + heel]
  // = 1.09035..1.45635 m into the swing, fractions 0.681..0.910, inside the hold 0.6..0.95 at
  // 0.30 m: clearance 0.30 - 0.15. Trail: 0.231..0.460 inside its hold 0.2..0.5 at 0.27 m.
  EXPECT_NEAR(c.lead_clearance_m, 0.15, kClearanceTol);
  EXPECT_NEAR(c.trail_clearance_m, 0.12, kClearanceTol);
  // The step before the lead: landings (-0.56, 0.05) -> (-1.28, -0.05), 0.727 m, normal.
  EXPECT_TRUE(c.adjusted_steps_before.empty());
  EXPECT_TRUE(m.contacts.empty());
  EXPECT_EQ(m.lead_fraction.count, 1);
  EXPECT_NEAR(m.lead_fraction.mean, 0.80, kFractionTol);
  EXPECT_EQ(m.trail_clearance_m.count, 1);
  EXPECT_NEAR(m.trail_clearance_m.max, 0.12, kClearanceTol);
  // The raised swings do not count as normal ones.
  EXPECT_NEAR(m.normal_swing_min_clearance_m, 0.02, kClearanceTol);
}

TEST(Crossings, LowSwingOverCanIsCrossingWithNegativeClearance) {
  // A can (r 0.035, 0.12 m) under a normal swing -0.7 -> 0.7 with a 0.05 m apex at mid-swing.
  const world::World world = MakeWorld({CylinderObstacle("can", {0.0, 0.0}, 0.035, 0.12)});
  record::ActorRecord a = MakeActor("walker", {-0.7, 0.0}, {-0.35, 0.1});
  a.footsteps = {Swing(Foot::kLeft, 1.0, 1.4, {-0.7, 0.0}, {0.7, 0.0}, 0.05)};
  a.root = {Key(0.0, {-0.5, 0.05}, 0.5), Key(1.4, {0.2, 0.05}, 0.0)};
  const ActorMetrics m = Evaluate(world, MakeRun({a})).actors[0];
  ASSERT_EQ(m.crossings.size(), 1u);
  const CrossingFigures& c = m.crossings[0];
  EXPECT_NEAR(c.lead_fraction, 0.5, kFractionTol);
  EXPECT_EQ(c.trail_step, -1);
  // The foot is over the can (0.665..0.735 m along the swing) from 0.665 - toe 0.13965 to
  // 0.735 + heel 0.12635 m: fractions 0.37525..0.61525. The sole rises 0.05 SmoothStep(s / 0.5)
  // and is lowest at the start: 0.05 SmoothStep(0.7505) = 0.04222 m, 0.07778 m into the can.
  const double lowest = 0.05 * SmoothStep(0.37525 / 0.5);
  EXPECT_NEAR(c.lead_clearance_m, lowest - 0.12, kClearanceTol);
  EXPECT_EQ(m.trail_fraction.count, 0);

  ASSERT_EQ(m.contacts.size(), 1u);
  EXPECT_EQ(m.contacts[0].kind, ContactKind::kSwingThrough);
  EXPECT_EQ(m.contacts[0].obstacle_name, "can");
  EXPECT_NEAR(m.contacts[0].depth_m, 0.12 - lowest, kClearanceTol);
  // The foot moves uniformly over its 0.4 s swing: it reaches the can 0.37525 of the way.
  EXPECT_NEAR(m.contacts[0].t_s, 1.0 + 0.37525 * 0.4, 1e-9);
}

TEST(Crossings, SwingOverLampPostIsContactNotCrossing) {
  // A lamp post is far above the knee: a swing line over it walks into it.
  const world::World world = MakeWorld({CylinderObstacle("post", {0.0, 0.3}, 0.08, 3.5)});
  record::ActorRecord a = MakeActor("walker", {-0.7, 0.3}, {-0.7, 0.4});
  a.footsteps = {Swing(Foot::kLeft, 1.0, 1.4, {-0.7, 0.3}, {0.7, 0.3}, 0.05)};
  a.root = {Key(0.0, {-0.7, -1.0}, 0.0), Key(1.4, {-0.7, -1.0}, 0.0)};  // body far away
  const ActorMetrics m = Evaluate(world, MakeRun({a})).actors[0];
  EXPECT_TRUE(m.crossings.empty());
  ASSERT_EQ(m.contacts.size(), 1u);
  EXPECT_EQ(m.contacts[0].kind, ContactKind::kSwingThrough);
  // Over the post from 0.62 - 0.13965 to 0.78 + 0.12635 m of the 1.4 m swing: lowest at 0.34311.
  const double lowest = 0.05 * SmoothStep((0.62 - 0.13965) / 1.4 / 0.5);
  EXPECT_NEAR(m.contacts[0].depth_m, 3.5 - lowest, kClearanceTol);
}

// Landings along +X with feet 0.1 m apart, the lead swing crossing a box at x = `box_x`. `advances`
// are the forward advances between consecutive landings before the lead swing.
struct ApproachCase {
  record::ActorRecord actor;
  double box_x = 0.0;
};

ApproachCase Approach(double nominal, const std::vector<double>& advances) {
  ApproachCase out;
  record::ActorRecord& a = out.actor;
  a = MakeActor("walker", {0.0, -0.05}, {0.0, 0.05});
  a.body.step_length = nominal;
  Vec2 last[2] = {a.stance_left, a.stance_right};
  double x = 0.36;
  double t = 0.0;
  auto add = [&](double to_x, double apex) {
    const int k = static_cast<int>(a.footsteps.size());
    const Foot foot = k % 2 == 0 ? Foot::kLeft : Foot::kRight;
    const Vec2 to(to_x, foot == Foot::kLeft ? -0.05 : 0.05);
    a.footsteps.push_back(Swing(foot, t, t + 0.4, last[static_cast<int>(foot)], to, apex));
    last[static_cast<int>(foot)] = to;
    t += 0.5;
  };
  add(x, 0.02);
  for (double d : advances) add(x += d, 0.02);
  // The lead swing starts from the landing two back and goes 1.44 m; the box sits 0.8 of the way.
  const double from_x = a.footsteps[a.footsteps.size() - 2].to.x();
  out.box_x = from_x + 0.8 * 1.44;
  add(from_x + 1.44, 0.3);
  a.root = {Key(0.0, {0.0, 0.0}, 1.0), Key(t, {t, 0.0}, 0.0)};
  return out;
}

std::vector<int> AdjustedBefore(const ApproachCase& c) {
  const world::World world = MakeWorld({BoxObstacle("kerb", {c.box_x, 0.0}, {0.1, 1.0}, 0.15)});
  const ActorMetrics m = Evaluate(world, MakeRun({c.actor})).actors[0];
  EXPECT_EQ(m.crossings.size(), 1u);
  if (m.crossings.empty()) return {};
  return m.crossings[0].adjusted_steps_before;
}

TEST(Crossings, AdjustedStepsBeforeFollowsTracecheck) {
  // Nominal 0.72 m, so "adjusted" is a landing-to-landing distance off by more than 0.072 m.
  // tracecheck measures the Euclidean distance, step width included (0.1 m here):
  //   k = 1, 2: 0.72 -> 0.7269 m, normal;         k = 3: 0.70 -> 0.7071 m, normal;
  //   k = 4: 0.79 -> 0.7963 m, adjusted (by the forward advance alone, 0.07 m, it would not be);
  //   k = 5: 0.50 -> 0.5099 m, adjusted.
  // The lead swing is step 6: k reports as 6 - 1 - k, so k = 4 -> 1 and k = 5 -> 0.
  const ApproachCase c = Approach(0.72, {0.72, 0.72, 0.70, 0.79, 0.50});
  EXPECT_EQ(AdjustedBefore(c), (std::vector<int>{0, 1}));
}

TEST(Crossings, AdjustedStepsBeforeKeepsOnlyTheLastEight) {
  // Lead swing is step 11; short steps k = 1, 2, 3 would report 9, 8, 7: only 7 is kept.
  const ApproachCase c =
      Approach(0.72, {0.50, 0.50, 0.50, 0.72, 0.72, 0.72, 0.72, 0.72, 0.72, 0.72});
  EXPECT_EQ(AdjustedBefore(c), (std::vector<int>{7}));
}

TEST(Crossings, ObstaclesAreReportedInIdOrder) {
  // Two kerbs, the second in the scene crossed first.
  const world::World world = MakeWorld({BoxObstacle("far", {2.0, 0.0}, {0.1, 1.0}, 0.1),
                                        BoxObstacle("near", {0.0, 0.0}, {0.1, 1.0}, 0.1)});
  record::ActorRecord a = MakeActor("walker", {-1.0, -0.05}, {-1.0, 0.05});
  a.footsteps = {Swing(Foot::kLeft, 0.0, 0.5, {-1.0, -0.05}, {0.5, -0.05}, 0.3),
                 Swing(Foot::kRight, 0.6, 1.1, {-1.0, 0.05}, {1.2, 0.05}, 0.3),
                 Swing(Foot::kLeft, 1.2, 1.7, {0.5, -0.05}, {2.5, -0.05}, 0.3)};
  a.root = {Key(0.0, {-1.0, 0.0}, 1.0), Key(1.7, {0.7, 0.0}, 0.0)};
  const ActorMetrics m = Evaluate(world, MakeRun({a})).actors[0];
  ASSERT_EQ(m.crossings.size(), 2u);
  EXPECT_EQ(m.crossings[0].obstacle_name, "far");
  EXPECT_EQ(m.crossings[0].lead_step, 2);
  EXPECT_EQ(m.crossings[1].obstacle_name, "near");
  EXPECT_EQ(m.crossings[1].lead_step, 0);
  EXPECT_EQ(m.crossings[1].trail_step, 1);
}

}  // namespace
}  // namespace tauwalk::eval
