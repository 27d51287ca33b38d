// One actor's locomotion controller: perception, decisions, steering and footstep planning, driven
// by the simulation's fixed step. Private to the sim module.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "sim/crowd_grid.h"
#include "tauwalk/record/root_motion.h"
#include "tauwalk/body/body.h"
#include "tauwalk/gait/footstep_planner.h"
#include "tauwalk/navigation/navmesh.h"
#include "tauwalk/perception/perception.h"
#include "tauwalk/scene/scene_desc.h"
#include "tauwalk/record/locomotion_record.h"
#include "tauwalk/sim/sim_config.h"
#include "tauwalk/steering/social.h"
#include "tauwalk/world/world.h"

namespace tauwalk::sim {

using record::ActorRecord;
using record::Crossing;
using record::Decision;
using record::EndReason;
using record::Foot;
using record::Footstep;
using record::RootArc;
using record::RootKey;

class Walker {
 public:
  // `navmesh` plans the route around the planned obstacles; null: straight lines between the
  // waypoints.
  Walker(ActorId id, const scene::ActorDesc& desc, const body::Body& body,
         const world::World& world, const navigation::NavMesh* navmesh, const SimConfig& config);

  // Advances from t to t + dt: perceives at t, decides, then handles every footfall in (t, t + dt].
  // `crowd` is every actor as it was at t (this one at index `self`), `grid` the same hashed by
  // place: both are only read, so the update does not depend on the order in which actors are
  // ticked.
  void Tick(double t, double dt, std::span<const steering::Neighbour> crowd, const CrowdGrid& grid,
            std::size_t self);

  // How this actor shows itself to the others at time t.
  steering::Neighbour View(double t) const;

  bool done() const { return phase_ == Phase::kDone; }
  // The record so far.
  const ActorRecord& record() const { return record_; }
  // The record; call once, after done() or when the run ends.
  ActorRecord TakeRecord(double end_time);

 private:
  // kWaiting: stopped for another walker, standing until the way clears.
  enum class Phase { kStanding, kWalking, kFinalStep, kClosingStep, kWaiting, kDone };
  enum class Verdict : std::uint8_t { kNone, kStepOver, kWalkAround };
  struct Lock {
    ObstacleId obstacle;
    int lead_landing = 0;         // Absolute footfall index.
    bool narrow = false;          // The feet close in over a narrow obstacle.
    double lateral_centre = 0.0;  // Its middle, left of the walking line. [m]
    double lateral_half = 0.0;    // Half the step width used over it. [m]
  };

  RootKey RootAtTime(double t) const;
  // Starts the root segment from `start` toward heading `end_yaw`, `duration` long.
  void SetSegment(const RootKey& start, double end_yaw, double duration);
  perception::Eye EyeAt(double t, const Vec2& heading) const;
  void Perceive(double t, double dt);
  void Start(double t);
  void OnFootfall(double t);
  void PlanNextStep(double t);
  // The heading and speed fraction of the coming step with the gathered neighbours in view.
  // With `any_way`, every heading is a candidate, not only those a step can turn to: a walker
  // that has stood too long looks for a way out, turning on the spot to take it.
  steering::SocialChoice AvoidWalkers(const RootKey& root, const Vec2& heading, bool any_way);
  // The others weighed for the coming step (neighbours_), gathered once per step.
  void GatherNeighbours(const RootKey& root);
  double ChooseStepLength(double t, const RootKey& root, const Vec2& heading, double foot_along);
  void CollectHurdles(double t, const RootKey& root, const Vec2& heading, double foot_along);
  Lock MakeLock(ObstacleId obstacle, int lead_landing, const world::Interval& lateral) const;
  // Offset of a footfall left of the walking line. [m]
  double LateralOffset(Foot foot, int footfall) const;
  void SwitchToWalkAround(ObstacleId id, double t, const char* why);
  void ShapeSwing(Footstep& step);
  void RecordPassedHurdles(const RootKey& root, const Vec2& heading);
  // With a bounded history (SimConfig::history_steps), lets the oldest of the record go.
  void ForgetOldest();
  void End(double t, EndReason reason);
  double FeetCorridorHalfWidth() const;
  // Where to head for from `position`: a point a little ahead along the route.
  Vec2 Target(const Vec2& position) const;
  // Target(from) - from, kept from one call to the next while neither `from` nor the route (its
  // corners, the next waypoint) changes: View asks every step, and the route's corners lie far
  // off in memory.
  Vec2 WayOn(const Vec2& from) const;
  // The route from the start through the waypoints to the goal, as corners to head for.
  void PlanRoute();
  // Plans the leg to the next scene waypoint (or the destination) again from `from`, once others
  // have pushed the walker off its route; the route planned at the start stays in the record.
  void ReplanFrom(const Vec2& from);
  // Follows `corners` (start first, destination last) from its first corner on; `corners` is
  // left holding the route followed before (its room, for the next).
  void Follow(std::vector<Vec2>& corners, const std::vector<bool>& scene_waypoint);
  bool TargetIsGoal() const { return next_waypoint_ >= waypoints_.size(); }

  const world::World& world_;
  const SimConfig& config_;
  const scene::ActorDesc& desc_;
  body::Body body_;
  ActorRecord record_;
  const navigation::NavMesh* navmesh_ = nullptr;
  // The steering clearances kept from planned obstacles: the route's, not the walk-around's.
  steering::SteeringConfig along_route_;
  std::vector<Vec2> route_;      // The route followed: its start, its corners, the destination.
  std::vector<Vec2> waypoints_;  // Route corners still to pass, in order, before destination_.
  std::vector<bool> is_scene_waypoint_;  // Per entry of waypoints_: a scene waypoint, not a corner.
  Vec2 destination_ = Vec2::Zero();      // The goal, or the closest reachable point to it.
  bool unreachable_ = false;
  std::size_t next_waypoint_ = 0;
  std::uint32_t route_version_ = 0;  // Counts the routes followed (Follow).
  // What ReplanFrom works in, kept so that planning anew allocates nothing.
  struct ReplanRoom {
    navigation::Route found;
    std::vector<Vec2> corners;
    std::vector<bool> scene_waypoint;
  };
  ReplanRoom replan_;
  struct WayOnCache {
    bool valid = false;
    Vec2 from = Vec2::Zero();
    std::size_t waypoint = 0;
    std::uint32_t route_version = 0;
    Vec2 way_on = Vec2::Zero();
  };
  mutable WayOnCache way_on_cache_;  // WayOn's; only this walker's View and Tick touch it.

  Phase phase_ = Phase::kStanding;
  double max_time_s_ = 0.0;
  // The root segment in progress: from `segment_start_` to heading `segment_end_yaw_`.
  RootKey segment_start_;
  double segment_end_yaw_ = 0.0;
  double segment_duration_ = 0.0;
  RootArc segment_arc_;  // The segment's arc, for RootAtTime: set with it by SetSegment.
  Vec2 segment_end_position_ = Vec2::Zero();  // Where the root segment ends, while it lasts.
  double next_footfall_s_ = 0.0;
  double pending_step_length_ = 0.0;

  Vec2 planted_[2];  // Left, right foot centres.
  Foot last_landed_ = Foot::kLeft;
  int footfalls_ = 0;  // Footfalls landed since the stance.
  int restarts_ = 0;   // Times it set off again after stopping short of the goal.
  // The closing step under way ends in a wait and a fresh look (a stop to let someone by, a turn
  // on the spot), not in setting off again at once.
  bool wait_after_closing_ = false;
  double next_look_s_ = 0.0;       // When a waiting walker next checks whether the way is clear.
  double look_interval_s_ = 0.0;   // How often it checks. [s]
  double waiting_since_s_ = -1.0;  // When the present wait began; < 0 while walking. [s]
  bool off_route_ = false;         // Took a way out from others: plan the route again.
  std::optional<Vec2> way_out_;    // The way out being turned to, while it stays safe.
  // Stands at `root` from t until a step is safe.
  void Wait(double t, const RootKey& root);
  // `heading`, or the nearest heading to it within the step's turn that keeps the route's
  // clearance from the planned obstacles for the coming step (or, failing that, keeps the body
  // clear of them); none when no heading does.
  std::optional<Vec2> KeepClearOfPlanned(const RootKey& root, const Vec2& current,
                                         const Vec2& heading);
  // The coming step among other walkers: turns `heading` and sets `speed_fraction` to keep clear
  // of them, or sets `blocked` for a closing step (stop, or turn on the spot). False when the
  // walker stands waiting instead, with no step to take.
  bool StepAmongOthers(double t, const RootKey& root, const Vec2& to_target, double most,
                       Vec2* heading, double* speed_fraction, bool* blocked);
  // Whether the target lies inside the circle the walk turns on (turning on the spot is needed).
  bool TargetIsBeyondTurn(const RootKey& root, const Vec2& to_target) const;
  // The steering of the coming step: the configured one, with the turn limit doubled when turning
  // on the spot.
  steering::SteeringConfig steer_;
  double previous_steps_[2] = {0.0, 0.0};

  std::vector<Verdict> verdicts_;    // Per obstacle.
  std::vector<ObstacleId> hurdles_;  // To step over, not yet passed.
  std::vector<ObstacleId> avoid_;    // To walk around.
  int detour_side_ = 0;              // +1 left, -1 right, 0 no detour under way.
  std::optional<Lock> lock_;
  std::vector<bool> swung_over_;  // Per obstacle: a swing has passed over it (the lead's).

  world::ObstacleSet perceived_ = world::ObstacleSet::kAll;  // What is looked out for.
  double perceived_within_m_ = 0.0;  // How far: where a decision is possible. [m]
  // Caller-owned buffers reused every update.
  std::vector<perception::Percept> percepts_;
  std::span<const steering::Neighbour> crowd_;  // Valid during Tick.
  const CrowdGrid* grid_ = nullptr;             // Valid during Tick.
  std::vector<std::uint32_t> near_ids_;
  std::size_t self_ = 0;
  std::vector<steering::Neighbour> neighbours_;
  std::vector<ObstacleId> scratch_ids_;
  std::vector<ObstacleId> planned_ids_;
  // Where each hurdle was last seen: distances along `heading` from `origin`. [m]
  struct HurdleMemory {
    ObstacleId obstacle;
    Vec2 origin = Vec2::Zero();
    Vec2 heading{1.0, 0.0};
    double near = 0.0;
    double far = 0.0;
    double middle[2] = {0.0, 0.0};  // Along the left and the right foot's line.
    world::Interval lateral;
  };
  std::vector<HurdleMemory> memories_;
  std::vector<gait::Hurdle> keep_out_;
  std::vector<world::Interval> keep_out_lateral_;  // Lateral extents of keep_out_, left positive.
};

}  // namespace tauwalk::sim
