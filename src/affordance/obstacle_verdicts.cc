#include "tauwalk/affordance/obstacle_verdicts.h"

namespace tauwalk::affordance {
namespace {

// Room for the obstacles being stepped over or walked around at once: they come a few at a time.
constexpr std::size_t kAtOnceReserved = 8;

}  // namespace

ObstacleVerdicts::ObstacleVerdicts(std::size_t obstacles) : verdicts_(obstacles, kUndecided) {
  step_over_.reserve(kAtOnceReserved);
  walk_around_.reserve(kAtOnceReserved);
}

void ObstacleVerdicts::Decide(std::span<const perception::Percept> percepts,
                              const body::Body& body, const BodyLimits& limits,
                              const AffordanceConfig& config, double t_s,
                              std::vector<record::Decision>& decisions) {
  const double corridor = limits.body_corridor_half_m / body.eye_height;
  for (const perception::Percept& p : percepts) {
    if (verdicts_[p.obstacle.index()] != kUndecided || !p.tau_s) continue;
    if (*p.tau_s >= config.decision_tau_s) continue;
    // Above the knee an obstacle is in the way when it meets the body's corridor (its side plus the
    // clearance kept); below the knee only when it meets the feet's. All read off body-scaled image
    // quantities: H/e and lateral offsets over e.
    const bool above_knee = p.height_over_eye * body.eye_height >= body.knee_height;
    const bool in_the_way =
        above_knee ? (p.lateral_max_over_eye >= -corridor && p.lateral_min_over_eye <= corridor)
                   : p.in_path;
    if (!in_the_way) continue;
    const Verdict v = affordance::Decide(p, body, config, limits.max_depth_in_steps);
    record::Decision& d = decisions.emplace_back();
    d.obstacle = p.obstacle;
    d.t_s = t_s;
    d.tau_s = *p.tau_s;
    d.height_over_eye = p.height_over_eye;
    d.height_over_leg = v.height_over_leg;
    d.depth_over_step = v.depth_in_steps;
    d.action = v.action;
    d.reason = v.reason;
    Note(p.obstacle, v.action);
  }
}

void ObstacleVerdicts::WalkAroundInstead(const world::Obstacle& obstacle, const body::Body& body,
                                         double t_s, std::string_view why,
                                         std::vector<record::Decision>& decisions) {
  std::erase(step_over_, obstacle.id);
  Note(obstacle.id, record::Action::kWalkAround);
  record::Decision& d = decisions.emplace_back();
  d.obstacle = obstacle.id;
  d.t_s = t_s;
  d.height_over_eye = obstacle.height / body.eye_height;
  d.height_over_leg = obstacle.height / body.leg_length;
  d.action = record::Action::kWalkAround;
  d.reason = why;
}

void ObstacleVerdicts::Note(ObstacleId obstacle, record::Action action) {
  verdicts_[obstacle.index()] = static_cast<std::uint8_t>(action);
  (action == record::Action::kStepOver ? step_over_ : walk_around_).push_back(obstacle);
}

}  // namespace tauwalk::affordance
