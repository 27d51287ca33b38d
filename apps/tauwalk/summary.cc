#include "summary.h"

#include <fmt/core.h>

#include <algorithm>
#include <iterator>

#include "scene_input.h"

namespace tauwalk::cli {
namespace {

std::string ObstacleName(const world::World& world, ObstacleId id) {
  if (!id.valid() || id.index() >= world.obstacles().size()) return "?";
  return world.obstacle(id).name;
}

// "can, hose": the obstacles decided on with `action`, each once, in the order first decided.
std::string DecidedNames(const world::World& world, const record::ActorRecord& actor,
                         record::Action action) {
  std::vector<std::string> names;
  for (const record::Decision& decision : actor.decisions) {
    if (decision.action != action) continue;
    std::string name = ObstacleName(world, decision.obstacle);
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  }
  std::string out;
  for (const std::string& name : names) out += (out.empty() ? "" : ", ") + name;
  return out;
}

const eval::ActorMetrics* FindMetrics(const eval::RunMetrics& metrics, const std::string& id) {
  for (const eval::ActorMetrics& actor : metrics.actors) {
    if (actor.id == id) return &actor;
  }
  return nullptr;
}

void AppendDecisions(const world::World& world, const record::ActorRecord& actor, int count,
                     record::Action action, const char* label, std::string& out) {
  const std::string names = DecidedNames(world, actor, action);
  out += fmt::format("  {}: {}{}\n", label, count, names.empty() ? "" : " (" + names + ")");
}

void AppendCrossings(const eval::ActorMetrics& measured, std::string& out) {
  if (measured.crossings.empty()) return;
  std::size_t width = 0;
  for (const eval::CrossingFigures& c : measured.crossings) {
    width = std::max(width, c.obstacle_name.size());
  }
  out += "  crossings (lead / trail):\n";
  for (const eval::CrossingFigures& c : measured.crossings) {
    const bool trail = c.trail_step >= 0;
    out += fmt::format(
        "    {:<{}}  at {:.2f} / {}  of the swing, clearance {:.3f} / {} m\n", c.obstacle_name,
        width, c.lead_fraction, trail ? fmt::format("{:.2f}", c.trail_fraction) : std::string("-"),
        c.lead_clearance_m, trail ? fmt::format("{:.3f}", c.trail_clearance_m) : std::string("-"));
  }
}

void AppendContacts(const eval::ActorMetrics& measured, std::string& out) {
  out += fmt::format("  contacts: {}\n", measured.contacts.size());
  for (const eval::Contact& contact : measured.contacts) {
    out += fmt::format("    {} with {} at {:.2f} s, {:.3f} m deep\n",
                       eval::ContactKindName(contact.kind), contact.obstacle_name, contact.t_s,
                       contact.depth_m);
  }
}

void AppendActor(const world::World& world, const record::ActorRecord& actor,
                 const eval::ActorMetrics* measured, std::string& out) {
  if (actor.reached_goal) {
    out += fmt::format("{}: reached its goal at {:.2f} s\n", actor.name, actor.time_s);
  } else {
    out += fmt::format("{}: did not reach its goal ({}), stopped at {:.2f} s", actor.name,
                       record::EndReasonName(actor.end_reason), actor.time_s);
    out += measured != nullptr ? fmt::format(", {:.2f} m short", measured->goal_distance_m)
                               : std::string();
    out += actor.end_detail.empty() ? std::string("\n") : ": " + actor.end_detail + "\n";
  }
  if (measured == nullptr) {
    out += "  (no metrics)\n";
    return;
  }
  const eval::GaitFigures& gait = measured->gait;
  out += fmt::format(
      "  {} steps, {:.2f} m at {:.2f} m/s, cadence {:.1f} steps/min, step {:.2f} m\n", gait.steps,
      gait.distance_m, gait.speed_mps, gait.cadence_steps_per_min, gait.step_length_median_m);
  AppendDecisions(world, actor, measured->step_overs, record::Action::kStepOver, "step-overs", out);
  AppendDecisions(world, actor, measured->walk_arounds, record::Action::kWalkAround, "walk-arounds",
                  out);
  AppendCrossings(*measured, out);
  AppendContacts(*measured, out);
}

}  // namespace

std::string FormatRunSummary(const scene::SceneDesc& scene, const world::World& world,
                             const record::RunRecord& run, const eval::RunMetrics& metrics) {
  std::string out = fmt::format("scene {} ({})\n", scene.name, DescribeCounts(scene));
  for (const record::ActorRecord& actor : run.actors) {
    AppendActor(world, actor, FindMetrics(metrics, actor.name), out);
  }
  out += fmt::format("{} of {} reached their goal; {} step-overs, {} walk-arounds, {} contacts\n",
                     metrics.actors_reached_goal, run.actors.size(), metrics.step_overs,
                     metrics.walk_arounds, metrics.contacts);
  return out;
}

std::string FormatWrittenFiles(const std::vector<std::string>& paths) {
  std::string out = "files:\n";
  for (const std::string& path : paths) out += "  " + path + "\n";
  return out;
}

}  // namespace tauwalk::cli
