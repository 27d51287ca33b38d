// Walking around: local detours around obstacles that do not afford stepping over (the paper's
// section 4; Hackney & Cinelli 2013 for the lateral margin). This layer is reactive and separate
// from route planning around large, known obstacles.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "tauwalk/body/body.h"
#include "tauwalk/core/id.h"
#include "tauwalk/core/vec.h"
#include "tauwalk/world/world.h"

namespace tauwalk::steering {

struct SteeringConfig {
  // Kept between the body's side (half the shoulder width from the centre line) and an obstacle
  // walked around: the 0.30 m lateral protective zone of Hackney & Cinelli 2013. [m] [>= 0]
  double side_clearance_m = 0.30;
  // Largest change of heading from one step to the next. [deg] (0, 90]
  double max_turn_per_step_deg = 30.0;
  // Widest deviation from the direction of the target that is considered. [deg] (0, 180]
  double max_deviation_deg = 100.0;
  // A waypoint counts as visited within this distance. [m] (0, 10]
  double waypoint_radius_m = 0.5;
  // Kept between the feet and a low obstacle (below the knee) that is walked around. [m] [>= 0]
  double low_obstacle_margin_m = 0.10;
};

// What the steering stage remembers of one walker from one step to the next.
struct SteeringState {
  // The side of the detour under way around what it walks around (ChooseHeading's `side`):
  // +1 left, -1 right, 0 none.
  int detour_side = 0;
  // Among others (among_others.h): the way out being turned to, while it stays safe. [unit]
  std::optional<Vec2> way_out;
  double waiting_since_s = -1.0;  // When the present wait began; < 0 while walking. [s]

  // It walks on: the wait, and any way out, are over.
  void WalkOn() {
    waiting_since_s = -1.0;
    way_out.reset();
  }
};

// `config` for a walker among others, `crowding` (steering::Crowding) in [0, 1]: packed in, people
// brush past walls and posts; the side clearance shrinks with the crowding, to nothing beyond the
// planning slack once well packed.
SteeringConfig InCrowd(const SteeringConfig& config, double crowding);

// How far the walking line must stay from an obstacle: the body's side plus side_clearance_m for an
// obstacle above the knee, the feet plus low_obstacle_margin_m for one below it. [m]
double RequiredClearance(const world::Obstacle& obstacle, const body::Body& body,
                         const SteeringConfig& config);

// True when walking from `position` along the unit `direction` for `look_ahead_m` keeps the
// required clearance from every obstacle in `avoid` (or, for one already closer than that, does not
// get closer to it).
bool PathIsClear(const world::World& world, std::span<const ObstacleId> avoid, const Vec2& position,
                 const Vec2& direction, double look_ahead_m, const body::Body& body,
                 const SteeringConfig& config);

// Picks the heading for the coming step: the direction closest to `target_direction` whose path is
// clear (PathIsClear), preferring one reachable within max_turn_per_step_deg of `current_heading`,
// so that a turn never sweeps across what is avoided; otherwise it turns toward the nearest clear
// direction by at most that much. Ties go to the left (a positive yaw). `side`, if given, is the
// side of a detour under way (+1 left, -1 right, 0 none): that side is tried first, and a new
// detour's side is written back. `clear`, if given, says whether any direction within
// max_deviation_deg was clear; when none is, the current heading is kept.
Vec2 ChooseHeading(const world::World& world, std::span<const ObstacleId> avoid,
                   const Vec2& position, const Vec2& current_heading, const Vec2& target_direction,
                   double look_ahead_m, const body::Body& body, const SteeringConfig& config,
                   bool* clear = nullptr, int* side = nullptr);

// `heading`, or the nearest heading to it within `route.max_turn_per_step_deg` of `current` whose
// next `look_ahead_m` keep `route`'s clearance from the planned obstacles (those the route was
// planned around: the walk rounds the route's corners and turns for others, and must keep the
// route's clearance from them too), or failing that keep the body clear of them; none when no
// heading does. `planned` is caller-owned room, reused.
std::optional<Vec2> KeepClearOfPlanned(const world::World& world, const Vec2& position,
                                       const Vec2& current, const Vec2& heading,
                                       double look_ahead_m, const body::Body& body,
                                       const SteeringConfig& route,
                                       std::vector<ObstacleId>& planned);

// Whether a target `to_target` away, for a walker facing `yaw`, lies inside the circle its walk
// turns on at normal steps of `step_length_m`, each turning `max_turn_deg`: or behind it. People
// turn on the spot for such a target rather than walk a loop.
bool TargetIsBeyondTurn(double yaw, const Vec2& to_target, double step_length_m,
                        double max_turn_deg);

}  // namespace tauwalk::steering
