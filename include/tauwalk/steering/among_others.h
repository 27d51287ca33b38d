// The steering stage of the locomotion layer among other walkers, per actor: the coming step turned
// and slowed to keep clear of the others (social.h's choice), or a stop to let them by, and the
// ways out of a knot of people each waiting for the next. Chosen once per footstep.
#pragma once

#include <cstdint>
#include <optional>
#include <span>

#include "tauwalk/core/function_ref.h"
#include "tauwalk/core/vec.h"
#include "tauwalk/steering/social.h"
#include "tauwalk/steering/steering.h"

namespace tauwalk::steering {

// A walker that has stood this long for others, with no safe step toward its goal, takes any safe
// way. [s]
inline constexpr double kWayOutAfterS = 1.0;
// Packed in a crowd, a walker that has waited this long presses in: bodies give a little. [s]
inline constexpr double kPressAfterS = 1.0;
// How far they give: the reach between two bodies pressed together, of their half widths.
// [fraction]
inline constexpr double kPressedReach = 0.8;
// A walker kept waiting this long anywhere (among others crossing or coming the other way, or face
// to face with one as kept waiting as itself) steps as one packed in does (ChooseCrowdStep): with
// no more room than the step takes. [s]
inline constexpr double kStepPackedAfterS = 3.0;

// The walker, as the step among others sees it.
struct StepAmongOthersInput {
  SocialWalker self;  // `preferred` is ignored: the heading below, or the way out, is taken.
  double t_s = 0.0;   // Now. [s]
  double yaw = 0.0;   // The way it faces. [rad]
  // Its heading for the coming step, after the detours around obstacles. [unit]
  Vec2 heading{1.0, 0.0};
  Vec2 to_target = Vec2::Zero();  // To the point it heads for. [m]
  double turn_rad = 0.0;          // The most this step may turn. [rad] (0, pi]
  double normal_turn_rad = 0.0;   // The most a walking step turns (SteeringConfig). [rad]
  bool standing = false;          // No footfall since it last stood.
};

enum class OthersAction : std::uint8_t {
  kWalk,  // Take the step: `heading`, at `speed_fraction`.
  kStop,  // Bring the feet together (a closing step toward `heading`), then wait and look again.
  kWait,  // Standing, stay: no step is safe yet.
};

struct OthersStep {
  OthersAction action = OthersAction::kWalk;
  Vec2 heading{1.0, 0.0};       // [unit]
  double speed_fraction = 1.0;  // Of the walker's speed. [fraction]
  bool took_way_out = false;    // Left its route for a way out: plan the route again.
};

// Chooses the coming step among `neighbours` (the nearest others, as they were at the step's
// start). `path_clear(direction)` says whether a step that way keeps clear of the obstacles
// around. Updates `state`.
OthersStep StepAmongOthers(SteeringState& state, const StepAmongOthersInput& walker,
                           std::span<const Neighbour> neighbours, const SocialConfig& config,
                           FunctionRef<bool(const Vec2&)> path_clear);

}  // namespace tauwalk::steering
