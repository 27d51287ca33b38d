// Other walkers: avoided by time-to-collision, step by step, with no two bodies overlapping.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

#include "scenarios/scenario_runner.h"
#include "support/external_data.h"
#include "support/obstacles.h"
#include "tauwalk/scene/steersuite_loader.h"

namespace tauwalk::test_support {
namespace {

scene::ActorDesc Actor(const std::string& id, Vec2 start, Vec2 goal, double speed = 1.35) {
  scene::ActorDesc a;
  a.id = id;
  a.start = start;
  a.goal = goal;
  a.speed = speed;
  return a;
}

scene::SceneDesc Open(std::initializer_list<scene::ActorDesc> actors) {
  scene::SceneDesc s;
  s.name = "walkers";
  s.actors = actors;
  return s;
}

// The smallest gap between two bodies (shoulder-width discs) over the run, sampled at 20 Hz. [m]
double LeastGap(const ScenarioRun& r, const std::string& a, const std::string& b) {
  const record::ActorRecord& x = r.record(a);
  const record::ActorRecord& y = r.record(b);
  const double end = std::max(x.time_s, y.time_s);
  double least = std::numeric_limits<double>::infinity();
  for (double t = 0.0; t <= end; t += 0.05) {
    const double d = (record::RootAt(x, t).position - record::RootAt(y, t).position).norm();
    least = std::min(least, d - x.body.half_width() - y.body.half_width());
  }
  return least;
}

// The most any step of `id` departed from the body's normal length, as a fraction of it.
double LargestStepChange(const record::ActorRecord& actor) {
  double largest = 0.0;
  for (std::size_t i = 1; i + 2 < actor.footsteps.size(); ++i) {
    const record::Footstep& s = actor.footsteps[i];
    const double length = (s.to - s.from).norm() / 2.0;  // a swing covers two steps
    largest = std::max(largest, std::abs(length / actor.body.step_length - 1.0));
  }
  return largest;
}

double LargestHeadingOff(const record::ActorRecord& actor, const Vec2& line) {
  double largest = 0.0;
  for (const record::RootKey& k : actor.root) {
    largest = std::max(largest, std::acos(std::clamp(YawToDirection(k.yaw).dot(line), -1.0, 1.0)));
  }
  return RadToDeg(largest);
}

TEST(WalkersTest, HeadOnBothStepAsideAndPass) {
  const ScenarioRun r =
      RunScene(Open({Actor("east", {0, 0}, {20, 0}), Actor("west", {20, 0}, {0, 0})}));
  ExpectCleanWalk(r);
  EXPECT_GT(LeastGap(r, "east", "west"), 0.05);
  // The avoidance is in the feet: the walk turns off the line and comes back.
  EXPECT_GT(LargestHeadingOff(r.record("east"), {1, 0}), 5.0);
  EXPECT_GT(LargestHeadingOff(r.record("west"), {-1, 0}), 5.0);
}

TEST(WalkersTest, CrossingAtRightAnglesNoOneTouches) {
  const ScenarioRun r =
      RunScene(Open({Actor("east", {0, 0}, {16, 0}), Actor("north", {8, 8}, {8, -8})}));
  ExpectCleanWalk(r);
  EXPECT_GT(LeastGap(r, "east", "north"), 0.05);
}

TEST(WalkersTest, OvertakingASlowerWalker) {
  const ScenarioRun r =
      RunScene(Open({Actor("slow", {3, 0}, {22, 0}, 0.8), Actor("fast", {0, 0}, {30, 0}, 1.5)}));
  ExpectCleanWalk(r);
  EXPECT_GT(LeastGap(r, "slow", "fast"), 0.05);
  // The fast one has passed the slow one well before the slow one arrives.
  const double t = r.record("slow").time_s;
  EXPECT_GT(record::RootAt(r.record("fast"), t).position.x(), 25.0);
}

TEST(WalkersTest, AloneTheWalkIsUnchangedByOthersFarAway) {
  const ScenarioRun alone = RunScene(Open({Actor("a", {0, 0}, {20, 0})}));
  const ScenarioRun with =
      RunScene(Open({Actor("a", {0, 0}, {20, 0}), Actor("b", {0, 40}, {20, 40})}));
  const record::ActorRecord& x = alone.record("a");
  const record::ActorRecord& y = with.record("a");
  ASSERT_EQ(x.footsteps.size(), y.footsteps.size());
  for (std::size_t i = 0; i < x.footsteps.size(); ++i)
    EXPECT_EQ(x.footsteps[i].to, y.footsteps[i].to);
  EXPECT_LT(LargestStepChange(x), 0.35);
}

// Stopping for someone and setting off again keeps the feet in order: they alternate, and a foot
// lifts only after it has landed. SteerSuite's double-squeeze makes walkers stop for each other
// (SocialConfig::reaction_s).
TEST(WalkersTest, StoppingAndSettingOffKeepsTheFeetInOrder) {
  const std::string file = test_support::SteerSuiteCase("double-squeeze.xml").string();
  if (!std::filesystem::exists(file)) GTEST_SKIP() << test_support::NoSteerSuiteCases();
  const ScenarioRun r = RunScene(scene::LoadSteerSuiteFile(file).value());
  int waits = 0;
  for (const record::ActorRecord& a : r.run.actors) {
    SCOPED_TRACE(a.name);
    for (std::size_t i = 1; i < a.footsteps.size(); ++i) {
      EXPECT_NE(a.footsteps[i].foot, a.footsteps[i - 1].foot) << "step " << i;
      EXPECT_GE(a.footsteps[i].land_s, a.footsteps[i - 1].land_s) << "step " << i;
      if (i >= 2) {
        EXPECT_GE(a.footsteps[i].lift_s, a.footsteps[i - 2].land_s) << "step " << i;
      }
    }
    // A stop: the pelvis at rest between two walking stretches.
    for (std::size_t k = 1; k + 1 < a.root.size(); ++k) {
      if (a.root[k].speed == 0.0 && a.root[k + 1].speed > 0.0) ++waits;
    }
  }
  EXPECT_GT(waits, 0);
}

// Set down facing away from its goal in a corridor narrower than the circle a walk turns on, the
// walker turns on the spot before it sets off, instead of walking a loop into the wall.
TEST(WalkersTest, FacingAwayInACorridorTurnsOnTheSpot) {
  scene::ActorDesc a = Actor("back", {0, 0}, {-10, 0});
  a.facing = Vec2(1, 0);
  scene::SceneDesc s = Open({a});
  s.obstacles = {test_support::BoxObstacle("north", {0, 1.3}, {30, 1}, 2),
                 test_support::BoxObstacle("south", {0, -1.3}, {30, 1}, 2)};
  const ScenarioRun r = RunScene(s);
  ExpectCleanWalk(r);
  // Until it faces within a right angle of the goal, the pelvis stays where it stood.
  const record::ActorRecord& back = r.record("back");
  for (const record::RootKey& k : back.root) {
    if (YawToDirection(k.yaw).dot(Vec2(-1, 0)) > 0.0) break;
    EXPECT_LT(k.position.norm(), 0.05) << "at " << k.t << " s";
  }
}

// Eight walkers in a group pass one by one through a door 1.2 m wide (a wall across the way) to
// places spread out beyond it: no one walks into anyone or the wall, and no one is left behind.
TEST(WalkersTest, AGroupThroughADoorTakesItInTurn) {
  scene::SceneDesc s = Open({});
  for (int i = 0; i < 8; ++i) {
    const double row = static_cast<double>(i / 4);
    const double file = static_cast<double>(i % 4) - 1.5;
    s.actors.push_back(Actor("w" + std::to_string(i), {-6.0 - 1.2 * row, 1.2 * file},
                             {8.0 + 1.2 * row, 1.5 * file}));
  }
  // The wall is thin, so it is marked for the route to plan around (the door is its way).
  s.obstacles = {test_support::BoxObstacle("wall_north", {0, 5.6}, {0.3, 10}, 2, 0.0, true),
                 test_support::BoxObstacle("wall_south", {0, -5.6}, {0.3, 10}, 2, 0.0, true)};
  const ScenarioRun r = RunScene(s);
  ExpectCleanWalk(r);
  for (int i = 0; i < 8; ++i) {
    for (int j = i + 1; j < 8; ++j) {
      // Shoulders may brush in the doorway (the bodies, shallower than their shoulder discs, do
      // not meet); no one walks into anyone.
      EXPECT_GT(LeastGap(r, "w" + std::to_string(i), "w" + std::to_string(j)), -0.05)
          << i << " and " << j;
    }
  }
}

TEST(WalkersTest, ActorOrderDoesNotChangeTheMeeting) {
  const ScenarioRun a =
      RunScene(Open({Actor("east", {0, 0}, {20, 0.3}), Actor("west", {20, 0}, {0, 0})}));
  const ScenarioRun b =
      RunScene(Open({Actor("west", {20, 0}, {0, 0}), Actor("east", {0, 0}, {20, 0.3})}));
  for (const char* id : {"east", "west"}) {
    const record::ActorRecord& x = a.record(id);
    const record::ActorRecord& y = b.record(id);
    ASSERT_EQ(x.footsteps.size(), y.footsteps.size()) << id;
    for (std::size_t i = 0; i < x.footsteps.size(); ++i) {
      EXPECT_EQ(x.footsteps[i].to, y.footsteps[i].to) << id << " step " << i;
    }
  }
}

// Thirty on a ring crossing to the far side: each weighs only its nearest twenty, chosen by where
// they are, so the walk is the same whatever the order the actors come in.
TEST(WalkersTest, ACrowdWalksTheSameInAnyActorOrder) {
  std::vector<scene::ActorDesc> ring;
  for (int i = 0; i < 30; ++i) {
    const double a = 2.0 * kPi * i / 30.0;
    const Vec2 at(12.0 * std::cos(a), 12.0 * std::sin(a));
    ring.push_back(Actor("r" + std::to_string(i), at, -at));
  }
  scene::SceneDesc forward = Open({});
  forward.actors = ring;
  scene::SceneDesc backward = Open({});
  backward.actors.assign(ring.rbegin(), ring.rend());
  const ScenarioRun a = RunScene(forward);
  const ScenarioRun b = RunScene(backward);
  for (const scene::ActorDesc& actor : ring) {
    const record::ActorRecord& x = a.record(actor.id);
    const record::ActorRecord& y = b.record(actor.id);
    ASSERT_EQ(x.footsteps.size(), y.footsteps.size()) << actor.id;
    for (std::size_t i = 0; i < x.footsteps.size(); ++i) {
      EXPECT_EQ(x.footsteps[i].to, y.footsteps[i].to) << actor.id << " step " << i;
    }
  }
}

}  // namespace
}  // namespace tauwalk::test_support
