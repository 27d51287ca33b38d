// Runtime obstacles and the exact footprint geometry every module shares (containment, distance,
// chords along a walking line). Boxes are yawed rectangles, cylinders are discs; both are extruded
// from the ground to `height`.
#pragma once

#include <optional>
#include <string>

#include "tauwalk/core/id.h"
#include "tauwalk/core/vec.h"
#include "tauwalk/scene/scene_desc.h"

namespace tauwalk::world {

struct Interval {
  double lo = 0.0;
  double hi = 0.0;
  double length() const { return hi - lo; }
  double mid() const { return 0.5 * (lo + hi); }
};

// Fields marked (boxes) or (cylinders) are 0 for the other shape.
struct Obstacle {
  ObstacleId id;
  std::string name;  // The scene's id string.
  scene::Shape shape = scene::Shape::kBox;
  Vec2 center = Vec2::Zero();        // [m] [world]
  Vec2 half_extents = Vec2::Zero();  // Box half sizes in its own frame. [m] (boxes)
  double radius = 0.0;               // [m] (cylinders)
  double height = 0.0;               // Top above the ground. [m]
  double yaw = 0.0;                  // [rad] (boxes)
  bool planned = false;              // Known to the route planner in advance.

  // Into the obstacle's frame (box axes), relative to its centre.
  Vec2 ToLocal(const Vec2& world_point) const { return RotateByYaw(world_point - center, -yaw); }
  // Radius of a disc that holds the whole footprint. [m]
  double BoundingRadius() const;
};

// The runtime obstacle for a validated description: yaw converted to radians, `planned` from
// desc.planned or, when unset, the DESIGN.md default (both footprint extents >= 1 m; a cylinder's
// extents are its diameter).
Obstacle MakeObstacle(const scene::ObstacleDesc& desc, ObstacleId id);

// In the functions below, boundaries belong to the footprint (closed sets), `dir` must be finite
// and non-zero, and t is the line parameter of origin + t * dir (a distance in metres when dir is
// unit length). Lateral offsets are always in metres.

// True when `p` lies within the footprint grown by `pad` (a rounded box for boxes). [m] [>= 0]
bool Contains(const Obstacle& o, const Vec2& p, double pad = 0.0);

// Horizontal distance from `p` to the footprint; 0 inside. [m]
double DistanceTo(const Obstacle& o, const Vec2& p);

// How far `p` lies inside the footprint: the distance to its nearest edge; 0 outside. [m]
double DepthInside(const Obstacle& o, const Vec2& p);

// The point of the footprint nearest to `p` (p itself when inside).
Vec2 ClosestPoint(const Obstacle& o, const Vec2& p);

// Where the line origin + t * dir runs inside the footprint grown by `pad` ([m] [>= 0]; a rounded
// box for boxes): the interval of t (t may be negative; lo == hi when the line only touches it), or
// nothing when the line misses it. For a walking line this is the obstacle's near edge (lo), far
// edge (hi) and depth along the walking direction (hi - lo).
std::optional<Interval> LineChord(const Obstacle& o, const Vec2& origin, const Vec2& dir,
                                  double pad = 0.0);

// The part of the footprint inside the strip |lateral| <= half_width ([m] [>= 0]) around the line
// origin + t * dir, as an interval of t (its nearest and farthest points along the line), or
// nothing. A foot or a body of that half width walking the line meets the obstacle over exactly
// this interval.
std::optional<Interval> StripInterval(const Obstacle& o, const Vec2& origin, const Vec2& dir,
                                      double half_width);

// Signed lateral offsets (positive to the left of dir) of the footprint's extreme points relative
// to the line through `origin` along `dir`.
Interval LateralExtent(const Obstacle& o, const Vec2& origin, const Vec2& dir);

}  // namespace tauwalk::world
