#include "io/json_format.h"

#include <cmath>

namespace tauwalk::io::internal {
namespace {

constexpr int kIndent = 2;

std::string Scalar(const Json& json) {
  return json.dump(-1, ' ', false, Json::error_handler_t::replace);
}

// A container written on one line: nothing inside it is an object, and any array inside holds
// only scalars.
bool IsFlat(const Json& json) {
  for (const Json& item : json) {
    if (item.is_object()) return false;
    if (item.is_array()) {
      for (const Json& inner : item) {
        if (inner.is_structured()) return false;
      }
    }
  }
  return true;
}

void WriteInline(const Json& json, std::string& out) {
  if (json.is_object()) {
    out += '{';
    bool first = true;
    for (const auto& [key, value] : json.items()) {
      if (!first) out += ", ";
      first = false;
      out += Scalar(Json(key));
      out += ": ";
      WriteInline(value, out);
    }
    out += '}';
  } else if (json.is_array()) {
    out += '[';
    bool first = true;
    for (const Json& item : json) {
      if (!first) out += ", ";
      first = false;
      WriteInline(item, out);
    }
    out += ']';
  } else {
    out += Scalar(json);
  }
}

void Write(const Json& json, int depth, std::string& out) {
  if (!json.is_structured() || json.empty() || IsFlat(json)) {
    WriteInline(json, out);
    return;
  }
  const std::string inner(static_cast<std::size_t>(kIndent * (depth + 1)), ' ');
  const std::string outer(static_cast<std::size_t>(kIndent * depth), ' ');
  const bool object = json.is_object();
  out += object ? "{\n" : "[\n";
  bool first = true;
  for (const auto& [key, value] : json.items()) {
    if (!first) out += ",\n";
    first = false;
    out += inner;
    if (object) {
      out += Scalar(Json(key));
      out += ": ";
    }
    Write(value, depth + 1, out);
  }
  out += '\n';
  out += outer;
  out += object ? '}' : ']';
}

}  // namespace

Json Number(double x) { return Json(Round6(x)); }

Json Point(const Vec2& p) { return Json::array({Round6(p.x()), Round6(p.y())}); }

Json SummaryJson(const eval::Summary& s) {
  Json json = Json::object();
  json["count"] = s.count;
  json["mean"] = Number(s.mean);
  json["min"] = Number(s.min);
  json["max"] = Number(s.max);
  return json;
}

std::string Dump(const Json& json) {
  std::string out;
  Write(json, 0, out);
  out += '\n';
  return out;
}

}  // namespace tauwalk::io::internal
