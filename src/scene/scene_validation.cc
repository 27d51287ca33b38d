#include "scene/scene_validation.h"

#include <cmath>
#include <cstddef>
#include <utility>

#include "scene/footprint.h"
#include "tauwalk/core/number_text.h"
#include "tauwalk/scene/scene_loader.h"

namespace tauwalk::scene {
namespace {

bool Satisfies(double value, const NumberRule& rule) {
  if (!std::isfinite(value)) return false;
  switch (rule.kind) {
    case NumberRule::Kind::kFinite:
      return true;
    case NumberRule::Kind::kPositive:
      return value > 0.0;
    case NumberRule::Kind::kNonNegative:
      return value >= 0.0;
    case NumberRule::Kind::kRange:
      return value >= rule.min && value <= rule.max;
  }
  return false;
}

std::string Quoted(const std::string& text) { return "\"" + text + "\""; }

class SceneChecker {
 public:
  SceneChecker(const std::string& source_name, const ValidationContext& context)
      : source_name_(source_name), context_(context) {}

  std::vector<Error> Run(const SceneDesc& scene) {
    usable_footprint_.assign(scene.obstacles.size(), false);
    std::map<std::string, std::string> first_obstacle_ids;  // id -> path of its first use
    for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
      CheckObstacle(scene.obstacles[i], i, &first_obstacle_ids);
    }
    if (scene.actors.empty() && Known("/actors")) {
      Report(ErrorCode::kInvalidScene, "/actors", "expected at least one actor, got none");
    }
    std::map<std::string, std::string> first_actor_ids;
    for (std::size_t i = 0; i < scene.actors.size(); ++i) {
      CheckActor(scene, scene.actors[i], i, &first_actor_ids);
    }
    CheckMeasurements(scene.measurements);
    return std::move(errors_);
  }

 private:
  void Report(ErrorCode code, std::string path, std::string message) {
    errors_.push_back({code, source_name_, std::move(path), std::move(message)});
  }

  // False when the value at `path`, or something it is part of, could not be typed.
  bool Known(std::string_view path) const {
    if (context_.untyped_paths.empty()) return true;
    for (std::size_t end = path.size();; end = path.rfind('/', end - 1)) {
      if (context_.untyped_paths.contains(path.substr(0, end))) return false;
      if (end == 0 || end == std::string_view::npos) return true;
    }
  }

  std::string Literal(double value, const std::string& path) const {
    const auto it = context_.literals.find(path);
    return it != context_.literals.end() ? it->second : FormatNumber(value);
  }
  std::string Literal(const Vec2& value, const std::string& path) const {
    return "[" + Literal(value.x(), path + "/0") + ", " + Literal(value.y(), path + "/1") + "]";
  }

  // Checks a number; true when it is known and satisfies `rule`.
  bool CheckNumber(double value, const std::string& path, const NumberRule& rule) {
    if (!Known(path)) return false;
    if (Satisfies(value, rule)) return true;
    Report(ErrorCode::kInvalidValue, path,
           "expected " + NumberExpectation(rule, !std::isfinite(value)) + ", got " +
               Literal(value, path));
    return false;
  }

  bool CheckPair(const Vec2& value, const std::string& path, PairRule rule) {
    if (!Known(path)) return false;
    const bool finite = IsFinite(value);
    bool ok = finite;
    if (finite && rule == PairRule::kSize) ok = value.x() > 0.0 && value.y() > 0.0;
    if (finite && rule == PairRule::kDirection) ok = value.x() != 0.0 || value.y() != 0.0;
    if (!ok) {
      Report(ErrorCode::kInvalidValue, path,
             "expected " + PairExpectation(rule, !finite) + ", got " + Literal(value, path));
    }
    return ok;
  }

  void CheckId(const std::string& id, const std::string& path, std::string_view kind,
               std::map<std::string, std::string>* first_ids) {
    if (!Known(path)) return;
    if (id.empty()) {
      Report(ErrorCode::kInvalidValue, path, "expected a non-empty string, got \"\"");
      return;
    }
    const auto [it, inserted] = first_ids->emplace(id, path);
    if (!inserted) {
      // Paths end in "/id"; the message points at the obstacle or actor that has it first.
      const std::string first = it->second.substr(0, it->second.rfind('/'));
      Report(ErrorCode::kInvalidValue, path,
             "expected a unique " + std::string(kind) + " id, got " + Quoted(id) +
                 ", already used by " + first);
    }
  }

  void CheckObstacle(const ObstacleDesc& obstacle, std::size_t index,
                     std::map<std::string, std::string>* first_ids) {
    const std::string base = "/obstacles/" + std::to_string(index);
    CheckId(obstacle.id, base + "/id", "obstacle", first_ids);
    bool usable = Known(base + "/shape");
    usable &= CheckPair(obstacle.center, base + "/center", PairRule::kPoint);
    if (obstacle.shape == Shape::kBox) {
      usable &= CheckPair(obstacle.size, base + "/size", PairRule::kSize);
    } else {
      usable &= CheckNumber(obstacle.radius, base + "/radius", kPositive);
    }
    CheckNumber(obstacle.height, base + "/height", kPositive);
    if (obstacle.shape == Shape::kBox) {
      usable &= CheckNumber(obstacle.yaw_deg, base + "/yaw_deg", kAnyNumber);
    }
    // Starts and goals are tested only against footprints that are fully known and valid; a broken
    // footprint has its own error and would only add noise.
    usable_footprint_[index] = usable;
  }

  void CheckOutside(const SceneDesc& scene, const Vec2& point, const std::string& path,
                    std::string_view what) {
    if (!CheckPair(point, path, PairRule::kPoint)) return;
    for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
      const ObstacleDesc& obstacle = scene.obstacles[i];
      if (!usable_footprint_[i] || !FootprintContains(obstacle, point)) continue;
      const std::string name =
          !obstacle.id.empty() && Known("/obstacles/" + std::to_string(i) + "/id")
              ? Quoted(obstacle.id)
              : "at /obstacles/" + std::to_string(i);
      Report(ErrorCode::kInvalidScene, path,
             std::string(what) + " " + FormatPoint(point) + " is inside obstacle " + name +
                 "; expected a point outside every obstacle footprint");
      return;  // one error per point: moving it out of the first is the fix either way
    }
  }

  void CheckActor(const SceneDesc& scene, const ActorDesc& actor, std::size_t index,
                  std::map<std::string, std::string>* first_ids) {
    const std::string base = "/actors/" + std::to_string(index);
    CheckId(actor.id, base + "/id", "actor", first_ids);
    CheckOutside(scene, actor.start, base + "/start", "start");
    CheckOutside(scene, actor.goal, base + "/goal", "goal");
    CheckNumber(actor.height, base + "/height", kActorHeightRule);
    CheckNumber(actor.speed, base + "/speed", kActorSpeedRule);
    for (std::size_t k = 0; k < actor.waypoints.size(); ++k) {
      CheckOutside(scene, actor.waypoints[k], base + "/waypoints/" + std::to_string(k), "waypoint");
    }
    if (actor.facing.has_value()) {
      CheckPair(*actor.facing, base + "/facing", PairRule::kDirection);
    }
    CheckNumber(actor.start_time, base + "/start_time", kNonNegative);
    CheckNumber(actor.goal_radius, base + "/goal_radius", kGoalRadiusRule);
    for (const BodyField& field : kBodyFields) {
      const std::optional<double>& value = actor.body.*field.member;
      if (value.has_value()) {
        CheckNumber(*value, base + "/body/" + std::string(field.key), field.rule);
      }
    }
  }

  // Lines and areas share one set of ids: metrics.json names each figure by it.
  void CheckMeasurements(const Measurements& measurements) {
    std::map<std::string, std::string> first_ids;
    for (std::size_t i = 0; i < measurements.lines.size(); ++i) {
      const MeasurementLine& line = measurements.lines[i];
      const std::string base = "/measurements/lines/" + std::to_string(i);
      CheckId(line.id, base + "/id", "measurement", &first_ids);
      const bool from_ok = CheckPair(line.from, base + "/from", PairRule::kPoint);
      if (CheckPair(line.to, base + "/to", PairRule::kPoint) && from_ok && line.from == line.to) {
        Report(ErrorCode::kInvalidValue, base + "/to",
               "expected a point other than \"from\" (a line of length > 0), got " +
                   FormatPoint(line.to));
      }
    }
    for (std::size_t i = 0; i < measurements.areas.size(); ++i) {
      const MeasurementArea& area = measurements.areas[i];
      const std::string base = "/measurements/areas/" + std::to_string(i);
      CheckId(area.id, base + "/id", "measurement", &first_ids);
      CheckPair(area.center, base + "/center", PairRule::kPoint);
      CheckPair(area.size, base + "/size", PairRule::kSize);
    }
  }

  const std::string& source_name_;
  const ValidationContext& context_;
  std::vector<bool> usable_footprint_;
  std::vector<Error> errors_;
};

}  // namespace

std::string NumberExpectation(const NumberRule& rule, bool finite) {
  std::string text = finite ? "a finite number" : "a number";
  switch (rule.kind) {
    case NumberRule::Kind::kFinite:
      break;
    case NumberRule::Kind::kPositive:
      text += " > 0";
      break;
    case NumberRule::Kind::kNonNegative:
      text += " >= 0";
      break;
    case NumberRule::Kind::kRange:
      text += " in [" + FormatNumber(rule.min) + ", " + FormatNumber(rule.max) + "]";
      break;
  }
  return text;
}

std::string PairExpectation(PairRule rule, bool finite) {
  const std::string numbers = finite ? "2 finite numbers" : "2 numbers";
  switch (rule) {
    case PairRule::kPoint:
      return "[x, z] (" + numbers + ")";
    case PairRule::kSize:
      return "[x extent, z extent] (" + numbers + " > 0)";
    case PairRule::kDirection:
      return "[dx, dz] (" + numbers + ", not both 0)";
  }
  return {};
}

std::vector<Error> CheckScene(const SceneDesc& scene, const std::string& source_name,
                              const ValidationContext& context) {
  return SceneChecker(source_name, context).Run(scene);
}

Status ValidateScene(const SceneDesc& scene, const std::string& source_name) {
  return CheckScene(scene, source_name, ValidationContext{});
}

}  // namespace tauwalk::scene
