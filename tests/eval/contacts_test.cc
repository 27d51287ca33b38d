// Contacts measured from the footsteps, the root path and the footprints.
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
using test_support::Swing;

constexpr double kDepthTol = 1e-9;
constexpr double kTimeTol = 1e-9;
constexpr double kHalfWidth = test_support::kAdultHalfWidthM;

TEST(Contacts, FootLandingOnBoxEdge) {
  // Box x in [0.9, 1.1]; the left foot lands centred at x = 0.8, its toe reaching 0.93965.
  const world::World world = MakeWorld({BoxObstacle("box", {1.0, 0.0}, {0.2, 0.2}, 0.1)});
  record::ActorRecord a = MakeActor("walker", {-0.6, 0.0}, {-0.6, 0.2});
  a.footsteps = {Swing(Foot::kLeft, 1.0, 1.4, {-0.6, 0.0}, {0.8, 0.0})};
  a.root = {Key(0.0, {-0.6, 0.1}, 0.0), Key(2.0, {-0.6, 0.1}, 0.0)};
  const ActorMetrics m = Evaluate(world, MakeRun({a})).actors[0];
  ASSERT_EQ(m.contacts.size(), 2u);
  // First the toe strikes the box's side as it comes down: over the box from 1.36035 m of the
  // 1.4 m swing, at ground level at landing, so 0.1 m below its top.
  EXPECT_EQ(m.contacts[0].kind, ContactKind::kSwingThrough);
  EXPECT_NEAR(m.contacts[0].t_s, 1.0 + 1.36035 / 1.4 * 0.4, kTimeTol);
  EXPECT_NEAR(m.contacts[0].depth_m, 0.1, kDepthTol);
  // Then it stands on it: the toe edge midpoint and corners are 0.93965 - 0.9 inside the box.
  EXPECT_EQ(m.contacts[1].kind, ContactKind::kFootOnObstacle);
  EXPECT_EQ(m.contacts[1].obstacle_name, "box");
  EXPECT_NEAR(m.contacts[1].t_s, 1.4, kTimeTol);
  EXPECT_NEAR(m.contacts[1].depth_m, 0.03965, kDepthTol);
  EXPECT_EQ(Evaluate(world, MakeRun({a})).contacts, 2);
}

TEST(Contacts, CanSmallerThanFootUnderItIsFound) {
  // A 2 cm can between the foot's centre and toe: no corner, edge midpoint or centre of the foot is
  // on it, but its centre is under the foot, 0.02 m inside its own footprint.
  const world::World world = MakeWorld({CylinderObstacle("can", {0.065, 0.0}, 0.02, 0.05)});
  record::ActorRecord a = MakeActor("walker", {0.0, 0.0}, {0.0, 0.2});
  a.root = {Key(0.5, {0.0, 0.1}, 0.0), Key(1.0, {0.0, 0.1}, 0.0)};
  const ActorMetrics m = Evaluate(world, MakeRun({a})).actors[0];
  ASSERT_EQ(m.contacts.size(), 1u);
  EXPECT_EQ(m.contacts[0].kind, ContactKind::kFootOnObstacle);
  EXPECT_NEAR(m.contacts[0].t_s, 0.5, kTimeTol);  // standing from the first root key
  EXPECT_NEAR(m.contacts[0].depth_m, 0.02, kDepthTol);
}

TEST(Contacts, StandingOnBoxWithBothFeetIsOneEpisode) {
  // A 1 m mat-like box; both stance feet (z = -/+0.05) stand on it for the whole record.
  const world::World world = MakeWorld({BoxObstacle("mat", {0.0, 0.0}, {1.0, 1.0}, 0.05)});
  record::ActorRecord a = MakeActor("walker", {0.0, -0.05}, {0.0, 0.05});
  a.root = {Key(0.0, {0.0, 0.0}, 0.0), Key(1.0, {0.0, 0.0}, 0.0)};
  const ActorMetrics m = Evaluate(world, MakeRun({a})).actors[0];
  ASSERT_EQ(m.contacts.size(), 1u);
  EXPECT_EQ(m.contacts[0].kind, ContactKind::kFootOnObstacle);
  // The deepest sample is a foot's inner edge midpoint, 0.05 - 0.048125 = 0.001875 m off the box's
  // centre line, so 0.5 - 0.001875 m from its nearest (z) edge.
  EXPECT_NEAR(m.contacts[0].depth_m, 0.498125, kDepthTol);
}

// A root walking +X at 1 m/s along z = 0 from t = 0; a lamp post (r 0.08) centred 0.18 m to the
// side, so its edge passes 0.1 m from the root at x = 2.
record::ActorRecord PastLampPost() {
  record::ActorRecord a = MakeActor("walker", {0.0, -0.05}, {0.0, 0.05});
  a.root = {Key(0.0, {0.0, 0.0}, 1.0), Key(4.0, {4.0, 0.0}, 0.0)};
  a.time_s = 4.0;
  record::Decision d;
  d.action = record::Action::kWalkAround;
  a.decisions = {d};
  return a;
}

TEST(Contacts, RootPassingLampPostTouchesBody) {
  const world::World world = MakeWorld({CylinderObstacle("post", {2.0, 0.18}, 0.08, 3.5)});
  record::ActorRecord a = PastLampPost();
  a.decisions[0].obstacle = world.Find("post");
  const ActorMetrics m = Evaluate(world, MakeRun({a})).actors[0];
  ASSERT_EQ(m.contacts.size(), 1u);
  EXPECT_EQ(m.contacts[0].kind, ContactKind::kBody);
  EXPECT_EQ(m.contacts[0].obstacle_name, "post");
  // The body's side (0.226625 m) meets the post when |x - 2| < sqrt(0.306625^2 - 0.18^2) = 0.2482:
  // from x = 1.7518; the first 50 Hz sample after that is t = 1.76 s.
  EXPECT_NEAR(m.contacts[0].t_s, 1.76, kTimeTol);
  EXPECT_NEAR(m.contacts[0].depth_m, kHalfWidth - 0.1, kDepthTol);  // sample at x = 2 exactly
  EXPECT_EQ(m.walk_arounds, 1);
  EXPECT_NEAR(m.walk_around_min_side_clearance_m, 0.1 - kHalfWidth, kDepthTol);
}

TEST(Contacts, BodyPassingPostTwiceIsTwoEpisodes) {
  // Past the post to x = 4, a second's pause turning round, and back: heading -X from t = 5.
  const world::World world = MakeWorld({CylinderObstacle("post", {2.0, 0.18}, 0.08, 3.5)});
  record::ActorRecord a = MakeActor("walker", {0.0, -0.05}, {0.0, 0.05});
  a.root = {Key(0.0, {0.0, 0.0}, 1.0), Key(4.0, {4.0, 0.0}, 0.0), Key(5.0, {4.0, 0.0}, 1.0, kPi),
            Key(9.0, {0.0, 0.0}, 0.0, kPi)};
  const ActorMetrics m = Evaluate(world, MakeRun({a})).actors[0];
  ASSERT_EQ(m.contacts.size(), 2u);
  EXPECT_NEAR(m.contacts[0].t_s, 1.76, kTimeTol);
  // Back at x = 4 - (t - 5) < 2.2482 from t = 6.7518: sample 6.76 s.
  EXPECT_NEAR(m.contacts[1].t_s, 6.76, kTimeTol);
  EXPECT_NEAR(m.contacts[1].depth_m, kHalfWidth - 0.1, kDepthTol);
}

TEST(Contacts, KneeHighObstacleNeverTouchesBody) {
  // A 0.4 m box right on the root path is a matter for the feet, not the body.
  const world::World world = MakeWorld({BoxObstacle("crate", {2.0, 1.0}, {0.3, 0.3}, 0.4)});
  record::ActorRecord a = MakeActor("walker", {0.0, -0.05}, {0.0, 0.05});
  a.root = {Key(0.0, {0.0, 1.0}, 1.0), Key(4.0, {4.0, 1.0}, 0.0)};
  const ActorMetrics m = Evaluate(world, MakeRun({a})).actors[0];
  EXPECT_TRUE(m.contacts.empty());
}

TEST(Contacts, UnknownWalkAroundObstacleIsIgnored) {
  const world::World world = MakeWorld({CylinderObstacle("post", {2.0, 0.18}, 0.08, 3.5)});
  record::ActorRecord a = PastLampPost();  // its decision names no obstacle
  const ActorMetrics m = Evaluate(world, MakeRun({a})).actors[0];
  EXPECT_EQ(m.walk_arounds, 1);
  EXPECT_EQ(m.walk_around_min_side_clearance_m, 0.0);
}

}  // namespace
}  // namespace tauwalk::eval
