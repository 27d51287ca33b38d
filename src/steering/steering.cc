#include "tauwalk/steering/steering.h"

#include <algorithm>
#include <cmath>

namespace tauwalk::steering {
namespace {

// Headings are sampled this far apart. [deg]
constexpr double kHeadingStepDeg = 1.0;
// Extra room planned beyond the required clearance, so that the arc the root actually follows
// between two step headings (it turns gradually) does not cut inside it. [m]
constexpr double kPlanningSlackM = 0.05;
// Packed in a crowd, people pass walls and door frames as close as their shoulders let them (the
// outer lanes of a bottleneck hug its sides: Hoogendoorn & Daamen 2005): no side clearance beyond
// the planning slack, from the crowding at which people are packed in (SocialConfig::dense_crowding
// by default) on; less crowded, the clearance shrinks toward it. [m] [fraction]
constexpr double kCrowdSideClearanceM = 0.0;
constexpr double kSqueezedFromCrowding = 0.5;

}  // namespace

SteeringConfig InCrowd(const SteeringConfig& config, double crowding) {
  if (crowding <= 0.0) return config;
  SteeringConfig squeezed = config;
  const double c = std::min(crowding / kSqueezedFromCrowding, 1.0);
  squeezed.side_clearance_m = (1.0 - c) * config.side_clearance_m +
                              c * std::min(config.side_clearance_m, kCrowdSideClearanceM);
  return squeezed;
}

double RequiredClearance(const world::Obstacle& obstacle, const body::Body& body,
                         const SteeringConfig& config) {
  // Above the knee an obstacle meets the body: keep the protective zone from the body's side. Below
  // it only the feet meet it: keep the feet (half the step width plus half the foot) and a margin.
  if (obstacle.height >= body.knee_height) return body.half_width() + config.side_clearance_m;
  return 0.5 * body.step_width + 0.5 * body.foot_width + config.low_obstacle_margin_m;
}

bool PathIsClear(const world::World& world, std::span<const ObstacleId> avoid, const Vec2& position,
                 const Vec2& direction, double look_ahead_m, const body::Body& body,
                 const SteeringConfig& config) {
  for (const ObstacleId id : avoid) {
    const world::Obstacle& o = world.obstacle(id);
    const double distance_now = world::DistanceTo(o, position);
    // Already closer than planned (passing it): only require not getting closer.
    const double clearance =
        std::min(RequiredClearance(o, body, config) + kPlanningSlackM, distance_now - 1e-3);
    if (clearance <= 0.0) return false;
    const std::optional<world::Interval> strip =
        world::StripInterval(o, position, direction, clearance);
    if (strip && strip->hi > 0.0 && strip->lo < look_ahead_m) return false;
  }
  return true;
}

namespace {

// Turns from `current` toward a clear direction `turn` away, by at most the per-step limit. The
// heading reached must itself be clear; if it is not (the clear direction lies beyond a blocked
// one), the reachable clear heading nearest the wanted one is taken, and if there is none the
// walker has no way on.
Vec2 TurnToward(const world::World& world, std::span<const ObstacleId> avoid, const Vec2& position,
                const Vec2& current, double turn, double look_ahead_m, const body::Body& body,
                const SteeringConfig& config, bool* clear) {
  const double limit = DegToRad(config.max_turn_per_step_deg);
  const double wanted = std::clamp(turn, -limit, limit);
  const double step = DegToRad(kHeadingStepDeg);
  const int samples = static_cast<int>(std::ceil(2.0 * limit / step));
  for (int i = 0; i <= samples; ++i) {
    for (const int sign : {+1, -1}) {
      if (i == 0 && sign < 0) continue;
      const double candidate = wanted + sign * i * step;
      if (std::abs(candidate) > limit + 1e-9) continue;
      const Vec2 heading = RotateByYaw(current, candidate).normalized();
      if (PathIsClear(world, avoid, position, heading, look_ahead_m, body, config)) {
        if (clear != nullptr) *clear = true;
        return heading;
      }
    }
  }
  if (clear != nullptr) *clear = false;
  return current;
}

}  // namespace

Vec2 ChooseHeading(const world::World& world, std::span<const ObstacleId> avoid,
                   const Vec2& position, const Vec2& current_heading, const Vec2& target_direction,
                   double look_ahead_m, const body::Body& body, const SteeringConfig& config,
                   bool* clear, int* side) {
  const Vec2 target = target_direction.normalized();
  const double current_yaw = DirectionToYaw(current_heading);
  const double limit = DegToRad(config.max_turn_per_step_deg);
  const int samples = static_cast<int>(std::floor(config.max_deviation_deg / kHeadingStepDeg));
  const int committed = side != nullptr ? *side : 0;

  // The clear heading nearest the target: first among those reachable this step (so that turning
  // never sweeps the body across what it avoids), then among all. Within each, the committed side
  // of a detour first (a walker does not swap sides half way round), the smaller deviation first,
  // then the left.
  for (const bool reachable_only : {true, false}) {
    for (const bool committed_only : {true, false}) {
      if (committed_only && committed == 0) continue;
      for (int i = 0; i <= samples; ++i) {
        for (const int sign : {+1, -1}) {
          if (i == 0 && sign < 0) continue;
          if (committed_only && i > 0 && sign != committed) continue;
          const Vec2 candidate = RotateByYaw(target, DegToRad(sign * i * kHeadingStepDeg));
          const double turn = WrapAngle(DirectionToYaw(candidate) - current_yaw);
          if (reachable_only && std::abs(turn) > limit + 1e-9) continue;
          if (!PathIsClear(world, avoid, position, candidate, look_ahead_m, body, config)) {
            continue;
          }
          if (side != nullptr && i > 0 && committed == 0) *side = sign;
          return TurnToward(world, avoid, position, current_heading, turn, look_ahead_m, body,
                            config, clear);
        }
      }
    }
  }
  if (clear != nullptr) *clear = false;
  return current_heading;
}

std::optional<Vec2> KeepClearOfPlanned(const world::World& world, const Vec2& position,
                                       const Vec2& current, const Vec2& heading,
                                       double look_ahead_m, const body::Body& body,
                                       const SteeringConfig& route,
                                       std::vector<ObstacleId>& planned) {
  world.QueryDisc(position, look_ahead_m + body.half_width() + route.side_clearance_m + 1.0,
                  planned);
  std::erase_if(planned, [&](ObstacleId id) { return !world.obstacle(id).planned; });
  if (planned.empty()) return heading;
  if (PathIsClear(world, planned, position, heading, look_ahead_m, body, route)) return heading;
  bool clear = true;
  const Vec2 kept =
      ChooseHeading(world, planned, position, current, heading, look_ahead_m, body, route, &clear);
  if (clear) return kept;
  // Closer in than the route keeps (squeezed there by others): any heading the body fits by.
  SteeringConfig squeezed_config = route;
  squeezed_config.side_clearance_m = std::min(0.05, route.side_clearance_m);
  const Vec2 squeezed = ChooseHeading(world, planned, position, current, heading, look_ahead_m,
                                      body, squeezed_config, &clear);
  if (clear) return squeezed;
  // Squeezed in at a corner (a door's frame, with others all round): no straight way clears it
  // for long, but the next step may, and the one after turns on round it. The way checked is the
  // step, the closing step that may follow it, and the body's reach ahead of its pelvis (a path
  // is checked along its centre line and to its sides only).
  const double next_steps_m = 1.5 * body.step_length + body.half_width() + kPlanningSlackM;
  const Vec2 next_step =
      ChooseHeading(world, planned, position, current, heading,
                    std::min(look_ahead_m, next_steps_m), body, squeezed_config, &clear);
  if (clear) return next_step;
  return std::nullopt;
}

bool TargetIsBeyondTurn(double yaw, const Vec2& to_target, double step_length_m,
                        double max_turn_deg) {
  const double distance = to_target.norm();
  if (distance < 1e-6) return false;
  const double full = DegToRad(max_turn_deg);
  const double bearing =
      std::acos(std::clamp(to_target.dot(YawToDirection(yaw)) / distance, -1.0, 1.0));
  if (bearing <= full) return false;
  // Behind the walker (past a right angle), however far.
  if (bearing > kPi / 2) return true;
  // The circle a walk at normal steps turns on, each step turning the most it may: a target at
  // `bearing` lies inside it nearer than its chord 2 r sin(bearing).
  const double turning_radius = step_length_m / (2.0 * std::sin(0.5 * full));
  return distance < 2.0 * turning_radius * std::sin(bearing);
}

}  // namespace tauwalk::steering
