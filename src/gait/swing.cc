#include "tauwalk/gait/swing.h"

#include <algorithm>
#include <cmath>

#include "tauwalk/core/easing.h"

namespace tauwalk::gait {

// The sole rises and falls along SmoothStep: it leaves and meets the ground tangentially and enters
// the hold without a kink.
double SoleHeightAt(const record::Footstep& step, double s) {
  if (s <= 0.0 || s >= 1.0) return 0.0;
  const double begin = std::clamp(step.hold_begin, 1e-3, 1.0 - 1e-3);
  const double end = std::clamp(step.hold_end, begin, 1.0 - 1e-3);
  if (s < begin) return step.apex_m * SmoothStep(s / begin);
  if (s > end) return step.apex_m * SmoothStep((1.0 - s) / (1.0 - end));
  return step.apex_m;
}

std::optional<double> CrossingFraction(const world::Obstacle& obstacle, const Vec2& from,
                                       const Vec2& to) {
  const Vec2 d = to - from;
  const double length = d.norm();
  if (length < 1e-9) return std::nullopt;
  const std::optional<world::Interval> chord = world::LineChord(obstacle, from, d / length);
  if (!chord) return std::nullopt;
  const double lo = std::max(chord->lo, 0.0);
  const double hi = std::min(chord->hi, length);
  if (lo > hi) return std::nullopt;
  return 0.5 * (lo + hi) / length;
}

std::optional<world::Interval> FootOverInterval(const world::Obstacle& obstacle,
                                                const record::Footstep& step, const body::Body& body) {
  const Vec2 d = step.to - step.from;
  const double length = d.norm();
  if (length < 1e-9) return std::nullopt;
  const std::optional<world::Interval> strip =
      world::StripInterval(obstacle, step.from, d / length, 0.5 * body.foot_width);
  if (!strip) return std::nullopt;
  // The foot centre at distance t along the swing has its toe at t + toe and its heel at t - heel;
  // some part of the foot is over the strip's interval [lo, hi] while t is in [lo - toe, hi +
  // heel].
  const double lo = std::max(strip->lo - body.toe_ahead_of_centre, 0.0);
  const double hi = std::min(strip->hi + body.heel_behind_centre, length);
  if (lo > hi) return std::nullopt;
  return world::Interval{lo / length, hi / length};
}

std::optional<double> SwingClearance(const world::Obstacle& obstacle, const record::Footstep& step,
                                     const body::Body& body) {
  const std::optional<world::Interval> over = FootOverInterval(obstacle, step, body);
  if (!over) return std::nullopt;
  // The sole height rises, holds and falls, so its minimum over an interval is at an end.
  const double lowest = std::min(SoleHeightAt(step, over->lo), SoleHeightAt(step, over->hi));
  return lowest - obstacle.height;
}

}  // namespace tauwalk::gait
