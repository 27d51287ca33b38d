#include "tauwalk/affordance/affordance.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <string_view>

namespace tauwalk::affordance {
namespace {

// Locale-independent fixed-point formatting for the reason text.
template <std::size_t N>
void AppendFixed2(FixedText<N>& text, double v) {
  std::array<char, 32> buffer{};
  const auto result =
      std::to_chars(buffer.data(), buffer.data() + buffer.size(), v, std::chars_format::fixed, 2);
  text.Append(
      std::string_view(buffer.data(), static_cast<std::size_t>(result.ptr - buffer.data())));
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
  AppendFixed2(v.reason, v.height_over_leg);
  v.reason.Append(low ? " L < " : " L >= ");
  AppendFixed2(v.reason, config.max_height_over_leg);
  v.reason.Append(" L, ");
  AppendFixed2(v.reason, v.depth_in_steps);
  v.reason.Append(shallow ? " steps deep <= " : " steps deep > ");
  AppendFixed2(v.reason, v.max_depth_in_steps);
  return v;
}

}  // namespace tauwalk::affordance
