// The locomotion record, which every stage of the locomotion layer may read and sim writes: what the locomotion layer decided, compact and cheap. Footsteps (where and
// when each foot goes), the root path (pelvis ground projection, one key per step), decisions and
// crossings. Animation, metrics, the trace and the report are all derived from it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tauwalk/body/body.h"
#include "tauwalk/core/fixed_text.h"
#include "tauwalk/core/id.h"
#include "tauwalk/core/vec.h"

namespace tauwalk::record {

enum class Foot : std::uint8_t { kLeft, kRight };
inline Foot Other(Foot f) { return f == Foot::kLeft ? Foot::kRight : Foot::kLeft; }
inline const char* FootName(Foot f) { return f == Foot::kLeft ? "left" : "right"; }
// 0 for the left foot, 1 for the right: the index of per-foot pairs (planted feet, foot lines).
inline int FootIndex(Foot f) { return f == Foot::kLeft ? 0 : 1; }
// +1 for the left foot, -1 for the right: the side of the walking line it is on.
inline double SideSign(Foot f) { return f == Foot::kLeft ? 1.0 : -1.0; }

// One swing of one foot, from lift-off to landing. Positions are the foot centre on the ground (the
// midpoint of the ankle and the ball of the foot, DESIGN.md).
struct Footstep {
  Foot foot = Foot::kLeft;
  double lift_s = 0.0;       // Toe-off. [s]
  double land_s = 0.0;       // Heel strike. [s]
  Vec2 from = Vec2::Zero();  // [m] [world]
  Vec2 to = Vec2::Zero();    // [m] [world]
  double from_yaw = 0.0;     // Foot heading at lift-off. [rad]
  double to_yaw = 0.0;       // Foot heading at landing. [rad]
  // Height of the sole's lowest point at the top of the swing: the minimum toe clearance of a
  // normal swing, the obstacle height plus clearance of a crossing swing. [m]
  double apex_m = 0.0;
  // The part of the swing (fractions of its length, by distance) over which the foot holds apex_m;
  // outside it the foot rises from and falls back to the ground. A normal swing holds its minimum
  // toe clearance through mid swing (0.3 to 0.7).
  double hold_begin = 0.5;
  double hold_end = 0.5;
  bool crossing = false;  // Raised to pass over an obstacle.
};

// The pelvis' ground projection at a footfall. Between two keys the root moves at the first key's
// speed while its heading turns at a constant rate, i.e. along a circular arc (or a straight line).
struct RootKey {
  double t = 0.0;                // [s]
  Vec2 position = Vec2::Zero();  // [m] [world]
  double yaw = 0.0;              // Heading. [rad]
  double speed = 0.0;            // Speed until the next key. [m/s]
};

// What a walker does about an obstacle in its way: the one decision, made by the affordance stage
// and written to the trace as decisions[].action.
enum class Action : std::uint8_t { kStepOver, kWalkAround };
inline const char* ActionName(Action a) {
  return a == Action::kStepOver ? "step_over" : "walk_around";
}

// Room for the words of a decision's reason. [chars]
inline constexpr std::size_t kReasonCapacity = 72;

// An affordance decision, with the perceived quantities it was made from.
struct Decision {
  ObstacleId obstacle;
  double t_s = 0.0;              // When it was made. [s]
  double tau_s = 0.0;            // Time-to-contact of the obstacle then. [s]
  double height_over_eye = 0.0;  // H/e, perceived.
  double height_over_leg = 0.0;  // H/L = (H/e)(e/L).
  double depth_over_step = 0.0;  // Depth along the walking direction in normal step lengths.
  Action action = Action::kWalkAround;
  // Why, in words: "0.13 L < 0.40 L, 0.10 steps deep <= 0.72" (held in place: a decision made
  // on the way allocates nothing).
  FixedText<kReasonCapacity> reason;
};

// An obstacle stepped over: which swings crossed it and how.
struct Crossing {
  ObstacleId obstacle;
  Foot lead = Foot::kLeft;
  // The swings' indices in the whole walk: footsteps[lead_step - first_footstep] (the same index
  // unless the record keeps a bounded history, sim::SimConfig::history_steps).
  int lead_step = -1;
  int trail_step = -1;
  double lead_fraction = 0.0;  // Where along the lead swing (by distance) the foot is over it.
  double trail_fraction = 0.0;
  double lead_clearance_m = 0.0;  // Lowest point of the foot above the obstacle top while over it.
  double trail_clearance_m = 0.0;
};

// kUnreachable: the route planner found no way to the goal; the actor went as close as it could.
enum class EndReason : std::uint8_t { kReachedGoal, kTimeLimit, kBlocked, kUnreachable };
const char* EndReasonName(EndReason r);

struct ActorRecord {
  ActorId id;
  std::string name;
  body::Body body;
  Vec2 goal = Vec2::Zero();
  double start_time_s = 0.0;
  Vec2 stance_left = Vec2::Zero();  // Where the feet stand before the first swing. [m] [world]
  Vec2 stance_right = Vec2::Zero();
  double stance_yaw = 0.0;          // [rad]
  std::vector<Footstep> footsteps;  // In landing order, alternating feet.
  // How many footsteps of the walk came before footsteps[0]: 0 but for a bounded history
  // (sim::SimConfig::history_steps), which lets the earliest go, as it does the earliest root keys,
  // decisions and crossings.
  int first_footstep = 0;
  std::vector<RootKey> root;  // First key at start_time_s, last at the final stop.
  std::vector<Decision> decisions;
  std::vector<Crossing> crossings;
  bool reached_goal = false;
  EndReason end_reason = EndReason::kTimeLimit;
  std::string end_detail;  // Why, in words, when the goal was not reached (empty otherwise).
  // The planned route: its corners from the start to the goal (or the closest reachable point).
  // [m] [world]
  std::vector<Vec2> route;
  double time_s = 0.0;  // When the actor stopped. [s]
};

struct RunRecord {
  std::string scene_name;
  double dt_s = 0.0;                // Fixed simulation step. [s]
  std::vector<ActorRecord> actors;  // In scene order.
};

// The root's ground position and heading at time t (clamped to the record's span).
RootKey RootAt(const ActorRecord& actor, double t);

}  // namespace tauwalk::record
