// SceneToJson: tauwalk.scene/1 text that is the same, byte for byte, for the same scene.
#include <cmath>
#include <string>

#include "scene/json_reader.h"
#include "scene/scene_validation.h"
#include "tauwalk/core/number_text.h"
#include "tauwalk/scene/scene_loader.h"

namespace tauwalk::scene {
namespace {

// Numbers are written rounded to 1 / kStepsPerUnit (1e-9 of the field's unit), so that noise below
// that (0.1 + 0.2) does not change the text. round(v · 1e9) is an integer n and n / 1e9 is the
// double nearest to n · 10^-9, which is also what reading the shortest text of n · 10^-9 gives
// back: writing, reading and writing again produces the same bytes.
constexpr double kStepsPerUnit = 1e9;
// Beyond this magnitude the spacing of doubles exceeds 1e-9 and rounding would only add error:
// 2^53 / kStepsPerUnit.
constexpr double kMaxRoundedMagnitude = 9007199.254740992;

constexpr std::string_view kIndent = "  ";

std::string Number(double value) {
  // JSON has no inf or nan; null makes the text fail to load, as the scene would fail to validate.
  if (!std::isfinite(value)) return "null";
  if (std::abs(value) < kMaxRoundedMagnitude) {
    value = std::round(value * kStepsPerUnit) / kStepsPerUnit;
  }
  if (value == 0.0) value = 0.0;  // no "-0"
  return FormatNumber(value);
}

std::string Pair(const Vec2& v) { return "[" + Number(v.x()) + ", " + Number(v.y()) + "]"; }

std::string String(const std::string& text) {
  return Json(text).dump(-1, ' ', false, Json::error_handler_t::replace);
}

// Writes `"key": value` members of one object, one per line, at a fixed depth.
class ObjectWriter {
 public:
  ObjectWriter(std::string* out, int depth) : out_(out), depth_(depth) { *out_ += "{\n"; }

  void Member(std::string_view key, const std::string& value) {
    if (!first_) *out_ += ",\n";
    first_ = false;
    Indent(depth_ + 1);
    *out_ += "\"";
    *out_ += key;
    *out_ += "\": ";
    *out_ += value;
  }
  // Starts a member whose value the caller writes (an array or object at depth + 1).
  void Open(std::string_view key) { Member(key, ""); }

  void Close() {
    *out_ += "\n";
    Indent(depth_);
    *out_ += "}";
  }

  void Indent(int depth) {
    for (int i = 0; i < depth; ++i) *out_ += kIndent;
  }

 private:
  std::string* out_;
  int depth_;
  bool first_ = true;
};

void WriteObstacle(const ObstacleDesc& obstacle, std::string* out, int depth) {
  ObjectWriter object(out, depth);
  object.Member("id", String(obstacle.id));
  const bool box = obstacle.shape == Shape::kBox;
  object.Member("shape", box ? "\"box\"" : "\"cylinder\"");
  object.Member("center", Pair(obstacle.center));
  if (box) {
    object.Member("size", Pair(obstacle.size));
  } else {
    object.Member("radius", Number(obstacle.radius));
  }
  object.Member("height", Number(obstacle.height));
  if (box && obstacle.yaw_deg != 0.0) object.Member("yaw_deg", Number(obstacle.yaw_deg));
  if (obstacle.planned.has_value()) object.Member("planned", *obstacle.planned ? "true" : "false");
  object.Close();
}

void WriteActor(const ActorDesc& actor, std::string* out, int depth) {
  ObjectWriter object(out, depth);
  object.Member("id", String(actor.id));
  object.Member("start", Pair(actor.start));
  object.Member("goal", Pair(actor.goal));
  // Written even at their defaults: they are what a reader of the file most wants to see.
  object.Member("height", Number(actor.height));
  object.Member("speed", Number(actor.speed));
  if (!actor.waypoints.empty()) {
    std::string list = "[";
    for (std::size_t k = 0; k < actor.waypoints.size(); ++k) {
      if (k > 0) list += ", ";
      list += Pair(actor.waypoints[k]);
    }
    object.Member("waypoints", list + "]");
  }
  if (actor.facing.has_value()) object.Member("facing", Pair(*actor.facing));
  if (actor.start_time != 0.0) object.Member("start_time", Number(actor.start_time));
  if (actor.goal_radius != kDefaultGoalRadiusM) {
    object.Member("goal_radius", Number(actor.goal_radius));
  }
  if (actor.leaves_at_goal) object.Member("leaves_at_goal", "true");
  bool any_override = false;
  for (const BodyField& field : kBodyFields) any_override |= (actor.body.*field.member).has_value();
  if (any_override) {
    object.Open("body");
    ObjectWriter body(out, depth + 1);
    for (const BodyField& field : kBodyFields) {
      const std::optional<double>& value = actor.body.*field.member;
      if (value.has_value()) body.Member(field.key, Number(*value));
    }
    body.Close();
  }
  object.Close();
}

// A measurement: its id and two points or sizes, in the order of the format.
void WriteMeasurement(std::string* out, int depth, const std::string& id, std::string_view key1,
                      const Vec2& value1, std::string_view key2, const Vec2& value2) {
  ObjectWriter object(out, depth);
  object.Member("id", String(id));
  object.Member(key1, Pair(value1));
  object.Member(key2, Pair(value2));
  object.Close();
}
void WriteLine(const MeasurementLine& line, std::string* out, int depth) {
  WriteMeasurement(out, depth, line.id, "from", line.from, "to", line.to);
}
void WriteArea(const MeasurementArea& area, std::string* out, int depth) {
  WriteMeasurement(out, depth, area.id, "center", area.center, "size", area.size);
}

template <typename T, typename WriteFn>
void WriteArray(const std::vector<T>& items, WriteFn write, ObjectWriter* parent, std::string* out,
                int depth) {
  if (items.empty()) {
    *out += "[]";
    return;
  }
  *out += "[\n";
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) *out += ",\n";
    parent->Indent(depth + 1);
    write(items[i], out, depth + 1);
  }
  *out += "\n";
  parent->Indent(depth);
  *out += "]";
}

}  // namespace

std::string SceneToJson(const SceneDesc& scene) {
  std::string out;
  ObjectWriter top(&out, 0);
  top.Member("format", "\"tauwalk.scene/1\"");
  top.Member("name", String(scene.name));
  top.Open("obstacles");
  WriteArray(scene.obstacles, WriteObstacle, &top, &out, 1);
  top.Open("actors");
  WriteArray(scene.actors, WriteActor, &top, &out, 1);
  // Only when the scene names some, so that scenes without keep their bytes.
  if (!scene.measurements.empty()) {
    top.Open("measurements");
    ObjectWriter measurements(&out, 1);
    measurements.Open("lines");
    WriteArray(scene.measurements.lines, WriteLine, &measurements, &out, 2);
    measurements.Open("areas");
    WriteArray(scene.measurements.areas, WriteArea, &measurements, &out, 2);
    measurements.Close();
  }
  top.Close();
  out += "\n";
  return out;
}

}  // namespace tauwalk::scene
