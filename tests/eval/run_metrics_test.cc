// Summaries, run totals over actors, and determinism.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <utility>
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

constexpr double kTol = 1e-12;

TEST(Summarize, CountMeanMinMax) {
  const Summary s = Summarize({1.0, 6.0, 2.0});
  EXPECT_EQ(s.count, 3);
  EXPECT_NEAR(s.mean, 3.0, kTol);
  EXPECT_EQ(s.min, 1.0);
  EXPECT_EQ(s.max, 6.0);
}

TEST(Summarize, NothingIsAllZero) {
  const Summary s = Summarize({});
  EXPECT_EQ(s.count, 0);
  EXPECT_EQ(s.mean, 0.0);
  EXPECT_EQ(s.min, 0.0);
  EXPECT_EQ(s.max, 0.0);
}

TEST(Summarize, NegativeValues) {
  const Summary s = Summarize({-0.5, -0.1});
  EXPECT_NEAR(s.mean, -0.3, kTol);
  EXPECT_EQ(s.min, -0.5);
  EXPECT_EQ(s.max, -0.1);
}

TEST(ContactKind, Names) {
  EXPECT_STREQ(ContactKindName(ContactKind::kFootOnObstacle), "foot_on_obstacle");
  EXPECT_STREQ(ContactKindName(ContactKind::kSwingThrough), "swing_through");
  EXPECT_STREQ(ContactKindName(ContactKind::kBody), "body");
}

// A world with a kerb at x = 0 and a lamp post at (10, 0.18).
world::World TwoObstacleWorld() {
  return MakeWorld({BoxObstacle("kerb", {0.0, 0.0}, {0.1, 1.0}, 0.15),
                    CylinderObstacle("post", {10.0, 0.18}, 0.08, 3.5)});
}

// Steps over the kerb: lead fraction 0.8 with 0.15 m clearance, trail 0.35 with 0.12 m.
record::ActorRecord Stepper(const world::World& world) {
  record::ActorRecord a = MakeActor("stepper", {-1.28, -0.05}, {-0.56, 0.05});
  a.footsteps = {
      Raised(Swing(Foot::kLeft, 1.0, 1.5, {-1.28, -0.05}, {0.32, -0.05}, 0.30), 0.6, 0.95),
      Raised(Swing(Foot::kRight, 1.6, 2.1, {-0.56, 0.05}, {1.04, 0.05}, 0.27), 0.2, 0.5)};
  a.root = {Key(0.0, {-1.0, 0.0}, 0.5), Key(2.1, {0.05, 0.0}, 0.0)};
  a.reached_goal = true;
  record::Decision d;
  d.obstacle = world.Find("kerb");
  d.action = record::Action::kStepOver;
  a.decisions = {d};
  return a;
}

// Steps over the kerb with a single swing (lead 0.5, clearance 0.10 m), then brushes the post.
record::ActorRecord Brusher(const world::World& world) {
  record::ActorRecord a = MakeActor("brusher", {-0.8, -0.05}, {-0.8, 0.05});
  a.footsteps = {Raised(Swing(Foot::kLeft, 0.0, 0.5, {-0.8, -0.05}, {0.8, -0.05}, 0.25), 0.2, 0.8)};
  a.root = {Key(0.0, {8.0, 0.0}, 1.0), Key(4.0, {12.0, 0.0}, 0.0)};
  record::Decision d;
  d.obstacle = world.Find("post");
  d.action = record::Action::kWalkAround;
  a.decisions = {d};
  return a;
}

TEST(RunMetrics, TotalsAndSummariesOverActors) {
  const world::World world = TwoObstacleWorld();
  const RunMetrics r = Evaluate(world, MakeRun({Stepper(world), Brusher(world)}));
  ASSERT_EQ(r.actors.size(), 2u);
  EXPECT_EQ(r.actors[0].id, "stepper");
  EXPECT_EQ(r.actors[1].id, "brusher");
  EXPECT_EQ(r.actors_reached_goal, 1);
  EXPECT_EQ(r.step_overs, 1);
  EXPECT_EQ(r.walk_arounds, 1);
  EXPECT_EQ(r.contacts, 1);  // the brusher's body against the post
  ASSERT_EQ(r.actors[1].contacts.size(), 1u);
  EXPECT_EQ(r.actors[1].contacts[0].kind, ContactKind::kBody);
  // Lead fractions 0.8 and 0.5, clearances 0.15 and 0.25 - 0.15; one trail (0.35, 0.12).
  EXPECT_EQ(r.lead_fraction.count, 2);
  EXPECT_NEAR(r.lead_fraction.mean, 0.65, 1e-9);
  EXPECT_NEAR(r.lead_fraction.min, 0.5, 1e-9);
  EXPECT_NEAR(r.lead_fraction.max, 0.8, 1e-9);
  EXPECT_NEAR(r.lead_clearance_m.min, 0.10, 1e-9);
  EXPECT_NEAR(r.lead_clearance_m.max, 0.15, 1e-9);
  EXPECT_EQ(r.trail_fraction.count, 1);
  EXPECT_NEAR(r.trail_fraction.mean, 0.35, 1e-9);
  EXPECT_EQ(r.trail_clearance_m.count, 1);
  EXPECT_NEAR(r.trail_clearance_m.mean, 0.12, 1e-9);
}

TEST(RunMetrics, EmptyRunIsAllZero) {
  const RunMetrics r = Evaluate(TwoObstacleWorld(), MakeRun({}));
  EXPECT_TRUE(r.actors.empty());
  EXPECT_EQ(r.actors_reached_goal, 0);
  EXPECT_EQ(r.contacts, 0);
  EXPECT_EQ(r.lead_fraction.count, 0);
  EXPECT_EQ(r.trail_clearance_m.max, 0.0);
}

// Every figure, printed exactly (hexfloat), so two evaluations can be compared bit for bit.
std::string Fingerprint(const RunMetrics& r) {
  std::ostringstream out;
  out << std::hexfloat;
  for (const ActorMetrics& a : r.actors) {
    const GaitFigures& g = a.gait;
    out << a.id << g.steps << g.distance_m << g.walking_time_s << g.speed_mps
        << g.cadence_steps_per_min << g.step_length_median_m << g.step_width_median_m
        << g.stance_fraction << g.double_support_fraction << a.goal_distance_m
        << a.normal_swing_min_clearance_m << a.walk_around_min_side_clearance_m << '\n';
    for (const CrossingFigures& c : a.crossings) {
      out << c.obstacle.index() << c.lead_step << c.trail_step << c.lead_fraction
          << c.trail_fraction << c.lead_clearance_m << c.trail_clearance_m << '\n';
    }
    for (const Contact& c : a.contacts) {
      out << c.obstacle.index() << static_cast<int>(c.kind) << c.t_s << c.depth_m << '\n';
    }
  }
  return out.str();
}

TEST(RunMetrics, SameInputSameOutput) {
  const world::World world = TwoObstacleWorld();
  const record::RunRecord run = MakeRun({Stepper(world), Brusher(world)});
  const std::string first = Fingerprint(Evaluate(world, run));
  EXPECT_EQ(Fingerprint(Evaluate(world, run)), first);
}

TEST(RunMetrics, ActorFiguresDoNotDependOnActorOrder) {
  const world::World world = TwoObstacleWorld();
  const RunMetrics forward = Evaluate(world, MakeRun({Stepper(world), Brusher(world)}));
  const RunMetrics reverse = Evaluate(world, MakeRun({Brusher(world), Stepper(world)}));
  RunMetrics swapped = reverse;
  std::swap(swapped.actors[0], swapped.actors[1]);
  EXPECT_EQ(Fingerprint(swapped), Fingerprint(forward));
  EXPECT_EQ(reverse.lead_fraction.mean, forward.lead_fraction.mean);
}

}  // namespace
}  // namespace tauwalk::eval
