#include "tauwalk/scene/experiment_scenes.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "scene/name_numbers.h"
#include "scene/steersuite_placement.h"
#include "tauwalk/core/number_text.h"

namespace tauwalk::scene {
namespace {

constexpr double kT = kExperimentWallThickness;
constexpr double kHalfT = 0.5 * kExperimentWallThickness;
constexpr double kGoalRadius = 1.0;  // Generous, as people leaving a test area do not aim. [m]
constexpr double kFrontGap = 0.3;    // Between a wall and the nearest start. [m]
// Densities above this at the start would be a crush, not a queue (Weidmann's 5.4 is standstill).
constexpr double kMostStartDensity = 3.0;  // [1/m²]
constexpr double kMinDoor = 0.4, kMaxDoor = 4.0;        // [m]
constexpr double kMinDensity = 0.1, kMaxDensity = 6.0;  // [1/m²]

// A wall along x from x0 to x1, centred on z (or along z from z0 to z1, centred on x).
ObstacleDesc WallAlongX(std::string id, double x0, double x1, double z) {
  ObstacleDesc wall;
  wall.id = std::move(id);
  wall.shape = Shape::kBox;
  wall.center = {0.5 * (x0 + x1), z};
  wall.size = {x1 - x0, kT};
  wall.height = kExperimentWallHeight;
  wall.planned = true;
  return wall;
}
ObstacleDesc WallAlongZ(std::string id, double z0, double z1, double x) {
  ObstacleDesc wall = WallAlongX(std::move(id), 0.0, 1.0, 0.0);
  wall.center = {x, 0.5 * (z0 + z1)};
  wall.size = {kT, z1 - z0};
  return wall;
}

// Draws of the people's speeds and statures. A normal variate as the sum of twelve uniform ones
// less six (Irwin-Hall: mean 0, SD 1, within ±6), made with + and − only so that every machine draws
// the same; rounded to the centimetre (per second), as a scene file would write them.
class People {
 public:
  explicit People(const CrowdPeopleSpec& spec) : spec_(spec), rng_(spec.seed) {}

  ActorDesc Next(Vec2 start, Vec2 goal) {
    ActorDesc actor;
    actor.id = std::string("p").append(std::to_string(count_++));
    actor.start = start;
    actor.goal = goal;
    actor.speed = Draw(spec_.speed_mean, spec_.speed_sd, spec_.speed_min, spec_.speed_max);
    actor.height = Draw(spec_.height_mean, spec_.height_sd, spec_.height_min, spec_.height_max);
    actor.goal_radius = kGoalRadius;
    actor.leaves_at_goal = true;
    return actor;
  }

 private:
  double Draw(double mean, double sd, double lo, double hi) {
    double sum = -6.0;
    for (int k = 0; k < 12; ++k) sum += rng_.Uniform01();
    return std::round(std::clamp(mean + sd * sum, lo, hi) * 100.0) / 100.0;
  }

  CrowdPeopleSpec spec_;
  steersuite::SplitMix64 rng_;
  int count_ = 0;
};

// `count` starts on a staggered grid over x in [x0, x1], z in [z0, z1]: columns across z half a
// spacing from the sides, rows along x filled from x1 (the front) back, every other column shifted
// a quarter of a row, so that neighbours in adjacent columns are not side by side. The spacing
// fills the rectangle at count / area.
std::vector<Vec2> StaggeredGrid(double x0, double x1, double z0, double z1, int count) {
  std::vector<Vec2> points;
  if (count <= 0) return points;
  const double density = count / ((x1 - x0) * (z1 - z0));
  const int columns = std::max(1, static_cast<int>(std::lround((z1 - z0) * std::sqrt(density))));
  const int rows = (count + columns - 1) / columns;
  const double dz = (z1 - z0) / columns, dx = (x1 - x0) / rows;
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < columns && static_cast<int>(points.size()) < count; ++j) {
      const double shift = (j % 2 == 0) ? -0.25 : 0.25;
      points.emplace_back(x1 - dx * (i + 0.5 + shift), z0 + dz * (j + 0.5));
    }
  }
  return points;
}

MeasurementLine Line(std::string id, Vec2 from, Vec2 to) { return {std::move(id), from, to}; }
MeasurementArea Area(std::string id, Vec2 center, Vec2 size) {
  return {std::move(id), center, size};
}

// A crowd of `starts`, each walking to `goal_of(start)`.
template <typename GoalOf>
void AddPeople(const std::vector<Vec2>& starts, GoalOf goal_of, People& people, SceneDesc* scene) {
  for (const Vec2& start : starts) scene->actors.push_back(people.Next(start, goal_of(start)));
}

// Goals across an exit: each keeps its start's z, within ±half.
auto KeepLane(double x, double half) {
  return [x, half](const Vec2& start) -> Vec2 {
    return Vec2(x, std::clamp(start.y(), -half, half));
  };
}

// A straight corridor along +x from 0 to `length` between z = 0 and `width` (the RiMEA tests) or
// centred on z = 0 (`centred`), open at both ends.
void AddCorridorWalls(double length, double width, bool centred, SceneDesc* scene) {
  const double z0 = centred ? -0.5 * width : 0.0;
  scene->obstacles.push_back(WallAlongX("wall_south", 0.0, length, z0 - kHalfT));
  scene->obstacles.push_back(WallAlongX("wall_north", 0.0, length, z0 + width + kHalfT));
}

// A corridor along +x from 0 to `leg1`, `width` wide (z from 0), closed at 0 and turning left at
// its end into a second leg along +z, `leg2` long past the corner square. Returns where leg 2 ends
// (its z).
double AddCornerWalls(double leg1, double leg2, double width, SceneDesc* scene) {
  const double end_z = width + leg2;
  // Closed behind the people: open, the way out of the start and round the outside of the inner
  // walls was the shorter way to the goals, and the route planner took it.
  scene->obstacles.push_back(WallAlongZ("wall_start", -kT, width + kT, -kHalfT));
  scene->obstacles.push_back(WallAlongX("wall_outer_south", 0.0, leg1 + width + kT, -kHalfT));
  scene->obstacles.push_back(WallAlongZ("wall_outer_east", -kT, end_z, leg1 + width + kHalfT));
  scene->obstacles.push_back(WallAlongX("wall_inner_north", 0.0, leg1, width + kHalfT));
  scene->obstacles.push_back(WallAlongZ("wall_inner_west", width, end_z, leg1 - kHalfT));
  return end_z;
}

// Goals past leg 2's end, spread across it by start order.
void AddCornerPeople(const std::vector<Vec2>& starts, double leg1, double width, double end_z,
                     People& people, SceneDesc* scene) {
  const int n = static_cast<int>(starts.size());
  for (int i = 0; i < n; ++i) {
    const double across = width * (0.25 + 0.5 * static_cast<double>(i % 8) / 7.0);
    scene->actors.push_back(people.Next(starts[i], Vec2(leg1 + across, end_z + 1.5)));
  }
  // Counted going +z: the line runs -x.
  scene->measurements.lines.push_back(
      Line("end", Vec2(leg1 + width, end_z), Vec2(leg1, end_z)));
}

SceneDesc Rimea1() {
  SceneDesc scene;
  scene.name = "rimea-1";
  constexpr double kLength = 40.0, kWidth = 2.0;
  AddCorridorWalls(kLength, kWidth, true, &scene);
  ActorDesc walker;
  walker.id = "walker";
  walker.start = {0.0, 0.0};
  walker.goal = {kLength + 1.0, 0.0};
  walker.speed = 1.33;  // RiMEA's, not drawn.
  walker.height = 1.75;
  walker.goal_radius = kGoalRadius;
  walker.leaves_at_goal = true;
  scene.actors.push_back(walker);
  scene.measurements.lines.push_back(
      Line("end", Vec2(kLength, -0.5 * kWidth), Vec2(kLength, 0.5 * kWidth)));
  return scene;
}

SceneDesc Rimea6(const RimeaSpec& spec) {
  SceneDesc scene;
  scene.name = "rimea-6";
  constexpr double kLeg = 12.0, kWidth = 2.0, kStartLength = 6.0;
  const double end_z = AddCornerWalls(kLeg - kWidth, kLeg, kWidth, &scene);
  People people(spec.crowd);
  const int n = spec.people > 0 ? spec.people : 20;
  AddCornerPeople(StaggeredGrid(kFrontGap, kStartLength, 0.0, kWidth, n), kLeg - kWidth, kWidth,
                  end_z, people, &scene);
  return scene;
}

SceneDesc Rimea9(const RimeaSpec& spec) {
  const bool two = spec.variant == RimeaVariant::kTwoExits;
  SceneDesc scene;
  scene.name = two ? "rimea-9-two-exits" : "rimea-9";
  constexpr double kHalfX = 15.0, kHalfZ = 10.0, kDoor = 1.0;
  constexpr double kDoorX = kHalfX - 0.5 - 0.5 * kDoor;  // Door centres, 0.5 m from the corners.
  const double wall_x = kHalfX + kT;
  scene.obstacles.push_back(WallAlongZ("wall_west", -kHalfZ - kT, kHalfZ + kT, -kHalfX - kHalfT));
  scene.obstacles.push_back(WallAlongZ("wall_east", -kHalfZ - kT, kHalfZ + kT, kHalfX + kHalfT));
  struct Exit {
    Vec2 door;  // Centre, on the wall's centre line.
    double out;  // +1 north, -1 south.
  };
  std::vector<Exit> exits;
  for (const double side : {1.0, -1.0}) {
    const double z = side * (kHalfZ + kHalfT);
    const std::string name = side > 0 ? "wall_north" : "wall_south";
    if (two && side < 0) {
      scene.obstacles.push_back(WallAlongX(name, -wall_x, wall_x, z));
      continue;
    }
    const double half = 0.5 * kDoor;
    scene.obstacles.push_back(WallAlongX(name + "_west", -wall_x, -kDoorX - half, z));
    scene.obstacles.push_back(WallAlongX(name + "_middle", -kDoorX + half, kDoorX - half, z));
    scene.obstacles.push_back(WallAlongX(name + "_east", kDoorX + half, wall_x, z));
    exits.push_back({Vec2(-kDoorX, z), side});
    exits.push_back({Vec2(kDoorX, z), side});
  }
  for (std::size_t k = 0; k < exits.size(); ++k) {
    const Exit& e = exits[k];
    // Counted going out: the line runs -x on the north wall, +x on the south one.
    const Vec2 along(-0.5 * kDoor * e.out, 0.0);
    scene.measurements.lines.push_back(
        Line("exit_" + std::to_string(k), e.door - along, e.door + along));
  }
  People people(spec.crowd);
  const int n = spec.people > 0 ? spec.people : 1000;
  const double m = kFrontGap;
  const auto nearest_exit = [&exits](const Vec2& start) -> Vec2 {
    std::size_t best = 0;
    for (std::size_t k = 1; k < exits.size(); ++k) {
      if ((exits[k].door - start).squaredNorm() < (exits[best].door - start).squaredNorm()) best = k;
    }
    return exits[best].door + Vec2(0.0, 3.0 * exits[best].out);
  };
  AddPeople(StaggeredGrid(-kHalfX + m, kHalfX - m, -kHalfZ + m, kHalfZ - m, n), nearest_exit, people,
            &scene);
  return scene;
}

// A wall across x = `x` from z = -half to half, with a door of `door` centred in it.
void AddDoorWall(const std::string& id, double x, double half, double door, SceneDesc* scene) {
  scene->obstacles.push_back(WallAlongZ(id + "_south", -half - kT, -0.5 * door, x));
  scene->obstacles.push_back(WallAlongZ(id + "_north", 0.5 * door, half + kT, x));
}

SceneDesc Rimea12(const RimeaSpec& spec) {
  SceneDesc scene;
  scene.name = "rimea-12";
  constexpr double kRoom = 10.0, kHalf = 5.0, kDoor = 1.0;
  // Room 1 from x = -10.15 to -0.15, door wall 1 at x = 0, room 2 to 10.15, door wall 2 at 10.3.
  const double wall2 = kRoom + kT;
  scene.obstacles.push_back(WallAlongZ("wall_back", -kHalf - kT, kHalf + kT, -kRoom - kT));
  AddDoorWall("wall_1", 0.0, kHalf, kDoor, &scene);
  AddDoorWall("wall_2", wall2, kHalf, kDoor, &scene);
  scene.obstacles.push_back(WallAlongX("wall_south", -kRoom - 1.5 * kT, wall2 + kHalfT, -kHalf - kHalfT));
  scene.obstacles.push_back(WallAlongX("wall_north", -kRoom - 1.5 * kT, wall2 + kHalfT, kHalf + kHalfT));
  People people(spec.crowd);
  const int n = spec.people > 0 ? spec.people : 150;
  AddPeople(StaggeredGrid(-kRoom - kHalfT + kFrontGap, -kHalfT - kFrontGap, -kHalf, kHalf, n),
            KeepLane(wall2 + 5.0, 2.0), people, &scene);
  const double half = 0.5 * kDoor;
  scene.measurements.lines = {Line("door_1", Vec2(0.0, -half), Vec2(0.0, half)),
                              Line("door_2", Vec2(wall2, -half), Vec2(wall2, half))};
  scene.measurements.areas = {Area("front_1", Vec2(-kHalfT - 0.5, 0.0), Vec2(1.0, kDoor)),
                              Area("front_2", Vec2(wall2 - kHalfT - 0.5, 0.0), Vec2(1.0, kDoor))};
  return scene;
}

SceneDesc Rimea15(const RimeaSpec& spec) {
  SceneDesc scene;
  constexpr double kLeg1 = 50.0, kLeg2 = 10.0, kWidth = 5.0, kStartLength = 40.0;
  People people(spec.crowd);
  const int n = spec.people > 0 ? spec.people : 500;
  const std::vector<Vec2> starts = StaggeredGrid(kFrontGap, kStartLength, 0.0, kWidth, n);
  if (spec.variant == RimeaVariant::kDefault) {
    scene.name = "rimea-15";
    const double end_z = AddCornerWalls(kLeg1, kLeg2, kWidth, &scene);
    AddCornerPeople(starts, kLeg1, kWidth, end_z, people, &scene);
    return scene;
  }
  // The route along the inner walls is leg 1 then leg 2; along the outer ones, both legs and the
  // corner square's two sides.
  const bool is_long = spec.variant == RimeaVariant::kLong;
  scene.name = is_long ? "rimea-15-long" : "rimea-15-short";
  const double length = kLeg1 + kLeg2 + (is_long ? 2.0 * kWidth : 0.0);
  AddCorridorWalls(length, kWidth, false, &scene);
  for (const Vec2& start : starts) {
    scene.actors.push_back(
        people.Next(start, Vec2(length + 1.5, std::clamp(start.y(), 1.0, kWidth - 1.0))));
  }
  scene.measurements.lines.push_back(Line("end", Vec2(length, 0.0), Vec2(length, kWidth)));
  return scene;
}

}  // namespace

int BottleneckPeople(double width_m) {
  return std::max(180, static_cast<int>(std::ceil(115.0 * width_m - 1e-9)));
}

SceneDesc BottleneckScene(const BottleneckSpec& spec) {
  constexpr double kWidth = 8.0, kHalf = 4.0, kDepth = 12.0;
  const int n = spec.people > 0 ? spec.people : BottleneckPeople(spec.width_m);
  // The people fill the room from kFrontGap behind the front wall to kFrontGap before the back.
  const double fill = static_cast<double>(n) / (kMostStartDensity * kWidth);
  const double depth = spec.depth_m > 0.0 ? spec.depth_m : std::max(kDepth, fill + 2.0 * kFrontGap);
  SceneDesc scene;
  scene.name = "bottleneck-" + FormatNumber(spec.width_m);
  // Interior: x from -depth - 0.15 to -0.15, z from -4 to 4; the front wall centred on x = 0.
  const double back = -depth - kHalfT;
  scene.obstacles.push_back(WallAlongZ("wall_back", -kHalf - kT, kHalf + kT, back - kHalfT));
  scene.obstacles.push_back(WallAlongX("wall_south", back - kT, kHalfT, -kHalf - kHalfT));
  scene.obstacles.push_back(WallAlongX("wall_north", back - kT, kHalfT, kHalf + kHalfT));
  AddDoorWall("wall_front", 0.0, kHalf, spec.width_m, &scene);
  People people(spec.crowd);
  AddPeople(StaggeredGrid(back + kFrontGap, -kHalfT - kFrontGap, -kHalf, kHalf, n),
            KeepLane(8.0, 3.0), people, &scene);
  const double half = 0.5 * spec.width_m;
  scene.measurements.lines.push_back(Line("door", Vec2(0.0, -half), Vec2(0.0, half)));
  scene.measurements.areas.push_back(
      Area("front", Vec2(-kHalfT - 0.5, 0.0), Vec2(1.0, spec.width_m)));
  return scene;
}

SceneDesc CorridorScene(const CorridorSpec& spec) {
  SceneDesc scene;
  scene.name = std::string(spec.two_way ? "corridor-2way-" : "corridor-1way-") +
               FormatNumber(spec.density);
  const double w = spec.width_m, half = 0.5 * spec.width_m, length = spec.length_m;
  AddCorridorWalls(length, w, true, &scene);
  const int n = static_cast<int>(std::lround(spec.density * w * spec.fill_m));
  const std::vector<Vec2> starts = StaggeredGrid(0.0, spec.fill_m, -half, half, n);
  People people(spec.crowd);
  AddPeople(starts, KeepLane(length + 1.0, half - 0.5), people, &scene);
  if (spec.two_way) {
    // The same block mirrored at the far end, walking -x.
    std::vector<Vec2> mirrored;
    for (const Vec2& p : starts) mirrored.emplace_back(length - p.x(), -p.y());
    AddPeople(mirrored, KeepLane(-1.0, half - 0.5), people, &scene);
  }
  const double middle = spec.two_way ? 0.5 * length : 0.5 * spec.fill_m;
  scene.measurements.areas.push_back(Area("middle", Vec2(middle, 0.0), Vec2(2.0, 2.0)));
  scene.measurements.lines.push_back(Line("end", Vec2(length, -half), Vec2(length, half)));
  if (spec.two_way) {
    scene.measurements.lines.push_back(Line("start", Vec2(0.0, half), Vec2(0.0, -half)));
  }
  return scene;
}

std::optional<SceneDesc> RimeaScene(const RimeaSpec& spec) {
  const RimeaVariant v = spec.variant;
  switch (spec.test) {
    case 1:
      if (v == RimeaVariant::kDefault) return Rimea1();
      break;
    case 6:
      if (v == RimeaVariant::kDefault) return Rimea6(spec);
      break;
    case 9:
      if (v == RimeaVariant::kDefault || v == RimeaVariant::kTwoExits) return Rimea9(spec);
      break;
    case 12:
      if (v == RimeaVariant::kDefault) return Rimea12(spec);
      break;
    case 15:
      if (v != RimeaVariant::kTwoExits) return Rimea15(spec);
      break;
    default:
      break;
  }
  return std::nullopt;
}

std::optional<SceneDesc> ExperimentScene(std::string_view name) {
  double number = 0.0;
  if (name.starts_with("bottleneck-")) {
    if (!ParsePlainDecimal(name.substr(11), kMinDoor, kMaxDoor, &number)) return std::nullopt;
    BottleneckSpec spec;
    spec.width_m = number;
    return BottleneckScene(spec);
  }
  for (const bool two_way : {false, true}) {
    const std::string_view prefix = two_way ? "corridor-2way-" : "corridor-1way-";
    if (!name.starts_with(prefix)) continue;
    if (!ParsePlainDecimal(name.substr(prefix.size()), kMinDensity, kMaxDensity, &number)) {
      return std::nullopt;
    }
    CorridorSpec spec;
    spec.density = number;
    spec.two_way = two_way;
    // Two blocks of 15 m leave 10 m between them, where they meet.
    if (two_way) spec.fill_m = 15.0;
    return CorridorScene(spec);
  }
  struct Named {
    std::string_view name;
    int test;
    RimeaVariant variant;
  };
  constexpr Named kRimea[] = {
      {"rimea-1", 1, RimeaVariant::kDefault},    {"rimea-6", 6, RimeaVariant::kDefault},
      {"rimea-9", 9, RimeaVariant::kDefault},    {"rimea-9-two-exits", 9, RimeaVariant::kTwoExits},
      {"rimea-12", 12, RimeaVariant::kDefault},  {"rimea-15", 15, RimeaVariant::kDefault},
      {"rimea-15-short", 15, RimeaVariant::kShort}, {"rimea-15-long", 15, RimeaVariant::kLong}};
  for (const Named& r : kRimea) {
    if (name != r.name) continue;
    RimeaSpec spec;
    spec.test = r.test;
    spec.variant = r.variant;
    return RimeaScene(spec);
  }
  return std::nullopt;
}

std::vector<std::string> StandardExperimentNames() {
  std::vector<std::string> names;
  for (const char* b : {"0.8", "1", "1.2", "1.4", "1.6", "2", "2.5"}) {
    names.push_back(std::string("bottleneck-") + b);
  }
  for (const char* d : {"0.5", "1", "2", "3", "4"}) names.push_back(std::string("corridor-1way-") + d);
  for (const char* d : {"0.5", "1", "2"}) names.push_back(std::string("corridor-2way-") + d);
  for (const char* r : {"rimea-1", "rimea-6", "rimea-9", "rimea-9-two-exits", "rimea-12",
                        "rimea-15", "rimea-15-short", "rimea-15-long"}) {
    names.push_back(r);
  }
  return names;
}

}  // namespace tauwalk::scene
