// Footstep timing before an obstacle (Gillies & Dodgson section 3). Forward speed is constant, so
// timing a step by t_s = tau2 - tau1 sets where the foot lands; the planner chooses the lengths of
// the coming steps so that the lead foot passes over the obstacle 80 % of the way through its swing
// and the trail foot 35 %, changing only the last two steps before the crossing, each within
// 0.6-1.4 of its normal length, and never landing a foot on an obstacle.
//
// Everything here is one-dimensional, along the walking direction, in metres from the foot that has
// just landed (footfall 0). Footfall n > 0 is the n-th coming one; footfalls alternate feet, so the
// foot landing at n swings from footfall n - 2.
#pragma once

#include <array>
#include <span>

#include "tauwalk/body/body.h"
#include "tauwalk/core/id.h"
#include "tauwalk/gait/gait_config.h"

namespace tauwalk::gait {

// Where an obstacle lies across the corridor the feet walk: from `near` to `far` ahead of footfall
// 0. The crossing fractions refer to the middle of the chord that each foot's own line cuts through
// it, which differs between the feet for an obstacle lying at an angle across the path: middle[0]
// for the foot that landed footfall 0 (and lands every even footfall), middle[1] for the other. [m]
struct Hurdle {
  ObstacleId obstacle;
  double near = 0.0;
  double far = 0.0;
  double middle[2] = {0.0, 0.0};
};

struct PlannerContext {
  double normal_step = 0.0;           // Normal step length. [m] [> 0]
  double previous_steps[2] = {0, 0};  // Lengths of the steps that landed footfalls 0 and -1. [m]
  double heel = 0.0;                  // Foot centre to heel. [m]
  double toe = 0.0;                   // Foot centre to toe tip. [m]
  std::span<const Hurdle>
      keep_out;  // Every low obstacle in the corridor ahead; no foot lands on one.
};

inline constexpr int kMaxPlannedSteps = 8;

// The coming steps that carry both feet over one hurdle.
struct CrossingPlan {
  bool feasible = false;
  int lead_landing = 0;  // The footfall at which the lead foot lands beyond the hurdle.
  int step_count = 0;    // Planned steps: footfalls 1 .. step_count.
  std::array<double, kMaxPlannedSteps> steps{};  // Their lengths. [m]
  double lead_fraction = 0.0;                    // The fractions the plan achieves.
  double trail_fraction = 0.0;
  double cost = 0.0;  // Sum of squared relative departures from the normal step.
};

// Plans the crossing of `hurdle` with the lead foot landing at footfall `lead_landing` (1-4 for a
// crossing still to come; 0 or -1 when the lead foot has landed or is landing now and only the
// trail is left). The fractions are met exactly when any placement allows it; otherwise the nearest
// fractions that keep both feet clear are used (within the tolerance first, then wider).
CrossingPlan PlanCrossing(const PlannerContext& context, const Hurdle& hurdle, int lead_landing,
                          const GaitConfig& config);

// The best of PlanCrossing over lead landings 1-4: the closest fractions first, then the smallest
// change to the normal steps. Infeasible when no lead landing gives a clear crossing.
CrossingPlan PlanBestCrossing(const PlannerContext& context, const Hurdle& hurdle,
                              const GaitConfig& config);

// The deepest obstacle one crossing step clears, in normal step lengths: what the affordance of
// stepping over asks of the gait. The lead foot passes the obstacle's middle at lead_fraction of
// its swing and the swing spans at most two steps of max_step_ratio, so the part of the swing
// beyond the middle, (1 - lead_fraction) * 2 * max_step_ratio steps, must hold half the depth plus
// the heel (the foot lands beyond the far edge) and the edge margin:
// D / s <= 2 * ((1 - f_lead) * 2 * r_max - (heel + margin) / s). For a 1.75 m adult (s = 0.73 m,
// heel 0.13 m, margin 0.02 m) that is 0.70 steps, about 0.51 m.
double MaxCrossingDepthInSteps(const body::Body& body, const GaitConfig& config);

// True when a foot centred at `position` keeps `margin` from every keep-out interval.
bool FootfallIsClear(const PlannerContext& context, double position, double margin);

}  // namespace tauwalk::gait
