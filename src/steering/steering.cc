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

}  // namespace

double RequiredClearance(const world::Obstacle& obstacle, const body::Body& body,
                         const SteeringConfig& config) {
  // Above the knee an obstacle meets the body: keep the protective zone from the body's side. Below
  // it only the feet meet it: keep the feet (half the step width plus half the foot) and a margin.
  if (obstacle.height >= body.knee_height) return body.half_width() + config.side_clearance_m;
  return 0.5 * body.step_width + 0.5 * body.foot_width + config.low_obstacle_margin_m;
}

bool PathIsClear(const world::World& world, std::span<const ObstacleId> avoid,
                 const Vec2& position, const Vec2& direction, double look_ahead_m,
                 const body::Body& body, const SteeringConfig& config) {
  for (const ObstacleId id : avoid) {
    const world::Obstacle& o = world.obstacle(id);
    const double distance_now = world::DistanceTo(o, position);
    // Already closer than planned (passing it): only require not getting closer.
    const double clearance = std::min(RequiredClearance(o, body, config) + kPlanningSlackM,
                                      distance_now - 1e-3);
    if (clearance <= 0.0) return false;
    const std::optional<world::Interval> strip =
        world::StripInterval(o, position, direction, clearance);
    if (strip && strip->hi > 0.0 && strip->lo < look_ahead_m) return false;
  }
  return true;
}

Vec2 ChooseHeading(const world::World& world, std::span<const ObstacleId> avoid,
                   const Vec2& position, const Vec2& current_heading, const Vec2& target_direction,
                   double look_ahead_m, const body::Body& body, const SteeringConfig& config,
                   bool* clear) {
  const Vec2 target = target_direction.normalized();
  Vec2 chosen = current_heading;
  bool found = false;
  const int samples = static_cast<int>(std::floor(config.max_deviation_deg / kHeadingStepDeg));
  for (int i = 0; i <= samples && !found; ++i) {
    // 0, +1, -1, +2, -2 ...: the smallest deviation first, left (a positive yaw) on ties.
    for (const int sign : {+1, -1}) {
      if (i == 0 && sign < 0) continue;
      const Vec2 candidate = RotateByYaw(target, DegToRad(sign * i * kHeadingStepDeg));
      if (PathIsClear(world, avoid, position, candidate, look_ahead_m, body, config)) {
        chosen = candidate;
        found = true;
        break;
      }
    }
  }
  if (clear != nullptr) *clear = found;
  // Turn toward it by at most the per-step limit.
  const double turn = WrapAngle(DirectionToYaw(chosen) - DirectionToYaw(current_heading));
  const double limit = DegToRad(config.max_turn_per_step_deg);
  return RotateByYaw(current_heading, std::clamp(turn, -limit, limit)).normalized();
}

}  // namespace tauwalk::steering
