// The gait stage of the locomotion layer, per actor: the obstacles being stepped over as the feet
// last saw them, the crossing being timed (its lead footfall, locked once it is two steps off), the
// length of each coming step, the lines the feet take over a narrow obstacle and the swings' shape
// over what they pass. Footstep timing follows Gillies & Dodgson section 3: forward speed is
// constant, so the time of a step sets its length (footstep_planner.h).
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "tauwalk/body/body.h"
#include "tauwalk/core/id.h"
#include "tauwalk/core/vec.h"
#include "tauwalk/gait/footstep_planner.h"
#include "tauwalk/gait/gait_config.h"
#include "tauwalk/perception/perception.h"
#include "tauwalk/record/locomotion_record.h"
#include "tauwalk/world/world.h"

namespace tauwalk::gait {

// Where the walker stands as its next step is planned.
struct StepStart {
  Vec2 eye_before = Vec2::Zero();  // The eye's ground position one update ago. [m] [world]
  Vec2 eye_now = Vec2::Zero();     // Now: the pelvis over the ground. [m] [world]
  Vec2 heading{1.0, 0.0};          // Of the coming step. [unit]
  double dt_s = 0.0;               // Between the two eye positions. [s] [> 0]
  // The planted foot (the last to land) along `heading` from the pelvis. [m]
  double foot_along_m = 0.0;
  record::Foot last_landed = record::Foot::kLeft;
  int footfalls = 0;  // Landed since the walker last stood.
};

// The length of the coming step, and a hurdle no foot placement clears, to be walked around
// instead of stepped over.
struct StepLengthChoice {
  double length_m = 0.0;
  std::optional<ObstacleId> walk_around;
  std::string_view why;  // Why it is walked around, in words.
};

class CrossingTracker {
 public:
  // For a world of `obstacles` obstacles.
  explicit CrossingTracker(std::size_t obstacles = 0);

  // The length of the coming step. Perceives each of `hurdles` (being stepped over) afresh, or
  // goes by where it last saw it; times the crossing of the nearest within the look-ahead
  // (footstep_planner.h), keeping the lead footfall of one under way; otherwise a normal step,
  // unless it would land on something: then the nearest clear length, shorter first.
  StepLengthChoice ChooseStepLength(const StepStart& start, std::span<const ObstacleId> hurdles,
                                    const world::World& world, const body::Body& body,
                                    const GaitConfig& config,
                                    const perception::PerceptionConfig& perception);

  // How far left of the walking line `foot` lands at footfall `footfall`: half the step width,
  // or, over a narrow obstacle being crossed, closer in on its middle. [m]
  double LateralOffset(record::Foot foot, int footfall, const body::Body& body) const;

  // Raises `step`'s swing over every obstacle it passes: the obstacle's top plus the lead's
  // clearance the first time a swing passes it, the trail's after. `scratch` is caller-owned room.
  void ShapeSwing(record::Footstep& step, const world::World& world, const body::Body& body,
                  const GaitConfig& config, std::vector<ObstacleId>& scratch);

  // Whether both feet, planted at `planted`, are past `obstacle` walking `heading` from `pelvis`.
  static bool BothFeetPast(const world::Obstacle& obstacle, const Vec2& pelvis, const Vec2& heading,
                           const Vec2 (&planted)[2], const body::Body& body);
  // Forgets `obstacle` once it is passed: its memory, and the crossing timed over it.
  void Passed(ObstacleId obstacle);

  // The coming step's length along its heading, once planned; and its landing. [m]
  void StepPlanned(double length_m) { pending_step_m_ = length_m; }
  void Landed() {
    previous_steps_[1] = previous_steps_[0];
    previous_steps_[0] = pending_step_m_;
  }

  // A crossing is being timed: its steps are fixed by the obstacle.
  bool timing_a_crossing() const { return lock_.has_value(); }
  // How far either side of the walking line the feet reach, with a margin. [m]
  static double FeetCorridorHalfWidth(const body::Body& body);

 private:
  struct Lock {
    ObstacleId obstacle;
    int lead_landing = 0;         // Absolute footfall index.
    bool narrow = false;          // The feet close in over a narrow obstacle.
    double lateral_centre = 0.0;  // Its middle, left of the walking line. [m]
    double lateral_half = 0.0;    // Half the step width used over it. [m]
  };
  // Where a hurdle was last seen: distances along `heading` from `origin`. [m]
  struct HurdleMemory {
    ObstacleId obstacle;
    Vec2 origin = Vec2::Zero();
    Vec2 heading{1.0, 0.0};
    double near = 0.0;
    double far = 0.0;
    double middle[2] = {0.0, 0.0};  // Along the left and the right foot's line.
    world::Interval lateral;
  };

  void CollectHurdles(const StepStart& start, std::span<const ObstacleId> hurdles,
                      const world::World& world, const body::Body& body,
                      const perception::PerceptionConfig& perception);
  Lock MakeLock(ObstacleId obstacle, int lead_landing, const world::Interval& lateral,
                const body::Body& body) const;

  std::optional<Lock> lock_;
  std::vector<HurdleMemory> memories_;
  std::vector<Hurdle> keep_out_;                   // The hurdles ahead, nearest first.
  std::vector<world::Interval> keep_out_lateral_;  // Their lateral extents, left positive.
  std::vector<bool> swung_over_;  // Per obstacle: a swing has passed over it (the lead's).
  double previous_steps_[2] = {0.0, 0.0};  // Lengths of the steps that landed the last two.
  double pending_step_m_ = 0.0;            // The step under way.
};

// The crossing of `obstacle` as the record's swings made it: the first swing over it leads, the
// second trails. Nothing when no swing passed over it.
std::optional<record::Crossing> CrossingFromSwings(const world::Obstacle& obstacle,
                                                   const record::ActorRecord& record,
                                                   const body::Body& body);

}  // namespace tauwalk::gait
