// Figures measured on a run, from the locomotion record and the world geometry alone (not from what
// the planner intended): gait, crossings, clearances, contacts. They agree with the reference
// checkers in shared/tools (tracecheck.py) on the same run.
//
// Conventions: a median is tauwalk::Median (core/statistics.h), the upper median of the sorted
// values (sorted[n / 2]), as bvhcheck.py takes it, so the two agree on even counts. Figures that have nothing to measure are 0, never NaN.
#pragma once

#include <string>
#include <vector>

#include "tauwalk/record/locomotion_record.h"
#include "tauwalk/world/world.h"

namespace tauwalk::eval {

// The root is sampled at this rate for body contacts and side clearances. [Hz]
inline constexpr double kRootSampleRateHz = 50.0;

// Count, mean, minimum and maximum of a set of values (all 0 when count is 0).
struct Summary {
  int count = 0;
  double mean = 0.0;
  double min = 0.0;
  double max = 0.0;
};
Summary Summarize(const std::vector<double>& values);

// Step lengths and widths are measured between consecutive landings along the mean heading of the
// two landing feet, over the steady steps: every step but the first two (start) and the last two
// (stop), or every step when the walk is too short to have steady ones. Stance and double support
// are medians over every gait cycle (one foot's landing to its next landing).
struct GaitFigures {
  int steps = 0;                       // Swings taken.
  double distance_m = 0.0;             // Root path length: key speed x time to the next key. [m]
  double walking_time_s = 0.0;         // From the first lift-off to the last landing. [s]
  double speed_mps = 0.0;              // distance / walking time. [m/s]
  double cadence_steps_per_min = 0.0;  // Steps per minute while walking.
  double step_length_median_m = 0.0;  // Forward advance from one foot's landing to the other's. [m]
  double step_length_min_m = 0.0;
  double step_length_max_m = 0.0;
  double step_width_median_m = 0.0;      // Lateral distance between consecutive footfalls. [m]
  double stance_fraction = 0.0;          // Landing to the same foot's lift-off, of the cycle.
  double double_support_fraction = 0.0;  // Both double-support periods, of the cycle.
};

// One obstacle that a swing passed over, measured from the footsteps: the swings whose straight
// centre line from->to cuts its footprint, in landing order. Obstacles taller than the actor's knee
// are not crossings (a swing line over a building is reported as a contact instead).
struct CrossingFigures {
  ObstacleId obstacle;
  std::string obstacle_name;
  double obstacle_height_m = 0.0;
  int lead_step = -1;          // Index into the actor's footsteps.
  int trail_step = -1;         // -1 when only one swing passed over it.
  double lead_fraction = 0.0;  // Middle of the chord the swing line cuts through the footprint.
  double trail_fraction = 0.0;
  double lead_clearance_m = 0.0;  // Lowest point of the foot above the top while over it. [m]
  double trail_clearance_m = 0.0;
  // Steps before the lead swing whose length departed from normal by more than 10 %, counted back
  // from the lead swing (0 = the step that lands right before it), as tracecheck.py counts them.
  std::vector<int> adjusted_steps_before;
};

enum class ContactKind {
  kFootOnObstacle,  // A foot landed on (or stood on) an obstacle's footprint.
  kSwingThrough,    // A swinging foot passed over an obstacle lower than the obstacle's top.
  kBody,            // The body (shoulder-width disc) overlapped an obstacle taller than the knee.
};
// "foot_on_obstacle", "swing_through", "body".
const char* ContactKindName(ContactKind k);

// One contact episode: consecutive contacts of one kind with one obstacle are one episode, reported
// at its first moment with its deepest depth.
//   kFootOnObstacle: a planted foot (rectangle heel to toe, foot wide, sampled at its corners, edge
//     midpoints and centre, and at the obstacle's centre when that lies under the foot) overlaps
//     the footprint; depth: the deepest sampled point's distance inside the footprint; t: the
//     landing.
//   kSwingThrough: the swinging foot is over the footprint lower than its top; depth: -clearance;
//     t: when the foot first reaches it, with the foot moving uniformly along its swing.
//   kBody: the root, sampled at kRootSampleRateHz, is closer than half the shoulder width to an
//     obstacle taller than the knee; depth: half width - distance; t: the first such sample.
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
  double goal_distance_m = 0.0;  // Root to goal at the end. [m]
  GaitFigures gait;
  int step_overs = 0;    // Decisions to step over.
  int walk_arounds = 0;  // Decisions to walk around.
  std::vector<CrossingFigures> crossings;
  Summary lead_fraction;
  Summary trail_fraction;
  Summary lead_clearance_m;
  Summary trail_clearance_m;
  // Lowest apex of the swings not raised to cross (Footstep::crossing false); 0 when none. [m]
  double normal_swing_min_clearance_m = 0.0;
  // Smallest distance between the body's side (half shoulder width from the root) and an obstacle
  // that was walked around, over the whole walk; negative when the body overlapped it, 0 when
  // nothing was walked around. [m]
  double walk_around_min_side_clearance_m = 0.0;
  std::vector<Contact> contacts;  // By time, then kind, then obstacle.
};

// Totals and summaries over every actor; trail summaries cover the crossings with a trail swing.
struct RunMetrics {
  std::vector<ActorMetrics> actors;  // In the record's actor order.
  int actors_reached_goal = 0;
  int step_overs = 0;
  int walk_arounds = 0;
  int contacts = 0;
  Summary lead_fraction;
  Summary trail_fraction;
  Summary lead_clearance_m;
  Summary trail_clearance_m;
};

// The metrics of the actor at `index` of a run, whose scene id is `id`. Evaluate keeps the run's
// order; the id is checked, so that metrics of another run (or reordered ones) are matched by
// actor, not by position. nullptr when no actor has that id.
const ActorMetrics* FindActorMetrics(const RunMetrics& metrics, std::size_t index,
                                     const std::string& id);

// Measures every actor of `run` in `world`. Same input, same output.
RunMetrics Evaluate(const world::World& world, const record::RunRecord& run);

}  // namespace tauwalk::eval
