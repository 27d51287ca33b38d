#include "tauwalk/affordance/affordance.h"

#include <algorithm>
#include <array>
#include <charconv>

namespace tauwalk::affordance {
namespace {

// Locale-independent fixed-point formatting for the reason text.
std::string Fixed2(double v) {
  std::array<char, 32> buffer{};
  const auto result =
      std::to_chars(buffer.data(), buffer.data() + buffer.size(), v, std::chars_format::fixed, 2);
  return std::string(buffer.data(), result.ptr);
}

}  // namespace

double MaxDepthInSteps(const body::Body& body, const gait::GaitConfig& gait) {
  const double beyond_middle = (1.0 - gait.lead_fraction) * 2.0 * gait.max_step_ratio;
  const double foot = (body.heel_behind_centre + gait.edge_margin_m) / body.step_length;
  return std::max(0.0, 2.0 * (beyond_middle - foot));
}

Verdict Decide(const perception::Percept& percept, const body::Body& body,
               const AffordanceConfig& config, const gait::GaitConfig& gait) {
  Verdict v;
  // Leg length is a fixed ratio of eye height (the paper, section 3), so the eye-scaled height the
  // actor sees becomes leg-scaled with one multiplication.
  v.height_over_leg = percept.height_over_eye * (body.eye_height / body.leg_length);
  v.depth_in_steps = percept.depth_in_steps(body.step_time).value_or(0.0);
  v.max_depth_in_steps = MaxDepthInSteps(body, gait);
  const bool low = v.height_over_leg < config.max_height_over_leg;
  const bool shallow = v.depth_in_steps <= v.max_depth_in_steps;
  v.affordance = low && shallow ? Affordance::kStepOver : Affordance::kWalkAround;
  v.reason = Fixed2(v.height_over_leg) + " L " + (low ? "<" : ">=") + " " +
             Fixed2(config.max_height_over_leg) + " L, " + Fixed2(v.depth_in_steps) +
             " steps deep " + (shallow ? "<=" : ">") + " " + Fixed2(v.max_depth_in_steps);
  return v;
}

}  // namespace tauwalk::affordance
