// Gait figures of a hand-made straight walk: ten alternating steps, one every 0.5 s, each swing
// lasting 0.38 s, feet 0.1 m apart.
#include <gtest/gtest.h>

#include <vector>

#include "eval/eval_test_util.h"
#include "tauwalk/eval/metrics.h"

namespace tauwalk::eval {
namespace {

using record::Foot;
using test_support::Key;
using test_support::MakeActor;
using test_support::MakeRun;
using test_support::MakeWorld;
using test_support::Swing;

constexpr double kTol = 1e-9;         // exact arithmetic on hand values
constexpr double kStepPeriodS = 0.5;  // one landing every 0.5 s
constexpr double kSwingS = 0.38;
constexpr double kHalfStepWidthM = 0.05;

// Landing x of each step. Steps 0-1 start (0.35 is a half step), 8-9 stop (feet together at 5.62);
// the steady steps 2-7 advance 0.70, 0.70, 0.75, 0.65, 0.70, 0.72 m.
const std::vector<double> kLandingX = {0.35, 1.05, 1.75, 2.45, 3.20, 3.85, 4.55, 5.27, 5.62, 5.62};

// Step k lands at 0.5 (k + 1) s, left on even k (z = -0.05, the left of +X is -Z), right on odd k.
record::ActorRecord StraightWalk() {
  record::ActorRecord a = MakeActor("walker", {0.0, -kHalfStepWidthM}, {0.0, kHalfStepWidthM});
  a.goal = {5.62, 0.0};
  Vec2 last[2] = {a.stance_left, a.stance_right};
  for (int k = 0; k < static_cast<int>(kLandingX.size()); ++k) {
    const Foot foot = k % 2 == 0 ? Foot::kLeft : Foot::kRight;
    const double z = foot == Foot::kLeft ? -kHalfStepWidthM : kHalfStepWidthM;
    const double land = kStepPeriodS * (k + 1);
    const Vec2 to(kLandingX[k], z);
    a.footsteps.push_back(Swing(foot, land - kSwingS, land, last[static_cast<int>(foot)], to));
    last[static_cast<int>(foot)] = to;
  }
  a.footsteps[4].apex_m = 0.018;  // the lowest normal swing
  // Root: 1.2 m/s for 3 s, then 1.0 m/s for 2 s: 5.6 m.
  a.root = {Key(0.0, {0.0, 0.0}, 1.2), Key(1.0, {1.2, 0.0}, 1.2), Key(2.0, {2.4, 0.0}, 1.2),
            Key(3.0, {3.6, 0.0}, 1.0), Key(4.0, {4.6, 0.0}, 1.0), Key(5.0, {5.6, 0.0}, 0.0)};
  a.time_s = 5.0;
  a.reached_goal = true;
  return a;
}

// The same walk turned by `yaw` about the origin, feet and root heading with it.
record::ActorRecord Turned(record::ActorRecord a, double yaw) {
  for (record::Footstep& s : a.footsteps) {
    s.from = RotateByYaw(s.from, yaw);
    s.to = RotateByYaw(s.to, yaw);
    s.from_yaw += yaw;
    s.to_yaw += yaw;
  }
  for (record::RootKey& k : a.root) {
    k.position = RotateByYaw(k.position, yaw);
    k.yaw += yaw;
  }
  a.stance_left = RotateByYaw(a.stance_left, yaw);
  a.stance_right = RotateByYaw(a.stance_right, yaw);
  a.stance_yaw += yaw;
  a.goal = RotateByYaw(a.goal, yaw);
  return a;
}

void ExpectStraightWalkFigures(const ActorMetrics& m) {
  const GaitFigures& g = m.gait;
  EXPECT_EQ(g.steps, 10);
  EXPECT_NEAR(g.distance_m, 5.6, kTol);  // 1.2 x 3 s + 1.0 x 2 s
  // First lift 0.5 - 0.38 = 0.12 s, last landing 5.0 s.
  EXPECT_NEAR(g.walking_time_s, 4.88, kTol);
  EXPECT_NEAR(g.speed_mps, 5.6 / 4.88, kTol);
  EXPECT_NEAR(g.cadence_steps_per_min, 60.0 * 10 / 4.88, kTol);
  // Steady advances sorted: 0.65, 0.70, 0.70, 0.70, 0.72, 0.75; the start (0.70 from 0.35) and stop
  // (0.35, 0.0) steps are left out, so min and max are the steady extremes.
  EXPECT_NEAR(g.step_length_median_m, 0.70, 1e-9);
  EXPECT_NEAR(g.step_length_min_m, 0.65, 1e-9);
  EXPECT_NEAR(g.step_length_max_m, 0.75, 1e-9);
  EXPECT_NEAR(g.step_width_median_m, 2 * kHalfStepWidthM, 1e-9);
  // A foot stands from its landing to its lift 1.0 - 0.38 = 0.62 s later, in a 1.0 s cycle; the
  // cycle holds two swings of 0.38 s, so both feet are down 1.0 - 0.76 = 0.24 s of it.
  EXPECT_NEAR(g.stance_fraction, 0.62, kTol);
  EXPECT_NEAR(g.double_support_fraction, 0.24, kTol);
  EXPECT_NEAR(m.normal_swing_min_clearance_m, 0.018, kTol);
  EXPECT_NEAR(m.goal_distance_m, 0.02, kTol);  // root ends at 5.6, goal at 5.62
  EXPECT_TRUE(m.contacts.empty());
  EXPECT_TRUE(m.crossings.empty());
}

TEST(GaitFigures, StraightWalkMatchesHandValues) {
  const world::World world = MakeWorld({});
  const RunMetrics metrics = Evaluate(world, MakeRun({StraightWalk()}));
  ASSERT_EQ(metrics.actors.size(), 1u);
  EXPECT_EQ(metrics.actors[0].id, "walker");
  EXPECT_TRUE(metrics.actors[0].reached_goal);
  ExpectStraightWalkFigures(metrics.actors[0]);
  EXPECT_EQ(metrics.actors_reached_goal, 1);
}

TEST(GaitFigures, DoNotDependOnHeading) {
  const world::World world = MakeWorld({});
  const RunMetrics metrics = Evaluate(world, MakeRun({Turned(StraightWalk(), DegToRad(30.0))}));
  ASSERT_EQ(metrics.actors.size(), 1u);
  // Rotation costs a few ulps, nothing more.
  ExpectStraightWalkFigures(metrics.actors[0]);
}

TEST(GaitFigures, ShortWalkUsesEveryStep) {
  // Three steps have no steady ones: both advances (0.7 and 0.35) count.
  record::ActorRecord a = MakeActor("short", {0.0, -0.05}, {0.0, 0.05});
  a.footsteps = {Swing(Foot::kLeft, 0.0, 0.4, {0.0, -0.05}, {0.35, -0.05}),
                 Swing(Foot::kRight, 0.5, 0.9, {0.0, 0.05}, {1.05, 0.05}),
                 Swing(Foot::kLeft, 1.0, 1.4, {0.35, -0.05}, {1.05, -0.05})};
  const RunMetrics metrics = Evaluate(MakeWorld({}), MakeRun({a}));
  const GaitFigures& g = metrics.actors[0].gait;
  EXPECT_NEAR(g.step_length_min_m, 0.0, kTol);
  EXPECT_NEAR(g.step_length_max_m, 0.70, kTol);
  EXPECT_NEAR(g.step_length_median_m, 0.70, kTol);  // upper median of {0.0, 0.7}
  EXPECT_NEAR(g.walking_time_s, 1.4, kTol);
}

TEST(GaitFigures, EmptyRecordGivesZeros) {
  record::ActorRecord a = MakeActor("idle", {0.0, -0.05}, {0.0, 0.05});
  a.goal = {3.0, 4.0};
  const RunMetrics metrics = Evaluate(MakeWorld({}), MakeRun({a}));
  const ActorMetrics& m = metrics.actors[0];
  EXPECT_EQ(m.gait.steps, 0);
  EXPECT_EQ(m.gait.distance_m, 0.0);
  EXPECT_EQ(m.gait.speed_mps, 0.0);
  EXPECT_EQ(m.gait.cadence_steps_per_min, 0.0);
  EXPECT_EQ(m.gait.stance_fraction, 0.0);
  EXPECT_EQ(m.normal_swing_min_clearance_m, 0.0);
  EXPECT_EQ(m.walk_around_min_side_clearance_m, 0.0);
  EXPECT_NEAR(m.goal_distance_m, 5.0, kTol);  // from between the stance feet
}

}  // namespace
}  // namespace tauwalk::eval
