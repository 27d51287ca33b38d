// The crowd measured as the experiments measure people (eval/crowd_measures.h), and the trajectory
// samples it reads (eval/trajectories.h), on hand-made records whose figures follow on paper.
#include "tauwalk/eval/crowd_measures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "eval/eval_test_util.h"
#include "tauwalk/eval/crowd_reference.h"
#include "tauwalk/eval/trajectories.h"

namespace tauwalk::eval {
namespace {

using test_support::Key;
using test_support::MakeActor;
using test_support::MakeRun;

constexpr double kTight = 1e-9;

// Walks straight from `from` to `to` at 1 m/s along +x or -x, starting at `t0`, then stops.
record::ActorRecord Walker(const std::string& name, double t0, Vec2 from, Vec2 to) {
  record::ActorRecord a = MakeActor(name, from, from);
  const double length = (to - from).norm();
  const double yaw = to.x() >= from.x() ? 0.0 : kPi;
  a.root = {Key(t0, from, 1.0, yaw), Key(t0 + length, to, 0.0, yaw)};
  a.time_s = t0 + length;
  return a;
}

TEST(TrajectorySamples, EachActorFromItsFirstRootKeyToItsEnd) {
  const record::RunRecord run =
      MakeRun({Walker("late", 1.0, {0, 0}, {2, 0}), Walker("early", 0.0, {0, 5}, {1, 5})});
  std::vector<TrajectorySample> late, early;
  ForEachTrajectorySample(
      run, 10.0, [&](const TrajectorySample& s) { (s.actor == 0 ? late : early).push_back(s); });
  ASSERT_EQ(late.size(), 21u);  // t = 1.0 .. 3.0
  EXPECT_NEAR(late.front().t_s, 1.0, kTight);
  EXPECT_NEAR(late.back().t_s, 3.0, kTight);
  EXPECT_NEAR(late[10].position.x(), 1.0, kTight);
  EXPECT_NEAR(late[10].velocity.x(), 1.0, kTight);
  EXPECT_NEAR(late[10].velocity.y(), 0.0, kTight);
  EXPECT_EQ(late.back().velocity, Vec2::Zero());  // Stopped at its end.
  ASSERT_EQ(early.size(), 11u);                   // t = 0.0 .. 1.0, then gone.
  EXPECT_NEAR(early.back().t_s, 1.0, kTight);
}

TEST(Flow, BetweenCrossingsAndInAWindow) {
  const std::vector<double> times = {1.0, 1.5, 2.0, 3.0, 5.0};
  EXPECT_NEAR(FlowBetween(times, 0, 4), 4.0 / 4.0, kTight);
  EXPECT_NEAR(FlowBetween(times, 0, 2), 2.0 / 1.0, kTight);
  EXPECT_TRUE(std::isnan(FlowBetween(times, 2, 2)));
  EXPECT_NEAR(FlowInWindow(times, 1.0, 3.0), 3.0 / 2.0, kTight);  // 3.0 is not in [1, 3)
  EXPECT_TRUE(std::isnan(FlowInWindow(times, 2.0, 2.0)));
}

scene::Measurements DoorLine() {
  scene::Measurements m;
  m.lines.push_back({"door", Vec2(0, -1), Vec2(0, 1)});  // Counts people going +x.
  return m;
}

TEST(LineFlow, CountsEachPersonOnceInTheLinesDirection) {
  std::vector<record::ActorRecord> actors;
  for (int k = 0; k < 5; ++k) {
    actors.push_back(Walker("p" + std::to_string(k), k, {-1, 0.1 * k}, {1, 0.1 * k}));
  }
  actors.push_back(Walker("back", 0.0, {1, 0}, {-1, 0}));    // The other way.
  actors.push_back(Walker("beside", 0.0, {-1, 3}, {1, 3}));  // Past the line's end.
  const CrowdMeasures m = MeasureCrowd(MakeRun(std::move(actors)), DoorLine());
  ASSERT_EQ(m.lines.size(), 1u);
  const LineFlow& door = m.lines[0];
  EXPECT_EQ(door.crossings, 5);
  EXPECT_EQ(door.crossings_back, 1);
  ASSERT_EQ(door.times_s.size(), 5u);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(door.times_s[k], k + 1.0, 1e-6);
  // One person a second; the middle 80 % of 5 crossings cuts none.
  EXPECT_NEAR(door.flow_per_s, 1.0, 1e-6);
  EXPECT_NEAR(door.steady_flow_per_s, 1.0, 1e-6);
  EXPECT_NEAR(door.steady_specific_flow, 0.5, 1e-6);  // Over a 2 m line.
  EXPECT_NEAR(door.length_m, 2.0, kTight);
}

TEST(LineFlow, SteadyStateDropsTheFirstAndLastTenthOfTheCrossings) {
  // Ten people: two slow ones first and last, eight one every 0.5 s between.
  std::vector<record::ActorRecord> actors;
  const double starts[] = {0.0, 5.0, 5.5, 6.0, 6.5, 7.0, 7.5, 8.0, 8.5, 20.0};
  for (int k = 0; k < 10; ++k) {
    actors.push_back(Walker("p" + std::to_string(k), starts[k], {-1, 0}, {1, 0}));
  }
  const LineFlow door = MeasureCrowd(MakeRun(std::move(actors)), DoorLine()).lines[0];
  EXPECT_NEAR(door.flow_per_s, 9.0 / 20.0, 1e-6);
  EXPECT_NEAR(door.steady_flow_per_s, 2.0, 1e-6);  // 7 intervals of 0.5 s.
  EXPECT_NEAR(door.steady_from_s, 6.0, 1e-6);
  EXPECT_NEAR(door.steady_to_s, 9.5, 1e-6);
}

scene::MeasurementArea Square(double side) { return {"a", Vec2(0, 0), Vec2(side, side)}; }

TEST(AreaFigures, ClassicCountsThoseInside) {
  const std::vector<Vec2> at = {{0.5, 0.5}, {-0.5, 0.5}, {0.5, -0.5}, {-0.5, -0.5}, {3, 0}};
  const std::vector<Vec2> v = {{1, 0}, {0, 1}, {-1, 0}, {0.6, 0.8}, {5, 0}};
  const AreaFigures f = ClassicFigures(Square(2.0), at, v);
  EXPECT_NEAR(f.density_per_m2, 1.0, kTight);
  EXPECT_NEAR(f.speed_mps, 1.0, kTight);
  EXPECT_NEAR(f.specific_flow, 1.0, kTight);
  EXPECT_TRUE(std::isnan(ClassicFigures(Square(2.0), {}, {}).speed_mps));
}

TEST(AreaFigures, VoronoiOfALatticeIsItsDensityWhereverTheAreaLies) {
  // People 0.5 m apart (4 per m²), well beyond the area, all at 1.2 m/s.
  std::vector<Vec2> at, v;
  for (int i = -10; i <= 10; ++i) {
    for (int j = -10; j <= 10; ++j) {
      at.emplace_back(0.5 * i + 0.13, 0.5 * j + 0.07);
      v.emplace_back(1.2, 0.0);
    }
  }
  const AreaFigures f = VoronoiFigures(Square(2.0), at, v);
  EXPECT_NEAR(f.density_per_m2, 4.0, 1e-9);
  EXPECT_NEAR(f.speed_mps, 1.2, 1e-9);
  EXPECT_NEAR(f.specific_flow, 4.8, 1e-9);
}

TEST(AreaFigures, VoronoiCellOfOnePersonAloneIsTheCutOff) {
  // Alone, the cell is the 12-gon of radius 1 m (area 3 m²), wholly inside the 2 m square: the
  // person counts once over the square's 4 m², as the classic count does.
  const AreaFigures f =
      VoronoiFigures(Square(2.0), std::vector<Vec2>{{0, 0}}, std::vector<Vec2>{{0, 0.5}});
  EXPECT_NEAR(f.density_per_m2, 0.25, 1e-12);
  EXPECT_NEAR(f.speed_mps, 0.5, 1e-12);
  // Half of it in a square whose edge passes through the person.
  const scene::MeasurementArea right{"r", Vec2(1, 0), Vec2(2, 2)};
  EXPECT_NEAR(
      VoronoiFigures(right, std::vector<Vec2>{{0, 0}}, std::vector<Vec2>{{0, 0.5}}).density_per_m2,
      0.5 / 4.0, 1e-12);
}

TEST(AreaMeasure, AveragesOverTheMiddleOfTheTimeItHoldsAnyone) {
  // One person at 1 m/s through a 2 m x 2 m area: inside from t = 1 to 3 s.
  scene::Measurements m;
  m.areas.push_back(Square(2.0));
  const CrowdMeasures crowd = MeasureCrowd(MakeRun({Walker("p", 0.0, {-2, 0}, {2, 0})}), m);
  ASSERT_EQ(crowd.areas.size(), 1u);
  const AreaMeasure& a = crowd.areas[0];
  EXPECT_NEAR(a.area_m2, 4.0, kTight);
  EXPECT_NEAR(a.steady_from_s, 1.2, 1e-9);
  EXPECT_NEAR(a.steady_to_s, 2.8, 1e-9);
  EXPECT_EQ(a.frames, 17);
  EXPECT_NEAR(a.classic.density_per_m2, 0.25, 1e-9);
  EXPECT_NEAR(a.classic.speed_mps, 1.0, 1e-9);
  EXPECT_NEAR(a.voronoi.speed_mps, 1.0, 1e-9);
  // Nobody there: no steady frames.
  scene::Measurements away;
  away.areas.push_back({"far", Vec2(50, 50), Vec2(1, 1)});
  const AreaMeasure none =
      MeasureCrowd(MakeRun({Walker("p", 0.0, {-2, 0}, {2, 0})}), away).areas[0];
  EXPECT_TRUE(std::isnan(none.steady_from_s));
  EXPECT_EQ(none.frames, 0);
}

TEST(LaneOrder, CleanLanesGiveOneAndAMixedBandLess) {
  // A 2 m x 2 m area in four 0.5 m bands across z.
  const scene::MeasurementArea area = Square(2.0);
  // Two lanes, each one way: +x in the two bands below z = 0, -x in the two above.
  const std::vector<Vec2> lanes = {{-0.5, -0.8}, {0.5, -0.8}, {0.0, -0.3}, {-0.6, 0.2}, {0.6, 0.7}};
  const std::vector<char> ways = {1, 1, 1, 0, 0};
  const LaneOrderFigures clean = LaneOrder(area, lanes, ways, 0.5);
  EXPECT_NEAR(clean.order, 1.0, kTight);
  // Random ways in bands of 2, 1, 1 and 1 people: (1/2 + 1 + 1 + 1) / 4.
  EXPECT_NEAR(clean.mixed, 3.5 / 4.0, kTight);
  // One band holding one each way: its square is 0; the others still 1.
  const std::vector<char> one_mixed = {1, 0, 1, 0, 0};
  EXPECT_NEAR(LaneOrder(area, lanes, one_mixed, 0.5).order, 3.0 / 4.0, kTight);
  // Those outside the area do not count; nobody inside gives NaN.
  const std::vector<Vec2> outside = {{5.0, 0.0}, {0.0, -3.0}};
  EXPECT_TRUE(std::isnan(LaneOrder(area, outside, std::vector<char>{1, 0}, 0.5).order));
  EXPECT_TRUE(std::isnan(LaneOrder(area, outside, std::vector<char>{1, 0}, 0.5).mixed));
}

TEST(AreaMeasure, LaneOrderGoesByWhereEachIsGoing) {
  // Two walking the same band the opposite ways, and one alone in a band of its own: the shared
  // band is as mixed as can be (0), the other clean (1), whichever way each happens to move.
  const auto heading = [](const std::string& name, double t0, Vec2 from, Vec2 to) {
    record::ActorRecord a = Walker(name, t0, from, to);
    a.goal = to;
    return a;
  };
  scene::Measurements m;
  m.areas.push_back(Square(2.0));
  const CrowdMeasures crowd =
      MeasureCrowd(MakeRun({heading("east", 0.0, {-3.0, -0.8}, {3.0, -0.8}),
                            heading("west", 0.0, {3.0, -0.7}, {-3.0, -0.7}),
                            heading("alone", 0.0, {-3.0, 0.6}, {3.0, 0.6})}),
                   m);
  const AreaMeasure& a = crowd.areas[0];
  ASSERT_GT(a.frames, 0);
  // All three are inside over the same span: (0 + 1) / 2 at every frame; at random, (1/2 + 1) / 2.
  EXPECT_NEAR(a.lane_order, 0.5, kTight);
  EXPECT_NEAR(a.lane_order_mixed, 0.75, kTight);
  // Both walking east: one clean band more.
  const CrowdMeasures same = MeasureCrowd(MakeRun({heading("east", 0.0, {-3.0, -0.8}, {3.0, -0.8}),
                                                   heading("east2", 0.0, {-3.5, -0.7}, {2.5, -0.7}),
                                                   heading("alone", 0.0, {-3.0, 0.6}, {3.0, 0.6})}),
                                          m);
  EXPECT_GT(same.areas[0].lane_order, 0.99);
}

TEST(CrowdReference, LabDataAndWeidmann) {
  namespace ref = crowd_reference;
  EXPECT_NEAR(ref::ReferenceBottleneckFlow(1.4), 2.71, kTight);  // Liddle alone.
  // Seyfried 1.90, Liddle 1.83, Kretz 1.865 (mid of 1.71-2.02), Daamen 2.655.
  EXPECT_NEAR(ref::ReferenceBottleneckFlow(1.0), (1.90 + 1.83 + 1.865 + 2.655) / 4.0, 1e-12);
  EXPECT_TRUE(std::isnan(ref::ReferenceBottleneckFlow(3.3)));
  // pedestrian-flow-data.md §2: v(1) = 1.06, v(2) = 0.61, v(3) = 0.33, v(4) = 0.16.
  EXPECT_NEAR(ref::WeidmannSpeed(1.0), 1.06, 0.005);
  EXPECT_NEAR(ref::WeidmannSpeed(2.0), 0.61, 0.005);
  EXPECT_NEAR(ref::WeidmannSpeed(3.0), 0.33, 0.005);
  EXPECT_NEAR(ref::WeidmannSpeed(4.0), 0.16, 0.005);
}

}  // namespace
}  // namespace tauwalk::eval
