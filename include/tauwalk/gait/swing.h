// The path of a swinging foot: its height above the ground along the swing, and the geometry that
// says where a swing passes over an obstacle. Shared by the planner (which shapes crossing swings),
// the metrics (which measure them) and the animation.
#pragma once

#include <optional>

#include "tauwalk/body/body.h"
#include "tauwalk/record/locomotion_record.h"
#include "tauwalk/world/obstacle.h"

namespace tauwalk::gait {

// Height of the sole's lowest point at fraction `s` of the swing by distance [0, 1]. Zero at
// lift-off and landing; rises smoothly (C1) to `apex_m` at `hold_begin`, holds it to `hold_end`,
// and falls smoothly to zero. [m]
double SoleHeightAt(const record::Footstep& step, double s);

// The fraction of the swing by distance where the foot centre passes over `obstacle`: the middle of
// the chord the straight line from->to cuts through the footprint (as shared/tools/bvhcheck.py
// defines it). Nothing when the line misses the footprint.
std::optional<double> CrossingFraction(const world::Obstacle& obstacle, const Vec2& from,
                                       const Vec2& to);

// The interval of swing fractions over which any part of the foot (heel behind the centre to toe
// ahead of it, along the swing) is over the footprint. Nothing when the foot never is.
std::optional<world::Interval> FootOverInterval(const world::Obstacle& obstacle,
                                                const record::Footstep& step, const body::Body& body);

// Lowest height of the sole above the obstacle's top while any part of the foot is over it
// (negative: the foot passes through it). Nothing when the foot never passes over it. [m]
std::optional<double> SwingClearance(const world::Obstacle& obstacle, const record::Footstep& step,
                                     const body::Body& body);

}  // namespace tauwalk::gait
