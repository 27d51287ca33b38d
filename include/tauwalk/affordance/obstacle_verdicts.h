// The affordance stage of the locomotion layer, per actor: what it has decided about each obstacle
// it met, and the obstacles it is stepping over and walking around now. Each update it is handed
// what perception saw (perception::PerceiveAll) and decides about the obstacles in its way that
// come within the decision tau (Decide, below), writing each decision to the actor's record.
#pragma once

#include <algorithm>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "tauwalk/affordance/affordance.h"
#include "tauwalk/body/body.h"
#include "tauwalk/core/id.h"
#include "tauwalk/perception/perception.h"
#include "tauwalk/record/locomotion_record.h"
#include "tauwalk/world/obstacle.h"

namespace tauwalk::affordance {

// What a body makes of the obstacles it sees, worked out once per actor.
struct BodyLimits {
  // Half the width of the corridor the body walks, from its centre line: its side plus the
  // clearance kept from what it walks around. An obstacle above the knee is in the way when it
  // meets this corridor; one below the knee when it meets the feet's (Percept::in_path). [m]
  double body_corridor_half_m = 0.0;
  // The deepest obstacle one crossing step clears (gait::MaxCrossingDepthInSteps). [steps]
  double max_depth_in_steps = 0.0;
};

class ObstacleVerdicts {
 public:
  // Undecided about each of `obstacles` obstacles.
  explicit ObstacleVerdicts(std::size_t obstacles = 0);

  // Decides about each obstacle of `percepts` that is in the way, not yet decided and within
  // `config.decision_tau_s`, and appends the decision (made at time `t_s`) to `decisions`.
  void Decide(std::span<const perception::Percept> percepts, const body::Body& body,
              const BodyLimits& limits, const AffordanceConfig& config, double t_s,
              std::vector<record::Decision>& decisions);

  // Walks around `obstacle`, which was to be stepped over, instead (no foot placement clears it,
  // say), and appends that decision to `decisions`.
  void WalkAroundInstead(const world::Obstacle& obstacle, const body::Body& body, double t_s,
                         std::string_view why, std::vector<record::Decision>& decisions);

  // Lets go each obstacle walked around that `no_longer_in_the_way(id)` says is out of the way:
  // should it come back into the way it is perceived and decided afresh.
  template <typename Predicate>
  void ReleaseWalkedAround(Predicate&& no_longer_in_the_way) {
    std::erase_if(walk_around_, [&](ObstacleId id) {
      if (!no_longer_in_the_way(id)) return false;
      verdicts_[id.index()] = kUndecided;
      return true;
    });
  }
  // Drops each obstacle being stepped over that `passed(id)` says both feet are past (its
  // verdict stays: an obstacle is stepped over once).
  template <typename Predicate>
  void PassSteppedOver(Predicate&& passed) {
    std::erase_if(step_over_, std::forward<Predicate>(passed));
  }

  // The decision about `obstacle`, if one stands.
  std::optional<record::Action> of(ObstacleId obstacle) const {
    const std::uint8_t v = verdicts_[obstacle.index()];
    if (v == kUndecided) return std::nullopt;
    return static_cast<record::Action>(v);
  }
  bool steps_over(ObstacleId obstacle) const {
    return verdicts_[obstacle.index()] == static_cast<std::uint8_t>(record::Action::kStepOver);
  }
  // Being stepped over, not yet passed, in the order decided.
  std::span<const ObstacleId> to_step_over() const { return step_over_; }
  // Being walked around, in the order decided.
  std::span<const ObstacleId> to_walk_around() const { return walk_around_; }

 private:
  static constexpr std::uint8_t kUndecided = 0xff;
  void Note(ObstacleId obstacle, record::Action action);

  std::vector<std::uint8_t> verdicts_;  // Per obstacle: a record::Action, or kUndecided.
  std::vector<ObstacleId> step_over_;
  std::vector<ObstacleId> walk_around_;
};

}  // namespace tauwalk::affordance
