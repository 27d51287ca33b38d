// Walking around: local detours around obstacles that do not afford stepping over (the paper's
// section 4; Hackney & Cinelli 2013 for the lateral margin). This layer is reactive and separate from
// route planning around large, known obstacles.
#pragma once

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
  // Start deviating for an obstacle whose tau falls below this: a few seconds ahead (Hackney &
  // Cinelli's 3.8 m zone is 2.8 s at 1.35 m/s). [s] (0, 20]
  double onset_tau_s = 3.0;
  // Largest change of heading from one step to the next. [deg] (0, 90]
  double max_turn_per_step_deg = 30.0;
  // Widest deviation from the direction of the target that is considered. [deg] (0, 180]
  double max_deviation_deg = 100.0;
  // A waypoint counts as visited within this distance. [m] (0, 10]
  double waypoint_radius_m = 0.5;
};

// What the steering layer needs to know about one obstacle to avoid.
struct Avoid {
  ObstacleId obstacle;
};

// Picks the heading for the coming step: the direction closest to `target_direction` along which
// the body, for `look_ahead_m`, keeps `side_clearance_m` from every obstacle in `avoid`, turned
// toward by at most max_turn_per_step_deg from `current_heading`. Ties go to the smaller deviation,
// then to the left. Returns the unit heading.
Vec2 ChooseHeading(const world::World& world, std::span<const ObstacleId> avoid,
                   const Vec2& position, const Vec2& current_heading, const Vec2& target_direction,
                   double look_ahead_m, const body::Body& body, const SteeringConfig& config);

}  // namespace tauwalk::steering
