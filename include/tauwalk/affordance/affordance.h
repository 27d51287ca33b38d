// The step-over affordance (Gillies & Dodgson section 4): an obstacle affords stepping over when
// its height is below 0.4 leg lengths and one crossing step can clear its depth; otherwise the
// actor walks around it. The decision uses perceived, body-scaled quantities, never the raw
// geometry.
#pragma once

#include "tauwalk/body/body.h"
#include "tauwalk/core/fixed_text.h"
#include "tauwalk/gait/gait_config.h"
#include "tauwalk/perception/perception.h"

namespace tauwalk::affordance {

struct AffordanceConfig {
  // Step over when height / leg length is below this (the paper's 0.4: people can pass a foot up to
  // ~0.45 m over an obstacle and step up to 0.88 L, less a comfort factor).
  double max_height_over_leg = 0.4;  // (0, 0.88]
  // Decide about an obstacle in the path once its tau falls below this; a detour starts then, a few
  // seconds ahead (Hackney & Cinelli's 3.8 m protective zone is 2.8 s at 1.35 m/s; path changes
  // begin 1.5-3 s ahead in the literature). [s] (0, 20]
  double decision_tau_s = 3.0;
};

enum class Affordance { kStepOver, kWalkAround };

// Room for the words of a decision's reason. [chars]
inline constexpr std::size_t kReasonCapacity = 72;

struct Verdict {
  Affordance affordance = Affordance::kWalkAround;
  double height_over_leg = 0.0;     // (H/e) * (e/L)
  double depth_in_steps = 0.0;      // Perceived depth, in normal steps.
  double max_depth_in_steps = 0.0;  // The body's limit (MaxDepthInSteps).
  // Why, in words: "0.13 L < 0.40 L, 0.10 steps deep <= 0.72" (held in place: deciding allocates
  // nothing).
  FixedText<kReasonCapacity> reason;
};

// The deepest obstacle one crossing step clears, in normal step lengths. The lead foot passes the
// obstacle's middle at lead_fraction of its swing and the swing spans at most two steps of
// max_step_ratio, so the part of the swing beyond the middle, (1 - lead_fraction) * 2 *
// max_step_ratio steps, must hold half the depth plus the heel (the foot lands beyond the far edge)
// and the edge margin:  D / s <= 2 * ((1 - f_lead) * 2 * r_max - (heel + margin) / s). For a 1.75 m
// adult (s = 0.73 m, heel 0.13 m, margin 0.02 m) that is 0.70 steps, about 0.51 m.
double MaxDepthInSteps(const body::Body& body, const gait::GaitConfig& gait);

// Decides for one perceived obstacle. `percept.tau_s` must be set (the obstacle is approached).
Verdict Decide(const perception::Percept& percept, const body::Body& body,
               const AffordanceConfig& config, const gait::GaitConfig& gait);

}  // namespace tauwalk::affordance
