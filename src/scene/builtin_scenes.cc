#include "tauwalk/scene/builtin_scenes.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "scene/name_numbers.h"
#include "scene/steersuite_placement.h"
#include "tauwalk/core/number_text.h"

namespace tauwalk::scene {
namespace {

ObstacleDesc Box(std::string id, Vec2 center, Vec2 size, double height, double yaw_deg = 0.0) {
  ObstacleDesc obstacle;
  obstacle.id = std::move(id);
  obstacle.shape = Shape::kBox;
  obstacle.center = center;
  obstacle.size = size;
  obstacle.height = height;
  obstacle.yaw_deg = yaw_deg;
  return obstacle;
}

ObstacleDesc Cylinder(std::string id, Vec2 center, double radius, double height) {
  ObstacleDesc obstacle;
  obstacle.id = std::move(id);
  obstacle.shape = Shape::kCylinder;
  obstacle.center = center;
  obstacle.radius = radius;
  obstacle.height = height;
  return obstacle;
}

// Street furniture. [m]
constexpr double kLampPostRadius = 0.08;
constexpr double kLampPostHeight = 4.5;
constexpr double kCanRadius = 0.033;  // a 330 ml drinks can
constexpr double kCanHeight = 0.12;

}  // namespace

SceneDesc StreetScene() {
  // The walker goes along z = 0 from x = 0 to x = 50. Things are met in this order: a drinks can, a
  // lamp post, a pillar box, a kerb-height planter, a second lamp post, a hose lying across the
  // pavement at an angle and a low rail. Each detour or crossing is over before the next begins,
  // and step-overs are at least eight steps apart, so that the steps adjusted for one are not
  // counted against the next. After each detour the walker heads for the goal, not back to the
  // kerb line, so the furniture further on stands where that line passes. The planned flag is left
  // to the default rule (IsPlanned): the buildings are planned, the furniture is met reactively.
  SceneDesc scene;
  scene.name = "street";
  scene.obstacles = {
      // Buildings, both sides of the pavement.
      Box("shop_north_1", {8, 6}, {14, 4}, 8), Box("shop_north_2", {26, 6.5}, {18, 5}, 12),
      Box("shop_north_3", {44, 6}, {12, 4}, 7), Box("bank_south", {9, -6}, {16, 4}, 10),
      Box("cafe_south", {28, -6}, {16, 4}, 6), Box("flats_south", {45, -6.5}, {10, 5}, 15),
      // Too tall to step over: walked around.
      Cylinder("lamp_post_1", {10, 0.1}, kLampPostRadius, kLampPostHeight),
      Cylinder("letter_box", {16, 0.2}, 0.27, 1.5),  // a pillar box
      Cylinder("lamp_post_2", {29, -0.15}, kLampPostRadius, kLampPostHeight),
      Cylinder("lamp_post_3", {20, 3.0}, kLampPostRadius, kLampPostHeight),  // beside the path
      // Low enough to step over.
      Cylinder("drinks_can", {5, 0.01}, kCanRadius, kCanHeight),
      Box("planter", {23, 0}, {0.3, 1.8}, 0.16), Box("hose", {35, 0}, {0.03, 3.0}, 0.03, 15),
      Box("low_rail", {43, 0}, {0.06, 2.4}, 0.3),
      Cylinder("drinks_can_2", {25, 1.6}, kCanRadius, kCanHeight),  // beside the path
  };
  ActorDesc walker;
  walker.id = "walker";
  walker.start = {0, 0};
  walker.goal = {50, 0};
  walker.height = 1.75;
  walker.speed = 1.35;
  scene.actors = {std::move(walker)};
  return scene;
}

namespace {

// Discs placed so far, hashed on a grid of cells as wide as the largest clearance asked for, to
// tell quickly whether a new one keeps its distance.
class Placed {
 public:
  explicit Placed(double cell) : cell_(cell) {}
  bool Clear(const Vec2& p, double radius, double most_radius) const {
    const int reach = static_cast<int>(std::ceil((radius + most_radius) / cell_));
    const auto [cx, cz] = Cell(p);
    for (int dz = -reach; dz <= reach; ++dz) {
      for (int dx = -reach; dx <= reach; ++dx) {
        const auto it = cells_.find(Key(cx + dx, cz + dz));
        if (it == cells_.end()) continue;
        for (const auto& [q, r] : it->second) {
          if ((q - p).norm() < radius + r) return false;
        }
      }
    }
    return true;
  }
  void Add(const Vec2& p, double radius) {
    const auto [cx, cz] = Cell(p);
    cells_[Key(cx, cz)].push_back({p, radius});
  }

 private:
  std::pair<int, int> Cell(const Vec2& p) const {
    return {static_cast<int>(std::floor(p.x() / cell_)),
            static_cast<int>(std::floor(p.y() / cell_))};
  }
  static std::int64_t Key(int x, int z) {
    return (static_cast<std::int64_t>(x) << 32) ^ static_cast<std::uint32_t>(z);
  }
  double cell_;
  std::unordered_map<std::int64_t, std::vector<std::pair<Vec2, double>>> cells_;
};

constexpr int kTries = 200;  // Places tried for one thing before it is left out.
constexpr double kBoxHalfDiagonal = 0.7071067811865476;  // Of a 1 m x 1 m box. [m]
constexpr double kStartSpacing = 1.0;  // Between starts, and from a box's corner. [m]

}  // namespace

std::optional<CrowdGridSpec> ParseCrowdGridName(std::string_view name) {
  constexpr std::string_view kPrefix = "grid-";
  constexpr long long kMostCount = 1000000;
  if (!name.starts_with(kPrefix)) return std::nullopt;
  std::vector<std::string_view> parts;
  for (std::string_view rest = name.substr(kPrefix.size());;) {
    const std::size_t dash = rest.find('-');
    parts.push_back(rest.substr(0, dash));
    if (dash == std::string_view::npos) break;
    rest = rest.substr(dash + 1);
  }
  const auto number = [](std::string_view text, long long& out) {
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
    return ec == std::errc() && end == text.data() + text.size() && out >= 0;
  };
  const auto count = [&](std::string_view text, int& out) {
    long long v = 0;
    if (!number(text, v) || v > kMostCount) return false;
    out = static_cast<int>(v);
    return true;
  };
  const auto side = [](std::string_view text, double& out) {
    return ParsePlainDecimal(text, kCrowdGridMinSide, kCrowdGridMaxSide, &out);
  };
  const auto tagged = [&](std::size_t k, char tag) {
    return k < parts.size() && parts[k].starts_with(tag);
  };
  CrowdGridSpec spec;
  std::size_t k = 0;
  if (parts.size() < 2 || !count(parts[k++], spec.actors) || !count(parts[k++], spec.boxes)) {
    return std::nullopt;
  }
  if (k < parts.size() && !tagged(k, 'w') && !tagged(k, 's') &&
      !count(parts[k++], spec.low_obstacles)) {
    return std::nullopt;
  }
  if (tagged(k, 'w')) {
    if (!side(parts[k].substr(1), spec.size_m)) return std::nullopt;
    spec.trip_m = std::min(spec.trip_m, 0.5 * spec.size_m);
    ++k;
  }
  if (tagged(k, 's')) {
    long long seed = 0;
    if (!number(parts[k].substr(1), seed)) return std::nullopt;
    spec.seed = static_cast<std::uint64_t>(seed);
    ++k;
  }
  if (k != parts.size()) return std::nullopt;
  return spec;
}

SceneDesc CrowdGridScene(const CrowdGridSpec& spec) {
  SceneDesc scene;
  scene.name = "grid-" + std::to_string(spec.actors) + "-" + std::to_string(spec.boxes) +
               (spec.low_obstacles > 0 ? "-" + std::to_string(spec.low_obstacles) : "") +
               (spec.size_m != CrowdGridSpec().size_m ? "-w" + FormatNumber(spec.size_m) : "") +
               "-s" + std::to_string(spec.seed);
  // SteerSuite's generator: the same sequence, and the same rounding, on every machine.
  steersuite::SplitMix64 rng(spec.seed);
  const double half = 0.5 * spec.size_m;
  const auto anywhere = [&](double margin) {
    const double x = rng.Uniform(-half + margin, half - margin);
    const double z = rng.Uniform(-half + margin, half - margin);
    return Vec2(x, z);
  };

  // Boxes apart from each other by at least a walker's width, so that no gap is a trap.
  Placed obstacles(2.0);
  constexpr double kLargest = 1.5;  // The largest radius added to `obstacles`. [m]
  for (int i = 0; i < spec.boxes; ++i) {
    for (int k = 0; k < kTries; ++k) {
      const Vec2 c = anywhere(2.0);
      if (!obstacles.Clear(c, kBoxHalfDiagonal + 0.8, kLargest)) continue;
      obstacles.Add(c, kBoxHalfDiagonal);
      scene.obstacles.push_back(Box("box_" + std::to_string(i), c, {1.0, 1.0}, 2.0));
      break;
    }
  }
  for (int i = 0; i < spec.low_obstacles; ++i) {
    for (int k = 0; k < kTries; ++k) {
      const Vec2 c = anywhere(2.0);
      if (!obstacles.Clear(c, 1.5, kLargest)) continue;
      const double height = rng.Uniform(0.08, 0.2);
      // Every other one a can, the rest short blocks across a walk (kerb stones, a step).
      if (i % 2 == 0) {
        scene.obstacles.push_back(Cylinder("low_" + std::to_string(i), c, kCanRadius, height));
        obstacles.Add(c, 0.3);
      } else {
        const double yaw = rng.Uniform(0.0, 180.0);
        scene.obstacles.push_back(Box("low_" + std::to_string(i), c, {0.15, 0.6}, height, yaw));
        obstacles.Add(c, 0.5);
      }
      break;
    }
  }

  Placed starts(2.0);
  for (int i = 0; i < spec.actors; ++i) {
    for (int k = 0; k < kTries; ++k) {
      const Vec2 start = anywhere(1.0);
      const double angle = rng.Uniform(0.0, 2.0 * kPi);
      const Vec2 goal = start + spec.trip_m * Vec2(std::cos(angle), std::sin(angle));
      if (std::abs(goal.x()) > half - 1.0 || std::abs(goal.y()) > half - 1.0) continue;
      if (!obstacles.Clear(start, kStartSpacing, kLargest) ||
          !obstacles.Clear(goal, kStartSpacing, kLargest) ||
          !starts.Clear(start, kStartSpacing, kStartSpacing)) {
        continue;
      }
      starts.Add(start, 0.0);
      ActorDesc actor;
      actor.id = "a" + std::to_string(i);
      actor.start = start;
      actor.goal = goal;
      actor.speed = spec.speed;
      scene.actors.push_back(std::move(actor));
      break;
    }
  }
  return scene;
}

}  // namespace tauwalk::scene
