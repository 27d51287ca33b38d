#include "tauwalk/io/metrics_json.h"

#include <cmath>
#include <cstddef>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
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

Json AreaFiguresJson(const eval::AreaFigures& f) {
  Json json = Json::object();
  json["density_per_m2"] = Number(f.density_per_m2);
  json["speed_mps"] = Number(f.speed_mps);
  json["specific_flow_per_m_s"] = Number(f.specific_flow);
  return json;
}

// The crowd's measured figures (eval/crowd_measures.h); the crossing times stay out (they are in
// trajectories.csv, for whoever wants another window).
Json CrowdJson(const eval::CrowdMeasures& crowd) {
  Json lines = Json::array();
  for (const eval::LineFlow& l : crowd.lines) {
    Json json = Json::object();
    json["id"] = l.id;
    json["length_m"] = Number(l.length_m);
    json["crossings"] = l.crossings;
    json["crossings_back"] = l.crossings_back;
    json["first_s"] = l.times_s.empty() ? Json() : Number(l.times_s.front());
    json["last_s"] = l.times_s.empty() ? Json() : Number(l.times_s.back());
    json["flow_per_s"] = Number(l.flow_per_s);
    json["steady_from_s"] = Number(l.steady_from_s);
    json["steady_to_s"] = Number(l.steady_to_s);
    json["steady_flow_per_s"] = Number(l.steady_flow_per_s);
    json["steady_specific_flow_per_m_s"] = Number(l.steady_specific_flow);
    lines.push_back(std::move(json));
  }
  Json areas = Json::array();
  for (const eval::AreaMeasure& a : crowd.areas) {
    Json json = Json::object();
    json["id"] = a.id;
    json["area_m2"] = Number(a.area_m2);
    json["steady_from_s"] = Number(a.steady_from_s);
    json["steady_to_s"] = Number(a.steady_to_s);
    json["frames"] = a.frames;
    json["classic"] = AreaFiguresJson(a.classic);
    json["voronoi"] = AreaFiguresJson(a.voronoi);
    json["lane_order"] = Number(a.lane_order);
    json["lane_order_mixed"] = Number(a.lane_order_mixed);
    areas.push_back(std::move(json));
  }
  Json json = Json::object();
  json["sample_rate_hz"] = Number(crowd.rate_hz);
  json["steady_share"] = Number(crowd.steady_share);
  json["lines"] = std::move(lines);
  json["areas"] = std::move(areas);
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
                          const eval::SteerBenchScores* steerbench,
                          const eval::CrowdMeasures* crowd) {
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
  if (crowd != nullptr) json["crowd"] = CrowdJson(*crowd);
  return internal::Dump(json);
}

namespace {

// Reads a parsed metrics.json, collecting an error (with its JSON path) for every key that is
// missing or of another type; what is wrong reads as 0 so that the walk goes on.
class MetricsReader {
 public:
  explicit MetricsReader(std::string file) : file_(std::move(file)) {}

  const std::vector<Error>& errors() const { return errors_; }

  // The member `key` of `object` at `path`, or nullptr (after an error) when it is missing.
  const nlohmann::json* Member(const nlohmann::json& object, const std::string& path,
                               const char* key) {
    if (object.is_object()) {
      const auto it = object.find(key);
      if (it != object.end()) return &*it;
    }
    Fail(path + "/" + key, "expected a key \"" + std::string(key) + "\"");
    return nullptr;
  }

  // A number; null (a value that was not finite) reads as NaN.
  double Number(const nlohmann::json& object, const std::string& path, const char* key) {
    const nlohmann::json* v = Member(object, path, key);
    if (v == nullptr) return 0.0;
    if (v->is_null()) return std::numeric_limits<double>::quiet_NaN();
    if (!v->is_number()) {
      Fail(path + "/" + key, "expected a number");
      return 0.0;
    }
    return v->get<double>();
  }

  // A whole number; null reads as `if_null`.
  int Int(const nlohmann::json& object, const std::string& path, const char* key,
          int if_null = 0) {
    const nlohmann::json* v = Member(object, path, key);
    if (v == nullptr) return 0;
    if (v->is_null()) return if_null;
    if (!v->is_number_integer()) {
      Fail(path + "/" + key, "expected a whole number");
      return 0;
    }
    return v->get<int>();
  }

  bool Bool(const nlohmann::json& object, const std::string& path, const char* key) {
    const nlohmann::json* v = Member(object, path, key);
    if (v == nullptr) return false;
    if (!v->is_boolean()) {
      Fail(path + "/" + key, "expected true or false");
      return false;
    }
    return v->get<bool>();
  }

  std::string String(const nlohmann::json& object, const std::string& path, const char* key) {
    const nlohmann::json* v = Member(object, path, key);
    if (v == nullptr) return {};
    if (!v->is_string()) {
      Fail(path + "/" + key, "expected a string");
      return {};
    }
    return v->get<std::string>();
  }

  // An object member; an empty object (after an error) when it is missing or not an object.
  const nlohmann::json& Object(const nlohmann::json& object, const std::string& path,
                               const char* key) {
    const nlohmann::json* v = Member(object, path, key);
    if (v != nullptr && v->is_object()) return *v;
    if (v != nullptr) Fail(path + "/" + key, "expected an object");
    return empty_object_;
  }

  // An array member; an empty array (after an error) when it is missing or not an array.
  const nlohmann::json& Array(const nlohmann::json& object, const std::string& path,
                              const char* key) {
    const nlohmann::json* v = Member(object, path, key);
    if (v != nullptr && v->is_array()) return *v;
    if (v != nullptr) Fail(path + "/" + key, "expected an array");
    return empty_array_;
  }

  eval::Summary Summary(const nlohmann::json& object, const std::string& path, const char* key) {
    const nlohmann::json& s = Object(object, path, key);
    const std::string at = path + "/" + key;
    return {Int(s, at, "count"), Number(s, at, "mean"), Number(s, at, "min"),
            Number(s, at, "max")};
  }

  void Fail(std::string path, std::string message) {
    errors_.push_back({ErrorCode::kSchema, file_, std::move(path), std::move(message)});
  }

 private:
  std::string file_;
  std::vector<Error> errors_;
  const nlohmann::json empty_object_ = nlohmann::json::object();
  const nlohmann::json empty_array_ = nlohmann::json::array();
};

eval::GaitFigures ReadGait(MetricsReader& r, const nlohmann::json& j, const std::string& at) {
  eval::GaitFigures g;
  g.steps = r.Int(j, at, "steps");
  g.distance_m = r.Number(j, at, "distance_m");
  g.walking_time_s = r.Number(j, at, "walking_time_s");
  g.speed_mps = r.Number(j, at, "speed_mps");
  g.cadence_steps_per_min = r.Number(j, at, "cadence_steps_per_min");
  g.step_length_median_m = r.Number(j, at, "step_length_median_m");
  g.step_length_min_m = r.Number(j, at, "step_length_min_m");
  g.step_length_max_m = r.Number(j, at, "step_length_max_m");
  g.step_width_median_m = r.Number(j, at, "step_width_median_m");
  g.stance_fraction = r.Number(j, at, "stance_fraction");
  g.double_support_fraction = r.Number(j, at, "double_support_fraction");
  return g;
}

eval::CrossingFigures ReadCrossing(MetricsReader& r, const nlohmann::json& j,
                                   const std::string& at) {
  eval::CrossingFigures c;
  c.obstacle_name = r.String(j, at, "obstacle");
  c.obstacle_height_m = r.Number(j, at, "obstacle_height_m");
  c.lead_step = r.Int(j, at, "lead_step", -1);
  c.trail_step = r.Int(j, at, "trail_step", -1);
  const bool has_trail = c.trail_step >= 0;
  c.lead_fraction = r.Number(j, at, "lead_fraction");
  c.lead_clearance_m = r.Number(j, at, "lead_clearance_m");
  // Null trail fields (no trail swing) are 0, as in eval::CrossingFigures.
  const double trail_fraction = r.Number(j, at, "trail_fraction");
  const double trail_clearance = r.Number(j, at, "trail_clearance_m");
  c.trail_fraction = has_trail ? trail_fraction : 0.0;
  c.trail_clearance_m = has_trail ? trail_clearance : 0.0;
  const nlohmann::json& adjusted = r.Array(j, at, "adjusted_steps_before");
  for (std::size_t i = 0; i < adjusted.size(); ++i) {
    if (adjusted[i].is_number_integer()) {
      c.adjusted_steps_before.push_back(adjusted[i].get<int>());
    } else {
      r.Fail(at + "/adjusted_steps_before/" + std::to_string(i), "expected a whole number");
    }
  }
  return c;
}

eval::Contact ReadContact(MetricsReader& r, const nlohmann::json& j, const std::string& at) {
  eval::Contact c;
  c.obstacle_name = r.String(j, at, "obstacle");
  const std::string kind = r.String(j, at, "kind");
  bool known = false;
  for (const eval::ContactKind k : {eval::ContactKind::kFootOnObstacle,
                                    eval::ContactKind::kSwingThrough, eval::ContactKind::kBody}) {
    if (kind == eval::ContactKindName(k)) {
      c.kind = k;
      known = true;
    }
  }
  if (!known) r.Fail(at + "/kind", "expected \"foot_on_obstacle\", \"swing_through\" or \"body\"");
  c.t_s = r.Number(j, at, "t_s");
  c.depth_m = r.Number(j, at, "depth_m");
  return c;
}

std::optional<double> OptionalNumber(MetricsReader& r, const nlohmann::json& j,
                                     const std::string& at, const char* key) {
  const double x = r.Number(j, at, key);
  if (std::isnan(x)) return std::nullopt;
  return x;
}

eval::AnimationMetrics ReadAnimation(MetricsReader& r, const nlohmann::json& j,
                                     const std::string& at) {
  eval::AnimationMetrics a;
  a.frames = r.Int(j, at, "frames");
  a.fps = r.Number(j, at, "fps");
  const nlohmann::json& contacts = r.Object(j, at, "contacts");
  a.contacts_left = r.Int(contacts, at + "/contacts", "left");
  a.contacts_right = r.Int(contacts, at + "/contacts", "right");
  a.skate_mm = r.Summary(j, at, "skate_mm");
  a.normal_steps = r.Int(j, at, "normal_steps");
  const nlohmann::json& knee = r.Object(j, at, "knee");
  a.knee_swing_peak_deg = r.Number(knee, at + "/knee", "swing_peak_deg");
  a.knee_loading_peak_deg = r.Number(knee, at + "/knee", "loading_peak_deg");
  a.knee_min_deg = r.Number(knee, at + "/knee", "min_deg");
  a.knee_speed_max_deg_per_s = r.Number(knee, at + "/knee", "speed_max_deg_per_s");
  const nlohmann::json& hip = r.Object(j, at, "hip");
  a.hip_flexion_max_deg = r.Number(hip, at + "/hip", "flexion_max_deg");
  a.hip_angle_min_deg = r.Number(hip, at + "/hip", "angle_min_deg");
  a.ankle_toe_off_plantarflexion_deg = r.Number(j, at, "ankle_toe_off_plantarflexion_deg");
  a.stance_fraction = r.Number(j, at, "stance_fraction");
  a.double_support_fraction = r.Number(j, at, "double_support_fraction");
  a.min_toe_clearance_m = r.Number(j, at, "min_toe_clearance_m");
  const nlohmann::json& crossings = r.Array(j, at, "crossings");
  for (std::size_t i = 0; i < crossings.size(); ++i) {
    const std::string c_at = at + "/crossings/" + std::to_string(i);
    eval::PosedCrossing c;
    c.obstacle = r.String(crossings[i], c_at, "obstacle");
    c.obstacle_height_m = r.Number(crossings[i], c_at, "obstacle_height_m");
    c.lead_clearance_m = OptionalNumber(r, crossings[i], c_at, "lead_clearance_m");
    c.trail_clearance_m = OptionalNumber(r, crossings[i], c_at, "trail_clearance_m");
    a.crossings.push_back(std::move(c));
  }
  const nlohmann::json& clearances = r.Object(j, at, "clearances_m");
  a.lead_clearance_m = r.Summary(clearances, at + "/clearances_m", "lead");
  a.trail_clearance_m = r.Summary(clearances, at + "/clearances_m", "trail");
  const nlohmann::json& inside = r.Array(j, at, "joints_inside");
  for (std::size_t i = 0; i < inside.size(); ++i) {
    const std::string i_at = at + "/joints_inside/" + std::to_string(i);
    eval::JointInside e;
    e.obstacle = r.String(inside[i], i_at, "obstacle");
    e.joint = r.String(inside[i], i_at, "joint");
    e.frame = r.Int(inside[i], i_at, "frame");
    e.t_s = r.Number(inside[i], i_at, "t_s");
    e.depth_m = r.Number(inside[i], i_at, "depth_m");
    a.joints_inside.push_back(std::move(e));
  }
  return a;
}

eval::ActorMetrics ReadActor(MetricsReader& r, const nlohmann::json& j, const std::string& at) {
  eval::ActorMetrics a;
  a.id = r.String(j, at, "id");
  a.reached_goal = r.Bool(j, at, "reached_goal");
  a.time_s = r.Number(j, at, "time_s");
  a.goal_distance_m = r.Number(j, at, "goal_distance_m");
  a.gait = ReadGait(r, r.Object(j, at, "gait"), at + "/gait");
  a.step_overs = r.Int(j, at, "step_overs");
  a.walk_arounds = r.Int(j, at, "walk_arounds");
  const nlohmann::json& crossings = r.Array(j, at, "crossings");
  for (std::size_t i = 0; i < crossings.size(); ++i) {
    a.crossings.push_back(ReadCrossing(r, crossings[i], at + "/crossings/" + std::to_string(i)));
  }
  const nlohmann::json& fractions = r.Object(j, at, "crossing_fractions");
  a.lead_fraction = r.Summary(fractions, at + "/crossing_fractions", "lead");
  a.trail_fraction = r.Summary(fractions, at + "/crossing_fractions", "trail");
  const nlohmann::json& clearances = r.Object(j, at, "clearances_m");
  a.lead_clearance_m = r.Summary(clearances, at + "/clearances_m", "lead");
  a.trail_clearance_m = r.Summary(clearances, at + "/clearances_m", "trail");
  a.normal_swing_min_clearance_m = r.Number(j, at, "normal_swing_min_clearance_m");
  a.walk_around_min_side_clearance_m = r.Number(j, at, "walk_around_min_side_clearance_m");
  const nlohmann::json& contacts = r.Array(j, at, "contacts");
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    a.contacts.push_back(ReadContact(r, contacts[i], at + "/contacts/" + std::to_string(i)));
  }
  return a;
}

}  // namespace

Result<MetricsDocument> MetricsFromJson(std::string_view text, const std::string& file) {
  const nlohmann::json json = nlohmann::json::parse(text, nullptr, false);
  if (json.is_discarded() || !json.is_object()) {
    return Error{ErrorCode::kSyntax, file, "", "not valid JSON"};
  }
  if (json.value("format", std::string()) != kMetricsFormat || !json.contains("actors") ||
      !json["actors"].is_array()) {
    return Error{ErrorCode::kSchema, file, "",
                 std::string("expected a ") + kMetricsFormat + " file with an \"actors\" list"};
  }
  MetricsReader r(file);
  MetricsDocument doc;
  const nlohmann::json& actors = json["actors"];
  for (std::size_t i = 0; i < actors.size(); ++i) {
    const std::string at = "/actors/" + std::to_string(i);
    doc.metrics.actors.push_back(ReadActor(r, actors[i], at));
    if (actors[i].is_object() && actors[i].contains("animation")) {
      doc.animation.resize(i + 1);
      doc.animation[i] = ReadAnimation(r, r.Object(actors[i], at, "animation"), at + "/animation");
    }
  }
  doc.animation.resize(doc.metrics.actors.size());
  doc.metrics.actors_reached_goal = r.Int(json, "", "actors_reached_goal");
  doc.metrics.step_overs = r.Int(json, "", "step_overs");
  doc.metrics.walk_arounds = r.Int(json, "", "walk_arounds");
  doc.metrics.contacts = r.Int(json, "", "contacts");
  const nlohmann::json& fractions = r.Object(json, "", "crossing_fractions");
  doc.metrics.lead_fraction = r.Summary(fractions, "/crossing_fractions", "lead");
  doc.metrics.trail_fraction = r.Summary(fractions, "/crossing_fractions", "trail");
  const nlohmann::json& clearances = r.Object(json, "", "clearances_m");
  doc.metrics.lead_clearance_m = r.Summary(clearances, "/clearances_m", "lead");
  doc.metrics.trail_clearance_m = r.Summary(clearances, "/clearances_m", "trail");
  if (!r.errors().empty()) return r.errors();
  return doc;
}

}  // namespace tauwalk::io
