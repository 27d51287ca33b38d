#include "tauwalk/io/metrics_json.h"

#include <cstddef>
#include <optional>
#include <utility>

#include "io/json_format.h"

namespace tauwalk::io {
namespace {

using internal::Json;
using internal::Number;
using internal::SummaryJson;

constexpr const char* kMetricsFormat = "tauwalk.metrics/1";

Json GaitJson(const eval::GaitFigures& gait) {
  Json json = Json::object();
  json["steps"] = gait.steps;
  json["distance_m"] = Number(gait.distance_m);
  json["walking_time_s"] = Number(gait.walking_time_s);
  json["speed_mps"] = Number(gait.speed_mps);
  json["cadence_steps_per_min"] = Number(gait.cadence_steps_per_min);
  json["step_length_median_m"] = Number(gait.step_length_median_m);
  json["step_length_min_m"] = Number(gait.step_length_min_m);
  json["step_length_max_m"] = Number(gait.step_length_max_m);
  json["step_width_median_m"] = Number(gait.step_width_median_m);
  json["stance_fraction"] = Number(gait.stance_fraction);
  json["double_support_fraction"] = Number(gait.double_support_fraction);
  return json;
}

// As in trace.json: a crossing with only one swing over the obstacle has null trail fields.
Json CrossingJson(const eval::CrossingFigures& crossing) {
  const bool has_trail = crossing.trail_step >= 0;
  Json json = Json::object();
  json["obstacle"] = crossing.obstacle_name;
  json["obstacle_height_m"] = Number(crossing.obstacle_height_m);
  json["lead_step"] = crossing.lead_step >= 0 ? Json(crossing.lead_step) : Json();
  json["trail_step"] = has_trail ? Json(crossing.trail_step) : Json();
  json["lead_fraction"] = Number(crossing.lead_fraction);
  json["trail_fraction"] = has_trail ? Number(crossing.trail_fraction) : Json();
  json["lead_clearance_m"] = Number(crossing.lead_clearance_m);
  json["trail_clearance_m"] = has_trail ? Number(crossing.trail_clearance_m) : Json();
  json["adjusted_steps_before"] = crossing.adjusted_steps_before;
  return json;
}

Json ContactJson(const eval::Contact& contact) {
  Json json = Json::object();
  json["obstacle"] = contact.obstacle_name;
  json["kind"] = eval::ContactKindName(contact.kind);
  json["t_s"] = Number(contact.t_s);
  json["depth_m"] = Number(contact.depth_m);
  return json;
}

Json LeadTrail(const eval::Summary& lead, const eval::Summary& trail) {
  Json json = Json::object();
  json["lead"] = SummaryJson(lead);
  json["trail"] = SummaryJson(trail);
  return json;
}

Json Optional(const std::optional<double>& x) { return x ? Number(*x) : Json(); }

Json PosedCrossingJson(const eval::PosedCrossing& crossing) {
  Json json = Json::object();
  json["obstacle"] = crossing.obstacle;
  json["obstacle_height_m"] = Number(crossing.obstacle_height_m);
  json["lead_clearance_m"] = Optional(crossing.lead_clearance_m);
  json["trail_clearance_m"] = Optional(crossing.trail_clearance_m);
  return json;
}

Json JointInsideJson(const eval::JointInside& inside) {
  Json json = Json::object();
  json["obstacle"] = inside.obstacle;
  json["joint"] = inside.joint;
  json["frame"] = inside.frame;
  json["t_s"] = Number(inside.t_s);
  json["depth_m"] = Number(inside.depth_m);
  return json;
}

// The figures of eval::AnimationMetrics, measured on the posed joints (animation_metrics.h).
Json AnimationJson(const eval::AnimationMetrics& a) {
  Json crossings = Json::array();
  for (const eval::PosedCrossing& c : a.crossings) crossings.push_back(PosedCrossingJson(c));
  Json inside = Json::array();
  for (const eval::JointInside& j : a.joints_inside) inside.push_back(JointInsideJson(j));

  Json contacts = Json::object();
  contacts["left"] = a.contacts_left;
  contacts["right"] = a.contacts_right;
  Json knee = Json::object();
  knee["swing_peak_deg"] = Number(a.knee_swing_peak_deg);
  knee["loading_peak_deg"] = Number(a.knee_loading_peak_deg);
  knee["min_deg"] = Number(a.knee_min_deg);
  knee["speed_max_deg_per_s"] = Number(a.knee_speed_max_deg_per_s);
  Json hip = Json::object();
  hip["flexion_max_deg"] = Number(a.hip_flexion_max_deg);
  hip["angle_min_deg"] = Number(a.hip_angle_min_deg);

  Json json = Json::object();
  json["frames"] = a.frames;
  json["fps"] = Number(a.fps);
  json["contacts"] = std::move(contacts);
  json["skate_mm"] = SummaryJson(a.skate_mm);
  json["normal_steps"] = a.normal_steps;
  json["knee"] = std::move(knee);
  json["hip"] = std::move(hip);
  json["ankle_toe_off_plantarflexion_deg"] = Number(a.ankle_toe_off_plantarflexion_deg);
  json["stance_fraction"] = Number(a.stance_fraction);
  json["double_support_fraction"] = Number(a.double_support_fraction);
  json["min_toe_clearance_m"] = Number(a.min_toe_clearance_m);
  json["crossings"] = std::move(crossings);
  json["clearances_m"] = LeadTrail(a.lead_clearance_m, a.trail_clearance_m);
  json["joints_inside"] = std::move(inside);
  return json;
}

// What the SteerBench collisions count, for a reader who compares them with SteerSuite's.
constexpr const char* kSteerBenchCounted =
    "collisions are the times the body disc (radius half the shoulder width) enters an obstacle "
    "the actor cannot step over (height at least obstacle_min_height_over_leg leg lengths) or "
    "another actor's body disc; obstacles the actor can step over are not counted";

Json Composite02WeightsJson() {
  Json json = Json::object();
  json["collisions"] = Number(eval::kComposite02CollisionWeight);
  json["time_s"] = Number(eval::kComposite02TimeWeight);
  json["kinetic_energy_sum"] = Number(eval::kComposite02EnergyWeight);
  json["acceleration_sum"] = Number(eval::kComposite02AccelerationWeight);
  return json;
}

Json SteerBenchCollisionJson(const eval::SteerBenchCollision& collision) {
  Json json = Json::object();
  json["kind"] = eval::SteerBenchCollisionKindName(collision.kind);
  json["with"] = collision.with;
  json["t_s"] = Number(collision.t_s);
  json["depth_m"] = Number(collision.depth_m);
  return json;
}

// The motion figures after time and distance, in the order of the format (an actor's reference
// path comes between).
void AddMotionScores(const eval::SteerBenchMotion& m, Json& json) {
  json["length_ratio"] = Number(m.length_ratio);
  json["effort_j_per_kg"] = Number(m.effort_j_per_kg);
  json["kinetic_energy_sum"] = Number(m.kinetic_energy_sum);
  json["acceleration_sum"] = Number(m.acceleration_sum);
  json["total_acceleration_mps"] = Number(m.total_acceleration_mps);
  json["speed_change_mps"] = Number(m.speed_change_mps);
  json["degrees_turned_deg"] = Number(m.degrees_turned_deg);
  json["composite02"] = Number(m.composite02);
}

Json SteerBenchActorJson(const eval::SteerBenchActorScore& a) {
  Json events = Json::array();
  for (const eval::SteerBenchCollision& c : a.collision_events) {
    events.push_back(SteerBenchCollisionJson(c));
  }
  Json json = Json::object();
  json["id"] = a.id;
  json["body_radius_m"] = Number(a.body_radius_m);
  json["collisions"] = a.collisions();
  json["obstacle_collisions"] = a.obstacle_collisions;
  json["actor_collisions"] = a.actor_collisions;
  json["time_s"] = Number(a.time_s);
  json["distance_m"] = Number(a.distance_m);
  json["reference"] = eval::ReferencePathName(a.reference);
  json["reference_length_m"] = Number(a.reference_length_m);
  AddMotionScores(a, json);
  json["collision_events"] = std::move(events);
  return json;
}

Json SteerBenchMeanJson(const eval::SteerBenchMean& m) {
  Json json = Json::object();
  json["actors"] = m.actors;
  json["collisions"] = Number(m.collisions);
  json["obstacle_collisions"] = Number(m.obstacle_collisions);
  json["actor_collisions"] = Number(m.actor_collisions);
  json["time_s"] = Number(m.time_s);
  json["distance_m"] = Number(m.distance_m);
  AddMotionScores(m, json);
  return json;
}

// The SteerBench-comparable scores (eval/steerbench.h): how they were counted, the run's mean, and
// per actor.
Json SteerBenchJson(const eval::SteerBenchScores& scores) {
  Json actors = Json::array();
  for (const eval::SteerBenchActorScore& a : scores.actors)
    actors.push_back(SteerBenchActorJson(a));
  Json json = Json::object();
  json["sample_rate_hz"] = Number(eval::kSteerBenchSampleRateHz);
  json["obstacle_min_height_over_leg"] = Number(scores.max_height_over_leg);
  json["counted"] = kSteerBenchCounted;
  json["composite02_weights"] = Composite02WeightsJson();
  json["mean"] = SteerBenchMeanJson(scores.mean);
  json["actors"] = std::move(actors);
  return json;
}

Json ActorJson(const eval::ActorMetrics& actor, const eval::AnimationMetrics* animation) {
  Json crossings = Json::array();
  for (const eval::CrossingFigures& crossing : actor.crossings) {
    crossings.push_back(CrossingJson(crossing));
  }
  Json contacts = Json::array();
  for (const eval::Contact& contact : actor.contacts) contacts.push_back(ContactJson(contact));

  Json json = Json::object();
  json["id"] = actor.id;
  json["reached_goal"] = actor.reached_goal;
  json["time_s"] = Number(actor.time_s);
  json["goal_distance_m"] = Number(actor.goal_distance_m);
  json["gait"] = GaitJson(actor.gait);
  json["step_overs"] = actor.step_overs;
  json["walk_arounds"] = actor.walk_arounds;
  json["crossings"] = std::move(crossings);
  json["crossing_fractions"] = LeadTrail(actor.lead_fraction, actor.trail_fraction);
  json["clearances_m"] = LeadTrail(actor.lead_clearance_m, actor.trail_clearance_m);
  json["normal_swing_min_clearance_m"] = Number(actor.normal_swing_min_clearance_m);
  json["walk_around_min_side_clearance_m"] = Number(actor.walk_around_min_side_clearance_m);
  json["contacts"] = std::move(contacts);
  if (animation != nullptr) json["animation"] = AnimationJson(*animation);
  return json;
}

}  // namespace

std::string MetricsToJson(const eval::RunMetrics& metrics,
                          const std::vector<std::optional<eval::AnimationMetrics>>& animation,
                          const eval::SteerBenchScores* steerbench) {
  Json actors = Json::array();
  for (std::size_t i = 0; i < metrics.actors.size(); ++i) {
    const bool posed = i < animation.size() && animation[i].has_value();
    actors.push_back(ActorJson(metrics.actors[i], posed ? &*animation[i] : nullptr));
  }

  Json json = Json::object();
  json["format"] = kMetricsFormat;
  json["actors_reached_goal"] = metrics.actors_reached_goal;
  json["step_overs"] = metrics.step_overs;
  json["walk_arounds"] = metrics.walk_arounds;
  json["contacts"] = metrics.contacts;
  json["crossing_fractions"] = LeadTrail(metrics.lead_fraction, metrics.trail_fraction);
  json["clearances_m"] = LeadTrail(metrics.lead_clearance_m, metrics.trail_clearance_m);
  json["actors"] = std::move(actors);
  if (steerbench != nullptr) json["steerbench"] = SteerBenchJson(*steerbench);
  return internal::Dump(json);
}

}  // namespace tauwalk::io
