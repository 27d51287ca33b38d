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

Verdict Decide(const perception::Percept& percept, const body::Body& body,
               const AffordanceConfig& config, double max_depth_in_steps) {
  Verdict v;
  // Leg length is a fixed ratio of eye height (the paper, section 3), so the eye-scaled height the
  // actor sees becomes leg-scaled with one multiplication.
  v.height_over_leg = percept.height_over_eye * (body.eye_height / body.leg_length);
  v.depth_in_steps = percept.depth_in_steps(body.step_time).value_or(0.0);
  v.max_depth_in_steps = max_depth_in_steps;
  const bool low = v.height_over_leg < config.max_height_over_leg;
  const bool shallow = v.depth_in_steps <= v.max_depth_in_steps;
  v.action = low && shallow ? record::Action::kStepOver : record::Action::kWalkAround;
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
