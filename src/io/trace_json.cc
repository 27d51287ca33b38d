#include "tauwalk/io/trace_json.h"

#include <cstddef>

#include "io/json_format.h"

namespace tauwalk::io {
namespace {

using internal::Json;
using internal::Number;
using internal::Point;

constexpr const char* kTraceFormat = "tauwalk.trace/1";

// The scene's id string of an obstacle; null for an id the world does not hold (a bug upstream,
// but the trace should still be written and show it).
Json ObstacleName(const world::World& world, ObstacleId id) {
  if (!id.valid() || id.index() >= world.obstacles().size()) return nullptr;
  return world.obstacle(id).name;
}

Json BodyJson(const body::Body& body) {
  Json json = Json::object();
  json["height"] = Number(body.height);
  json["eye_height"] = Number(body.eye_height);
  json["leg_length"] = Number(body.leg_length);
  json["foot_length"] = Number(body.foot_length);
  json["shoulder_width"] = Number(body.shoulder_width);
  json["step_length"] = Number(body.step_length);
  json["step_time"] = Number(body.step_time);
  json["step_width"] = Number(body.step_width);
  json["speed"] = Number(body.speed);
  return json;
}

Json FootstepJson(const record::Footstep& step) {
  Json json = Json::object();
  json["foot"] = record::FootName(step.foot);
  json["lift_s"] = Number(step.lift_s);
  json["land_s"] = Number(step.land_s);
  json["from"] = Point(step.from);
  json["to"] = Point(step.to);
  json["apex_m"] = Number(step.apex_m);
  json["crossing"] = step.crossing;
  return json;
}

Json DecisionJson(const world::World& world, const record::Decision& decision) {
  Json json = Json::object();
  json["obstacle"] = ObstacleName(world, decision.obstacle);
  json["t_s"] = Number(decision.t_s);
  json["tau_s"] = Number(decision.tau_s);
  json["height_over_leg"] = Number(decision.height_over_leg);
  json["depth_over_step"] = Number(decision.depth_over_step);
  json["action"] = record::ActionName(decision.action);
  json["reason"] = decision.reason.str();
  return json;
}

// A measured crossing. The lead foot is read off the footstep the lead swing is, so the trace
// cannot contradict itself; a crossing with one swing over the obstacle has null trail fields.
Json CrossingJson(const world::World& world, const record::ActorRecord& actor,
                  const eval::CrossingFigures& crossing) {
  const int step_count = static_cast<int>(actor.footsteps.size());
  const bool has_lead = crossing.lead_step >= 0 && crossing.lead_step < step_count;
  const bool has_trail = crossing.trail_step >= 0;
  Json name = ObstacleName(world, crossing.obstacle);
  if (name.is_null() && !crossing.obstacle_name.empty()) name = crossing.obstacle_name;

  Json json = Json::object();
  json["obstacle"] = std::move(name);
  json["lead"] = has_lead ? Json(record::FootName(actor.footsteps[crossing.lead_step].foot)) : Json();
  json["lead_fraction"] = Number(crossing.lead_fraction);
  json["trail_fraction"] = has_trail ? Number(crossing.trail_fraction) : Json();
  json["lead_clearance_m"] = Number(crossing.lead_clearance_m);
  json["trail_clearance_m"] = has_trail ? Number(crossing.trail_clearance_m) : Json();
  json["lead_step"] = crossing.lead_step >= 0 ? Json(crossing.lead_step) : Json();
  json["trail_step"] = has_trail ? Json(crossing.trail_step) : Json();
  return json;
}

Json ActorJson(const world::World& world, const record::ActorRecord& actor,
               const eval::ActorMetrics* measured) {
  Json footsteps = Json::array();
  for (const record::Footstep& step : actor.footsteps) footsteps.push_back(FootstepJson(step));
  Json decisions = Json::array();
  for (const record::Decision& decision : actor.decisions) {
    decisions.push_back(DecisionJson(world, decision));
  }
  Json crossings = Json::array();
  if (measured != nullptr) {
    for (const eval::CrossingFigures& crossing : measured->crossings) {
      crossings.push_back(CrossingJson(world, actor, crossing));
    }
  }

  Json json = Json::object();
  json["id"] = actor.name;
  json["body"] = BodyJson(actor.body);
  json["reached_goal"] = actor.reached_goal;
  json["end_reason"] = record::EndReasonName(actor.end_reason);
  if (!actor.end_detail.empty()) json["end_detail"] = actor.end_detail;
  json["time_s"] = Number(actor.time_s);
  json["goal"] = Point(actor.goal);
  Json route = Json::array();
  for (const Vec2& corner : actor.route) route.push_back(Point(corner));
  json["route"] = std::move(route);
  json["footsteps"] = std::move(footsteps);
  json["decisions"] = std::move(decisions);
  json["crossings"] = std::move(crossings);
  return json;
}

}  // namespace

std::string TraceToJson(const world::World& world, const record::RunRecord& run,
                        const eval::RunMetrics& metrics) {
  Json actors = Json::array();
  for (std::size_t i = 0; i < run.actors.size(); ++i) {
    const record::ActorRecord& actor = run.actors[i];
    actors.push_back(ActorJson(world, actor, eval::FindActorMetrics(metrics, i, actor.name)));
  }
  Json json = Json::object();
  json["format"] = kTraceFormat;
  json["scene"] = run.scene_name;
  json["dt_s"] = Number(run.dt_s);
  json["actors"] = std::move(actors);
  return internal::Dump(json);
}

std::vector<std::optional<double>> BodyHeightsFromTraceJson(
    std::string_view trace_json, const std::vector<std::string>& actor_ids) {
  std::vector<std::optional<double>> heights(actor_ids.size());
  const nlohmann::json trace = nlohmann::json::parse(trace_json, nullptr, false);
  if (trace.is_discarded() || !trace.is_object() || !trace.contains("actors") ||
      !trace["actors"].is_array()) {
    return heights;
  }
  for (std::size_t i = 0; i < actor_ids.size(); ++i) {
    for (const nlohmann::json& actor : trace["actors"]) {
      if (!actor.is_object() || actor.value("id", std::string()) != actor_ids[i]) continue;
      if (actor.contains("body") && actor["body"].is_object() && actor["body"].contains("height") &&
          actor["body"]["height"].is_number()) {
        heights[i] = actor["body"]["height"].get<double>();
      }
      break;
    }
  }
  return heights;
}

}  // namespace tauwalk::io
