// The step-over affordance (Gillies & Dodgson section 4): an obstacle affords stepping over when
// its height is below 0.4 leg lengths and one crossing step can clear its depth; otherwise the
// actor walks around it. The decision uses perceived, body-scaled quantities, never the raw
// geometry.
#pragma once

#include "tauwalk/body/body.h"
#include "tauwalk/core/fixed_text.h"
#include "tauwalk/perception/perception.h"
#include "tauwalk/record/locomotion_record.h"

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

struct Verdict {
  record::Action action = record::Action::kWalkAround;
  double height_over_leg = 0.0;     // (H/e) * (e/L)
  double depth_in_steps = 0.0;      // Perceived depth, in normal steps.
  double max_depth_in_steps = 0.0;  // The body's limit (gait::MaxCrossingDepthInSteps).
  // Why, in words: "0.13 L < 0.40 L, 0.10 steps deep <= 0.72" (held in place: deciding allocates
  // nothing).
  FixedText<record::kReasonCapacity> reason;
};

// Decides for one perceived obstacle. `percept.tau_s` must be set (the obstacle is approached).
// `max_depth_in_steps` is the deepest obstacle the body's gait can cross in one step
// (gait::MaxCrossingDepthInSteps), in normal steps.
Verdict Decide(const perception::Percept& percept, const body::Body& body,
               const AffordanceConfig& config, double max_depth_in_steps);

}  // namespace tauwalk::affordance
