#include "tauwalk/scene/scene_loader.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "scene/file_text.h"
#include "scene/json_reader.h"
#include "scene/scene_validation.h"

namespace tauwalk::scene {
namespace {

constexpr std::string_view kFormat = "tauwalk.scene/1";
// How much of a wrong value an error message quotes. [characters]
constexpr std::size_t kMaxQuotedLength = 60;

// The keys each object may have, in the order of DESIGN.md (also the order messages list them).
constexpr std::array<std::string_view, 5> kTopKeys{"format", "name", "obstacles", "actors",
                                                   "measurements"};
constexpr std::array<std::string_view, 7> kBoxKeys{"id",     "shape",   "center", "size",
                                                   "height", "yaw_deg", "planned"};
constexpr std::array<std::string_view, 6> kCylinderKeys{"id",     "shape",  "center",
                                                        "radius", "height", "planned"};
// When the shape is unknown, the keys of either shape are accepted (and only their types checked).
constexpr std::array<std::string_view, 8> kAnyObstacleKeys{
    "id", "shape", "center", "size", "radius", "height", "yaw_deg", "planned"};
constexpr std::array<std::string_view, 11> kActorKeys{
    "id",     "start",      "goal",        "height",         "speed", "waypoints",
    "facing", "start_time", "goal_radius", "leaves_at_goal", "body"};
constexpr std::array<std::string_view, 2> kMeasurementKeys{"lines", "areas"};
constexpr std::array<std::string_view, 3> kLineKeys{"id", "from", "to"};
constexpr std::array<std::string_view, 3> kAreaKeys{"id", "center", "size"};

template <std::size_t N>
bool Contains(const std::array<std::string_view, N>& keys, std::string_view key) {
  return std::find(keys.begin(), keys.end(), key) != keys.end();
}

template <std::size_t N>
std::string KeyList(const std::array<std::string_view, N>& keys) {
  std::string list;
  for (const std::string_view key : keys) {
    if (!list.empty()) list += ", ";
    list += key;
  }
  return list;
}

std::string BodyKeyList() {
  std::string list;
  for (const BodyField& field : kBodyFields) {
    if (!list.empty()) list += ", ";
    list += field.key;
  }
  return list;
}

std::string DumpString(const std::string& text) {
  return Json(text).dump(-1, ' ', false, Json::error_handler_t::replace);
}

// Turns the typeless JSON document into a SceneDesc, reporting unknown keys, missing keys and wrong
// types. Values are checked (ranges, finiteness, ids, footprints) afterwards by CheckScene, on the
// typed scene, so that each rule has one implementation; every value that could not be typed is
// recorded in the context so that CheckScene leaves it alone.
class SceneReader {
 public:
  SceneReader(const std::string& source_name, const JsonDocument& document)
      : source_name_(source_name), document_(document) {
    for (const auto& [path, literal] : document.overflow_literals) {
      context_.literals.emplace(path, literal);
    }
  }

  // False when the document is not even an object: there is no scene to check.
  bool Read(SceneDesc* scene) {
    const Json& root = document_.root;
    if (!root.is_object()) {
      Report(ErrorCode::kSchema, "",
             "expected a JSON object with \"format\": \"" + std::string(kFormat) + "\", got " +
                 Describe(root, ""));
      return false;
    }
    for (auto it = root.begin(); it != root.end(); ++it) {
      const std::string& key = it.key();
      const Json& value = it.value();
      const std::string path = "/" + PointerToken(key);
      if (key == "format") {
        ReadFormat(value, path);
      } else if (key == "name") {
        ReadString(value, path, "a string", &scene->name);
      } else if (key == "obstacles") {
        ReadObstacles(value, path, &scene->obstacles);
      } else if (key == "actors") {
        ReadActors(value, path, &scene->actors);
      } else if (key == "measurements") {
        ReadMeasurements(value, path, &scene->measurements);
      } else {
        UnknownKey(path, key, KeyList(kTopKeys));
      }
    }
    RequireKey(root, "", "format", "the string \"" + std::string(kFormat) + "\"");
    RequireKey(root, "", "actors", "an array of actor objects");
    return true;
  }

  std::vector<Error>& errors() { return errors_; }
  const ValidationContext& context() const { return context_; }

 private:
  void Report(ErrorCode code, std::string path, std::string message) {
    errors_.push_back({code, source_name_, std::move(path), std::move(message)});
  }
  void Untyped(const std::string& path) { context_.untyped_paths.insert(path); }

  // "string \"tall\"", "number 3", "array [1, 2, 3]": what was found, short.
  std::string Describe(const Json& value, const std::string& path) const {
    std::string text;
    switch (value.type()) {
      case Json::value_t::null:
        return "null";
      case Json::value_t::boolean:
        return value.get<bool>() ? "true" : "false";
      case Json::value_t::string:
        text = "string ";
        break;
      case Json::value_t::array:
        text = "array ";
        break;
      case Json::value_t::object:
        text = "object ";
        break;
      default:
        text = "number ";
        break;
    }
    AppendCompact(value, path, &text);
    if (text.size() > kMaxQuotedLength) text = text.substr(0, kMaxQuotedLength - 3) + "...";
    return text;
  }

  // Compact JSON, numbers as the file wrote them when the double would print otherwise.
  void AppendCompact(const Json& value, const std::string& path, std::string* out) const {
    if (value.is_array()) {
      *out += '[';
      for (std::size_t i = 0; i < value.size(); ++i) {
        if (i > 0) *out += ", ";
        AppendCompact(value[i], path + "/" + std::to_string(i), out);
        if (out->size() > kMaxQuotedLength) return;
      }
      *out += ']';
    } else if (value.is_object()) {
      *out += '{';
      bool first = true;
      for (auto it = value.begin(); it != value.end(); ++it) {
        if (!first) *out += ", ";
        first = false;
        *out += DumpString(it.key()) + ": ";
        AppendCompact(it.value(), path + "/" + PointerToken(it.key()), out);
        if (out->size() > kMaxQuotedLength) return;
      }
      *out += '}';
    } else if (const auto it = context_.literals.find(path); it != context_.literals.end()) {
      *out += it->second;
    } else {
      *out += value.dump(-1, ' ', false, Json::error_handler_t::replace);
    }
  }

  void WrongType(const Json& value, const std::string& path, std::string_view expected) {
    Report(ErrorCode::kSchema, path,
           "expected " + std::string(expected) + ", got " + Describe(value, path));
    Untyped(path);
  }

  void UnknownKey(const std::string& path, const std::string& key, const std::string& expected) {
    Report(ErrorCode::kSchema, path,
           "unknown key " + DumpString(key) + " (expected one of: " + expected + ")");
  }

  void RequireKey(const Json& object, const std::string& base, std::string_view key,
                  std::string_view expected) {
    if (object.contains(key)) return;
    const std::string path = base + "/" + PointerToken(key);
    Report(ErrorCode::kSchema, path,
           "missing required key \"" + std::string(key) + "\" (expected " + std::string(expected) +
               ")");
    Untyped(path);
  }

  void ReadFormat(const Json& value, const std::string& path) {
    const std::string expected = "the string \"" + std::string(kFormat) + "\"";
    if (!value.is_string()) {
      WrongType(value, path, expected);
    } else if (value.get_ref<const std::string&>() != kFormat) {
      Report(ErrorCode::kUnsupported, path,
             "expected " + expected + ", got " + Describe(value, path) +
                 " (this reader knows only " + std::string(kFormat) + ")");
    }
  }

  bool ReadString(const Json& value, const std::string& path, std::string_view expected,
                  std::string* out) {
    if (!value.is_string()) {
      WrongType(value, path, expected);
      return false;
    }
    *out = value.get<std::string>();
    return true;
  }

  bool ReadBool(const Json& value, const std::string& path, std::optional<bool>* out) {
    if (!value.is_boolean()) {
      WrongType(value, path, "true or false");
      return false;
    }
    *out = value.get<bool>();
    return true;
  }

  // A number; one that overflowed a double in the file becomes ±inf, for CheckScene to report.
  double NumberAt(const Json& value, const std::string& path) const {
    if (const auto it = context_.literals.find(path); it != context_.literals.end()) {
      const double inf = std::numeric_limits<double>::infinity();
      return it->second.starts_with('-') ? -inf : inf;
    }
    return value.get<double>();
  }

  bool ReadNumber(const Json& value, const std::string& path, const NumberRule& rule, double* out) {
    if (!value.is_number()) {
      WrongType(value, path, NumberExpectation(rule));
      return false;
    }
    *out = NumberAt(value, path);
    return true;
  }

  bool ReadPair(const Json& value, const std::string& path, PairRule rule, Vec2* out) {
    if (!value.is_array() || value.size() != 2 || !value[0].is_number() || !value[1].is_number()) {
      WrongType(value, path, PairExpectation(rule));
      return false;
    }
    *out = {NumberAt(value[0], path + "/0"), NumberAt(value[1], path + "/1")};
    return true;
  }

  void ReadObstacles(const Json& value, const std::string& path,
                     std::vector<ObstacleDesc>* obstacles) {
    if (!value.is_array()) {
      WrongType(value, path, "an array of obstacle objects");
      return;
    }
    // Placeholders keep indices aligned with the file, so that later paths stay right.
    obstacles->resize(value.size());
    for (std::size_t i = 0; i < value.size(); ++i) {
      ReadObstacle(value[i], path + "/" + std::to_string(i), &(*obstacles)[i]);
    }
  }

  // What the "shape" value names, if anything.
  enum class ShapeName { kUnknown, kBox, kCylinder };
  static ShapeName ShapeOf(const Json& value) {
    if (value.is_string()) {
      const std::string& text = value.get_ref<const std::string&>();
      if (text == "box") return ShapeName::kBox;
      if (text == "cylinder") return ShapeName::kCylinder;
    }
    return ShapeName::kUnknown;
  }

  void ReadObstacle(const Json& value, const std::string& base, ObstacleDesc* obstacle) {
    if (!value.is_object()) {
      WrongType(value, base, "an obstacle object");
      return;
    }
    // The shape decides which keys belong, so it is looked at first (and reported in its place).
    const auto shape_it = value.find("shape");
    const ShapeName shape = shape_it != value.end() ? ShapeOf(*shape_it) : ShapeName::kUnknown;
    std::string allowed = KeyList(kAnyObstacleKeys);
    if (shape == ShapeName::kBox) allowed = KeyList(kBoxKeys);
    if (shape == ShapeName::kCylinder) allowed = KeyList(kCylinderKeys);
    const bool is_box = shape == ShapeName::kBox, is_cylinder = shape == ShapeName::kCylinder;

    for (auto it = value.begin(); it != value.end(); ++it) {
      const std::string& key = it.key();
      const Json& field = it.value();
      const std::string path = base + "/" + PointerToken(key);
      if (key == "id") {
        ReadString(field, path, "a non-empty string", &obstacle->id);
      } else if (key == "shape") {
        if (!field.is_string()) {
          WrongType(field, path, "\"box\" or \"cylinder\"");
        } else if (shape == ShapeName::kUnknown) {
          Report(ErrorCode::kInvalidValue, path,
                 "expected \"box\" or \"cylinder\", got " + Describe(field, path));
          Untyped(path);
        }
      } else if (key == "center") {
        ReadPair(field, path, PairRule::kPoint, &obstacle->center);
      } else if (key == "size" && !is_cylinder) {
        ReadPair(field, path, PairRule::kSize, &obstacle->size);
      } else if (key == "radius" && !is_box) {
        ReadNumber(field, path, kPositive, &obstacle->radius);
      } else if (key == "height") {
        ReadNumber(field, path, kPositive, &obstacle->height);
      } else if (key == "yaw_deg" && !is_cylinder) {
        ReadNumber(field, path, kAnyNumber, &obstacle->yaw_deg);
      } else if (key == "planned") {
        ReadBool(field, path, &obstacle->planned);
      } else {
        UnknownKey(path, key, allowed);
      }
    }

    RequireKey(value, base, "id", "a non-empty string");
    RequireKey(value, base, "shape", "\"box\" or \"cylinder\"");
    RequireKey(value, base, "center", PairExpectation(PairRule::kPoint));
    if (is_box) RequireKey(value, base, "size", PairExpectation(PairRule::kSize));
    if (is_cylinder) RequireKey(value, base, "radius", NumberExpectation(kPositive));
    RequireKey(value, base, "height", NumberExpectation(kPositive));
    if (shape != ShapeName::kUnknown) {
      obstacle->shape = is_box ? Shape::kBox : Shape::kCylinder;
    } else {
      // Without a shape the footprint fields cannot be judged.
      Untyped(base + "/shape");
      Untyped(base + "/size");
      Untyped(base + "/radius");
      Untyped(base + "/yaw_deg");
    }
  }

  void ReadActors(const Json& value, const std::string& path, std::vector<ActorDesc>* actors) {
    if (!value.is_array()) {
      WrongType(value, path, "an array of actor objects");
      return;
    }
    actors->resize(value.size());
    for (std::size_t i = 0; i < value.size(); ++i) {
      ReadActor(value[i], path + "/" + std::to_string(i), &(*actors)[i]);
    }
  }

  void ReadActor(const Json& value, const std::string& base, ActorDesc* actor) {
    if (!value.is_object()) {
      WrongType(value, base, "an actor object");
      return;
    }
    for (auto it = value.begin(); it != value.end(); ++it) {
      const std::string& key = it.key();
      const Json& field = it.value();
      const std::string path = base + "/" + PointerToken(key);
      if (key == "id") {
        ReadString(field, path, "a non-empty string", &actor->id);
      } else if (key == "start") {
        ReadPair(field, path, PairRule::kPoint, &actor->start);
      } else if (key == "goal") {
        ReadPair(field, path, PairRule::kPoint, &actor->goal);
      } else if (key == "height") {
        ReadNumber(field, path, kActorHeightRule, &actor->height);
      } else if (key == "speed") {
        ReadNumber(field, path, kActorSpeedRule, &actor->speed);
      } else if (key == "waypoints") {
        ReadWaypoints(field, path, &actor->waypoints);
      } else if (key == "facing") {
        Vec2 facing = Vec2::Zero();
        if (ReadPair(field, path, PairRule::kDirection, &facing)) actor->facing = facing;
      } else if (key == "start_time") {
        ReadNumber(field, path, kNonNegative, &actor->start_time);
      } else if (key == "goal_radius") {
        ReadNumber(field, path, kGoalRadiusRule, &actor->goal_radius);
      } else if (key == "leaves_at_goal") {
        std::optional<bool> leaves;
        if (ReadBool(field, path, &leaves)) actor->leaves_at_goal = *leaves;
      } else if (key == "body") {
        ReadBody(field, path, &actor->body);
      } else {
        UnknownKey(path, key, KeyList(kActorKeys));
      }
    }
    RequireKey(value, base, "id", "a non-empty string");
    RequireKey(value, base, "start", PairExpectation(PairRule::kPoint));
    RequireKey(value, base, "goal", PairExpectation(PairRule::kPoint));
  }

  void ReadMeasurements(const Json& value, const std::string& base, Measurements* measurements) {
    if (!value.is_object()) {
      WrongType(value, base, "an object with \"lines\" and \"areas\"");
      return;
    }
    for (auto it = value.begin(); it != value.end(); ++it) {
      const std::string& key = it.key();
      const std::string path = base + "/" + PointerToken(key);
      if (key == "lines") {
        ReadList(it.value(), path, "an array of measurement lines", &measurements->lines,
                 [this](const Json& item, const std::string& at, MeasurementLine* line) {
                   ReadMeasurement(item, at, "line", kLineKeys, &line->id,
                                   {PairRule::kPoint, &line->from}, {PairRule::kPoint, &line->to});
                 });
      } else if (key == "areas") {
        ReadList(it.value(), path, "an array of measurement areas", &measurements->areas,
                 [this](const Json& item, const std::string& at, MeasurementArea* area) {
                   ReadMeasurement(item, at, "area", kAreaKeys, &area->id,
                                   {PairRule::kPoint, &area->center}, {PairRule::kSize, &area->size});
                 });
      } else {
        UnknownKey(path, key, KeyList(kMeasurementKeys));
      }
    }
  }

  // An array of objects read one by one; placeholders keep indices aligned with the file.
  template <typename T, typename ReadItem>
  void ReadList(const Json& value, const std::string& path, std::string_view expected,
                std::vector<T>* items, ReadItem read_item) {
    if (!value.is_array()) {
      WrongType(value, path, expected);
      return;
    }
    items->resize(value.size());
    for (std::size_t i = 0; i < value.size(); ++i) {
      read_item(value[i], path + "/" + std::to_string(i), &(*items)[i]);
    }
  }

  // A measurement: "id" and two [a, b] pairs, the keys of `keys` in that order.
  struct PairField {
    PairRule rule;
    Vec2* out;
  };
  void ReadMeasurement(const Json& value, const std::string& base, std::string_view what,
                       const std::array<std::string_view, 3>& keys, std::string* id,
                       PairField first, PairField second) {
    if (!value.is_object()) {
      WrongType(value, base, "a measurement " + std::string(what) + " object (" + KeyList(keys) + ")");
      return;
    }
    for (auto it = value.begin(); it != value.end(); ++it) {
      const std::string& key = it.key();
      const std::string path = base + "/" + PointerToken(key);
      if (key == keys[0]) {
        ReadString(it.value(), path, "a non-empty string", id);
      } else if (key == keys[1] || key == keys[2]) {
        const PairField& field = key == keys[1] ? first : second;
        ReadPair(it.value(), path, field.rule, field.out);
      } else {
        UnknownKey(path, key, KeyList(keys));
      }
    }
    RequireKey(value, base, keys[0], "a non-empty string");
    RequireKey(value, base, keys[1], PairExpectation(first.rule));
    RequireKey(value, base, keys[2], PairExpectation(second.rule));
  }

  void ReadWaypoints(const Json& value, const std::string& path, std::vector<Vec2>* waypoints) {
    if (!value.is_array()) {
      WrongType(value, path, "an array of [x, z] points");
      return;
    }
    waypoints->assign(value.size(), Vec2::Zero());
    for (std::size_t k = 0; k < value.size(); ++k) {
      ReadPair(value[k], path + "/" + std::to_string(k), PairRule::kPoint, &(*waypoints)[k]);
    }
  }

  void ReadBody(const Json& value, const std::string& base, BodyOverrides* body) {
    if (!value.is_object()) {
      WrongType(value, base, "an object of body overrides (" + BodyKeyList() + ")");
      return;
    }
    for (auto it = value.begin(); it != value.end(); ++it) {
      const std::string& key = it.key();
      const std::string path = base + "/" + PointerToken(key);
      const auto field = std::find_if(kBodyFields.begin(), kBodyFields.end(),
                                      [&](const BodyField& f) { return f.key == key; });
      if (field == kBodyFields.end()) {
        UnknownKey(path, key, BodyKeyList());
        continue;
      }
      double number = 0.0;
      if (ReadNumber(it.value(), path, field->rule, &number)) body->*field->member = number;
    }
  }

  const std::string& source_name_;
  const JsonDocument& document_;
  ValidationContext context_;
  std::vector<Error> errors_;
};

// Stable: errors at the same place (several missing keys of one object) keep the order they were
// found in, which is the order of DESIGN.md.
void SortInDocumentOrder(const Json& root, std::vector<Error>* errors) {
  std::vector<std::pair<std::vector<std::size_t>, Error>> keyed;
  keyed.reserve(errors->size());
  for (Error& error : *errors) {
    keyed.emplace_back(DocumentPosition(root, error.path), std::move(error));
  }
  std::stable_sort(keyed.begin(), keyed.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  errors->clear();
  for (auto& [position, error] : keyed) errors->push_back(std::move(error));
}

}  // namespace

Result<SceneDesc> ParseScene(std::string_view json_text, const std::string& source_name) {
  try {
    Result<JsonDocument> document = ReadJson(json_text, source_name);
    if (!document.ok()) return document.errors();

    SceneDesc scene;
    SceneReader reader(source_name, document.value());
    const bool typed = reader.Read(&scene);
    std::vector<Error> errors = std::move(reader.errors());
    for (const Error& error : document->repeated_keys) errors.push_back(error);
    if (typed) {
      for (Error& error : CheckScene(scene, source_name, reader.context())) {
        errors.push_back(std::move(error));
      }
    }
    if (!errors.empty()) {
      SortInDocumentOrder(document->root, &errors);
      return errors;
    }
    return scene;
  } catch (const nlohmann::json::exception& e) {
    // Not expected: every access above checks the type first. Kept so that nothing escapes the API.
    return Error{ErrorCode::kSchema, source_name, "",
                 std::string("could not read the JSON: ") + e.what()};
  }
}

Result<SceneDesc> LoadSceneFile(const std::string& path) {
  const Result<std::string> text = ReadFileText(path, "scene file");
  if (!text.ok()) return text.errors();
  return ParseScene(text.value(), path);
}

}  // namespace tauwalk::scene
