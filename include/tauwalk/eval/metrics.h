// Figures measured on a run, from the locomotion record and the world geometry alone (not from what
// the planner intended): gait, crossings, clearances, contacts. They agree with the reference checkers
// in shared/tools (tracecheck.py) on the same run.
#pragma once

#include <string>
#include <vector>

#include "tauwalk/sim/locomotion_record.h"
#include "tauwalk/world/world.h"

namespace tauwalk::eval {

// Count, mean, minimum and maximum of a set of values (all 0 when count is 0).
struct Summary {
  int count = 0;
  double mean = 0.0;
  double min = 0.0;
  double max = 0.0;
};
Summary Summarize(const std::vector<double>& values);

struct GaitFigures {
  int steps = 0;                       // Swings taken.
  double distance_m = 0.0;             // Root path length. [m]
  double walking_time_s = 0.0;         // From the first lift-off to the last landing. [s]
  double speed_mps = 0.0;              // distance / walking time. [m/s]
  double cadence_steps_per_min = 0.0;  // Steps per minute while walking.
  double step_length_median_m = 0.0;   // Forward advance from one foot's landing to the other's. [m]
  double step_length_min_m = 0.0;
  double step_length_max_m = 0.0;
  double step_width_median_m = 0.0;    // Lateral distance between consecutive footfalls. [m]
  double stance_fraction = 0.0;        // Of the gait cycle, median over steady steps.
  double double_support_fraction = 0.0;  // Both double-support periods, of the cycle.
};

// One obstacle that a swing passed over, measured from the footsteps.
struct CrossingFigures {
  ObstacleId obstacle;
  std::string obstacle_name;
  double obstacle_height_m = 0.0;
  int lead_step = -1;                  // Index into the actor's footsteps.
  int trail_step = -1;                 // -1 when only one swing passed over it.
  double lead_fraction = 0.0;          // Middle of the chord the swing line cuts through the footprint.
  double trail_fraction = 0.0;
  double lead_clearance_m = 0.0;       // Lowest point of the foot above the top while over it. [m]
  double trail_clearance_m = 0.0;
  // Steps before the lead swing whose length departed from normal by more than 10 %, counted back
  // from the lead swing (0 = the step that lands right before it), as tracecheck.py counts them.
  std::vector<int> adjusted_steps_before;
};

enum class ContactKind {
  kFootOnObstacle,   // A foot landed on (or stood on) an obstacle's footprint.
  kSwingThrough,     // A swinging foot passed over an obstacle lower than the obstacle's top.
  kBody,             // The body (shoulder-width disc) overlapped an obstacle taller than the knee.
};
const char* ContactKindName(ContactKind k);

struct Contact {
  ObstacleId obstacle;
  std::string obstacle_name;
  ContactKind kind = ContactKind::kBody;
  double t_s = 0.0;
  double depth_m = 0.0;  // How far into the obstacle. [m]
};

struct ActorMetrics {
  std::string id;
  bool reached_goal = false;
  double time_s = 0.0;
  double goal_distance_m = 0.0;        // Root to goal at the end. [m]
  GaitFigures gait;
  int step_overs = 0;                  // Decisions to step over.
  int walk_arounds = 0;                // Decisions to walk around.
  std::vector<CrossingFigures> crossings;
  Summary lead_fraction;
  Summary trail_fraction;
  Summary lead_clearance_m;
  Summary trail_clearance_m;
  double normal_swing_min_clearance_m = 0.0;  // Lowest apex of the swings that cross nothing. [m]
  // Smallest distance between the body's side (half shoulder width from the root) and an obstacle
  // that was walked around, over the whole walk. [m]
  double walk_around_min_side_clearance_m = 0.0;
  std::vector<Contact> contacts;
};

struct RunMetrics {
  std::vector<ActorMetrics> actors;
  int actors_reached_goal = 0;
  int step_overs = 0;
  int walk_arounds = 0;
  int contacts = 0;
  Summary lead_fraction;
  Summary trail_fraction;
  Summary lead_clearance_m;
  Summary trail_clearance_m;
};

RunMetrics Evaluate(const world::World& world, const sim::RunRecord& run);

}  // namespace tauwalk::eval
