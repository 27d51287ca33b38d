#include "tauwalk/steering/among_others.h"

#include <algorithm>
#include <cmath>

namespace tauwalk::steering {

OthersStep StepAmongOthers(SteeringState& state, const StepAmongOthersInput& walker,
                           std::span<const Neighbour> neighbours, const SocialConfig& config,
                           FunctionRef<bool(const Vec2&)> path_clear) {
  const Vec2 current = YawToDirection(walker.yaw);
  // The cheapest step toward `preferred` among the others. With `any_way`, every heading is a
  // candidate, not only those the step can turn to: a walker that has stood too long looks for a
  // way out, turning on the spot to take it.
  const auto choose = [&](const Vec2& preferred, bool any_way, double press,
                          bool packed_step = false) {
    SocialChoice none;
    none.heading = preferred;
    if (neighbours.empty()) return none;
    const double max_turn = any_way ? kPi : walker.turn_rad;
    const auto is_clear = [&](const Vec2& direction) {
      return direction.dot(current) >= std::cos(max_turn) - 1e-9 && path_clear(direction);
    };
    SocialWalker self = walker.self;
    self.preferred = preferred;
    self.press = press;
    if (packed_step) self.stream = std::max(self.stream, config.dense_crowding);
    return ChooseSocialStep(self, neighbours, max_turn, config, is_clear);
  };

  OthersStep step;
  // A way out found earlier is taken only while it stays clear of the obstacles around.
  if (state.way_out && !path_clear(*state.way_out)) state.way_out.reset();
  SocialChoice social = choose(state.way_out.value_or(walker.heading), false, 1.0);
  const double waited_s = state.waiting_since_s >= 0.0 ? walker.t_s - state.waiting_since_s : 0.0;
  // Packed in and kept waiting, the walker presses in a little.
  const bool presses = walker.self.crowding >= config.dense_crowding && waited_s >= kPressAfterS;
  // Kept waiting longer, among others crossing or coming the other way too, or two standing face to
  // face each waiting for the other: it steps as one packed in does, with no more room than the
  // step takes.
  const bool steps_packed = waited_s >= kStepPackedAfterS;
  if (social.stop && (presses || steps_packed)) {
    const SocialChoice pressed =
        choose(walker.heading, false, presses ? kPressedReach : 1.0, steps_packed);
    if (!pressed.stop) social = pressed;
  }
  Vec2 wanted = walker.to_target.norm() > 1e-6 ? Vec2(walker.to_target.normalized()) : current;
  if (social.stop) state.way_out.reset();  // The way out closed too: look afresh.
  // Stood too long with no step safe toward the goal (others standing around it, as in a knot
  // where each waits for the next): any safe way will do, turning on the spot to take it; the
  // route is planned again from where it leads.
  // Packed in a crowd, people wait for the one ahead to move on: there is no other way out.
  // Face to face with one coming the other way, though, waiting helps neither: one of them must
  // step aside.
  const auto face_to_face = [&] {
    return std::any_of(neighbours.begin(), neighbours.end(), [&](const Neighbour& n) {
      const Vec2 p = n.position - walker.self.position;
      const double reach = walker.self.radius + n.radius;
      return n.present && n.facing.dot(current) < -kSameWayCosine && p.dot(current) > 0.0 &&
             p.squaredNorm() <= reach * reach;
    });
  };
  const bool packed = walker.self.stream >= config.dense_crowding && !face_to_face();
  if (packed) state.way_out.reset();
  if (!packed && social.stop && walker.standing && waited_s >= kWayOutAfterS) {
    const SocialChoice way_out = choose(walker.heading, true, 1.0);
    if (!way_out.stop) {
      step.took_way_out = true;
      if (way_out.heading.dot(current) >= std::cos(walker.turn_rad) - 1e-9) {
        social = way_out;
      } else {
        state.way_out = way_out.heading;
        wanted = way_out.heading;
      }
    }
  }
  step.heading = social.heading;
  step.speed_fraction = social.speed_fraction;
  if (!social.stop) return step;
  // No step is safe from the others: stop (feet together) and let them by; standing, stay.
  if (state.waiting_since_s < 0.0) state.waiting_since_s = walker.t_s;
  const double off = WrapAngle(DirectionToYaw(wanted) - walker.yaw);
  if (walker.standing && std::abs(off) <= walker.normal_turn_rad) {
    step.action = OthersAction::kWait;
    return step;
  }
  // Stopping, or standing turned away from where it wants to go: the closing step brings the feet
  // together, turning toward the target on the spot as it does, so that the way on is one step
  // when it opens.
  step.action = OthersAction::kStop;
  step.heading =
      walker.standing
          ? YawToDirection(walker.yaw + std::clamp(off, -walker.turn_rad, walker.turn_rad))
          : current;
  return step;
}

}  // namespace tauwalk::steering
