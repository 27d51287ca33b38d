// Perception by visual invariants (Gillies & Dodgson sections 2.1-2.2, after Lee and Gibson).
//
// The eye sees each obstacle's image on a plane one unit in front of it, perpendicular to the
// direction of travel. A point at depth z ahead whose top is a vertical distance h below the eye
// projects to h' = h / z; the ground point at its base (a distance e below the eye) to g' = e / z.
// From two successive images of the same point the actor obtains, with a few divisions:
//   tau  = h' / (dh'/dt)          time-to-contact (= d / v at constant approach speed)
//   H/e  = 1 - h'/g'              height scaled by eye height
//   d/s  = tau / t_s              distance in steps
// and the lateral position scaled by eye height, x'/g' = x / e.
//
// Occlusion is not modelled: an obstacle within the field of view and range is perceived even when
// a taller one stands in front of it. The eye is above most of the clutter met on foot, and a
// walker passing a letter box sees what lies beyond it before reaching it, so the cost is at most a
// decision made a little earlier than a person would make it.
#pragma once

#include <optional>
#include <vector>

#include "tauwalk/core/id.h"
#include "tauwalk/core/vec.h"
#include "tauwalk/world/world.h"

namespace tauwalk::perception {

struct PerceptionConfig {
  double field_of_view_deg = 180.0;  // Full horizontal angle seen ahead. [deg] (0, 360]
  double range_m = 20.0;             // Farthest distance perceived. [m] (0, 1000]
};

// Where the eye is and where it is travelling.
struct Eye {
  Vec2 position = Vec2::Zero();  // Ground projection. [m] [world]
  double height = 1.6;           // e. [m] [> 0]
  Vec2 heading{1.0, 0.0};        // Unit direction of travel; the image plane faces it.
};

// The image of a point at depth z ahead: h' of a point at height `top` and g' of the ground below
// it.
struct Image {
  double h = 0.0;  // h' = (e - top) / z
  double g = 0.0;  // g' = e / z
};
// Nothing when the point is not in front of the eye.
std::optional<Image> Project(const Eye& eye, const Vec2& point, double top);

// tau = h'/(dh'/dt) from the images of one point at two updates `dt` apart. The rate is the
// difference quotient, paired with the earlier image: tau = dt * h'(t-dt) / (h'(t) - h'(t-dt)). For
// a constant approach this is exactly the current d / v (1/h' is linear in time), where pairing
// with the current image would overestimate tau by dt. Nothing (no contact) when the image is not
// growing.
std::optional<double> TauFromImages(double image_before, double image_now, double dt);

// What one obstacle looks like to the actor at one update.
struct Percept {
  ObstacleId obstacle;
  // The obstacle meets the corridor the feet walk (|lateral| <= corridor half width) ahead.
  bool in_path = false;
  // The near edge: the first point of the obstacle on the walking line (in the corridor), or, when
  // the obstacle lies beside the corridor, its point nearest to the walking line.
  Image near;
  double near_h_rate = 0.0;           // dh'/dt of the near edge. [1/s]
  std::optional<double> tau_s;        // tau of the near edge; nothing = no contact. [s]
  std::optional<double> tau_far_s;    // tau of the far edge (where the corridor leaves it). [s]
  double height_over_eye = 0.0;       // H/e
  double lateral_min_over_eye = 0.0;  // Leftmost/rightmost footprint offsets from the walking
  double lateral_max_over_eye = 0.0;  // line (left positive), over e.

  // d/s = tau / t_s: the distance in steps of normal step time t_s. Nothing without contact.
  std::optional<double> distance_in_steps(double step_time_s) const;
  // Depth along the walking direction in steps: (tau_far - tau_near) / t_s.
  std::optional<double> depth_in_steps(double step_time_s) const;
};

// Perceives one obstacle from two successive eye poses `dt` apart. `corridor_half_width` is how far
// either side of the walking line the feet reach. Nothing when the obstacle is outside the field of
// view or the range, or behind the eye.
std::optional<Percept> PerceiveObstacle(const world::Obstacle& obstacle, const Eye& before,
                                        const Eye& now, double dt, double corridor_half_width,
                                        const PerceptionConfig& config);

// Perceives every obstacle of the world in the field of view (of `set`: a walker whose route was
// planned around the planned obstacles looks out for the others only) and within `within_m` of
// the eye (negative: the perception range). `out` and `scratch` are caller-owned and reused across
// updates (cleared first); percepts come in obstacle-id order.
void PerceiveAll(const world::World& world, const Eye& before, const Eye& now, double dt,
                 double corridor_half_width, const PerceptionConfig& config,
                 std::vector<Percept>& out, std::vector<ObstacleId>& scratch,
                 world::ObstacleSet set = world::ObstacleSet::kAll, double within_m = -1.0);

}  // namespace tauwalk::perception
