// Small versions of the crowd experiments (docs/crowd-validation.md): they fail if the crowd jams.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "tauwalk/eval/trajectories.h"
#include "tauwalk/scene/experiment_scenes.h"
#include "tauwalk/sim/simulation.h"
#include "tauwalk/world/obstacle.h"
#include "tauwalk/world/world.h"

namespace tauwalk::sim {
namespace {

// The deepest two shoulder discs may come into each other pressed in a crush, with a margin for
// the 10 Hz sampling. [m]
constexpr double kPressedOverlapM = 0.3;

struct Outcome {
  int arrived = 0;
  int actors = 0;
  double last_arrival_s = 0.0;
  // The deepest two bodies (shoulder discs) ever came into each other, sampled at 10 Hz. [m]
  double deepest_overlap_m = 0.0;
  // Samples (10 Hz) with a pelvis inside a wall: none, however hard the others press.
  int in_walls = 0;
  // The most any actor's planned route is longer than the straight way from its start to its
  // goal. [m]
  double longest_detour_m = 0.0;
};

Outcome Walk(const scene::SceneDesc& scene, double max_time_s) {
  const world::World world(scene);
  SimConfig config;
  config.max_time_s = max_time_s;
  const record::RunRecord run = Simulate(scene, world, config).value();
  Outcome out;
  out.actors = static_cast<int>(run.actors.size());
  for (const record::ActorRecord& a : run.actors) {
    if (a.route.size() >= 2) {
      double length = 0.0;
      for (std::size_t i = 1; i < a.route.size(); ++i)
        length += (a.route[i] - a.route[i - 1]).norm();
      out.longest_detour_m =
          std::max(out.longest_detour_m, length - (a.route.back() - a.route.front()).norm());
    }
    if (!a.reached_goal) continue;
    ++out.arrived;
    out.last_arrival_s = std::max(out.last_arrival_s, a.time_s);
  }
  // Frame by frame: every pair of the actors walking then.
  std::vector<eval::TrajectorySample> frame;
  double frame_t = -1.0;
  const auto measure = [&] {
    for (std::size_t i = 0; i < frame.size(); ++i) {
      for (std::size_t j = i + 1; j < frame.size(); ++j) {
        const double reach = run.actors[frame[i].actor].body.half_width() +
                             run.actors[frame[j].actor].body.half_width();
        const double d = (frame[i].position - frame[j].position).norm();
        out.deepest_overlap_m = std::max(out.deepest_overlap_m, reach - d);
      }
    }
    frame.clear();
  };
  eval::ForEachTrajectorySample(run, eval::kTrajectoryRateHz, [&](const eval::TrajectorySample& s) {
    if (s.t_s != frame_t) {
      measure();
      frame_t = s.t_s;
    }
    // Those who arrived and left are no longer there.
    const record::ActorRecord& a = run.actors[s.actor];
    if (!(a.reached_goal && s.t_s >= a.time_s)) frame.push_back(s);
    out.in_walls +=
        std::any_of(world.obstacles().begin(), world.obstacles().end(),
                    [&](const world::Obstacle& o) { return world::Contains(o, s.position); });
  });
  measure();
  return out;
}

TEST(CrowdFlow, ANarrowDoorEmptiesTheRoom) {
  scene::BottleneckSpec spec;
  spec.width_m = 1.0;
  spec.people = 40;
  const Outcome out = Walk(scene::BottleneckScene(spec), 120.0);
  EXPECT_EQ(out.arrived, out.actors);
  // 40 through a metre-wide door: people take about 20 s (~2 /s); a jam takes the whole limit.
  EXPECT_LT(out.last_arrival_s, 90.0);
  // Bodies press together in a crush but never pass through one another: shoulder discs overlap by
  // no more than their reach less the bodies' pressed depth (0.46 - 0.8 x 0.28 m, about 0.24 m).
  EXPECT_LT(out.deepest_overlap_m, kPressedOverlapM);
  EXPECT_EQ(out.in_walls, 0);
}

// A block of people at `density` walking down a 4 m corridor `length_m` long, filling its first
// `fill_m` (and, two-way, its last as well, walking back), within 90 s.
Outcome WalkCorridor(double density, bool two_way, double length_m, double fill_m) {
  scene::CorridorSpec spec;
  spec.density = density;
  spec.two_way = two_way;
  spec.length_m = length_m;
  spec.fill_m = fill_m;
  return Walk(scene::CorridorScene(spec), 90.0);
}

TEST(CrowdFlow, ADenseCorridorWalksOn) {
  const Outcome out = WalkCorridor(2.0, false, 20.0, 8.0);
  EXPECT_EQ(out.arrived, out.actors);
  EXPECT_LT(out.deepest_overlap_m, kPressedOverlapM);
  EXPECT_EQ(out.in_walls, 0);
}

TEST(CrowdFlow, TwoStreamsMeetingHeadOnPassEachOther) {
  // Two blocks at 0.5 /m² walking at each other: each walker meets the other stream face to face.
  // Those who stood and waited for one another there waited for ever.
  const Outcome out = WalkCorridor(0.5, true, 24.0, 8.0);
  EXPECT_EQ(out.arrived, out.actors);
  EXPECT_LT(out.deepest_overlap_m, kPressedOverlapM);
  EXPECT_EQ(out.in_walls, 0);
}

TEST(CrowdFlow, EveryoneRoundsTheCornerOfRimeaSix) {
  // Twenty people turning a 2 m corridor's corner (RiMEA test 6): those pressed against the inner
  // wall set off into it, or stood there for good.
  scene::RimeaSpec spec;
  spec.test = 6;
  const Outcome out = Walk(*scene::RimeaScene(spec), 90.0);
  EXPECT_EQ(out.arrived, out.actors);
  EXPECT_EQ(out.in_walls, 0);
}

TEST(CrowdFlow, EveryoneLeavesRimeaNineByTheNearestExit) {
  // A room with a metre-wide exit in each corner (RiMEA test 9, 60 people): the route's clearance
  // from the walls closed two of the exits to the first navigation mesh, and half the room walked
  // out of the others and round the outside.
  scene::RimeaSpec spec;
  spec.test = 9;
  spec.people = 60;
  const Outcome out = Walk(*scene::RimeaScene(spec), 90.0);
  EXPECT_EQ(out.arrived, out.actors);
  // The goals lie 3 m outside the exits: a route through the nearest exit is a few metres longer
  // than the straight way at most (one along the wall to it, then out); the long way round, out of
  // another exit and back outside, is 20 m and more.
  EXPECT_LT(out.longest_detour_m, 5.0);
  EXPECT_EQ(out.in_walls, 0);
}

}  // namespace
}  // namespace tauwalk::sim
