// One actor's walk, step by step: the phase machine that drives the stages of the locomotion layer
// (navigation, perception and affordance, steering, gait) through the fixed steps of the crowd and
// writes the locomotion record. The stages' per-actor state lives in the crowd's arrays, one array
// per stage; a Walker is a view of one actor's entries for one update. Private to the sim module.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "sim/crowd_grid.h"
#include "tauwalk/affordance/obstacle_verdicts.h"
#include "tauwalk/body/body.h"
#include "tauwalk/gait/crossing_tracker.h"
#include "tauwalk/navigation/navmesh.h"
#include "tauwalk/navigation/route_follower.h"
#include "tauwalk/perception/perception.h"
#include "tauwalk/record/locomotion_record.h"
#include "tauwalk/record/root_motion.h"
#include "tauwalk/scene/scene_desc.h"
#include "tauwalk/sim/sim_config.h"
#include "tauwalk/steering/among_others.h"
#include "tauwalk/steering/social.h"
#include "tauwalk/steering/steering.h"
#include "tauwalk/world/world.h"

namespace tauwalk::sim {

// Landing foot centre ahead of the pelvis at heel strike, in normal steps: the pelvis is midway
// between the feet at each heel strike.
inline constexpr double kLandingReachSteps = 0.5;
// Among others, a step may be faster than the last by at most this fraction of the walker's
// speed (about 0.6 m/s^2 at 1.3 m/s): a walker gathers speed over steps, and so can be foreseen.
// [fraction]
inline constexpr double kSpeedUpPerStep = 0.25;
// Packed in a stream (steering::SocialWalker::stream), people keep up with the one ahead as it
// moves off, on shorter, quicker steps (body::kLongestPackedStepTimeS): up to this. [fraction]
inline constexpr double kSpeedUpPerStepInStream = 0.45;
// At most this many neighbours, the nearest, are weighed for a step: people attend to those
// around them, not to a whole crowd (RVO2 weighs 10 by default, DetourCrowd 6). No SteerSuite
// case of up to 20 agents has more.
inline constexpr std::size_t kMostNeighbours = 20;

// What stays the same for an actor all its walk, worked out once when the crowd is made. Cold.
struct WalkerSetup {
  const scene::ActorDesc* desc = nullptr;
  body::Body body;
  double max_time_s = 0.0;       // It gives up then. [s]
  double look_interval_s = 0.0;  // How often, waiting for others, it looks again. [s]
  // What it looks out for (what the route was not planned around), and how far: where a decision
  // is possible. [m]
  world::ObstacleSet perceived = world::ObstacleSet::kAll;
  double perceived_within_m = 0.0;
  affordance::BodyLimits limits;
  // The steering clearances kept from planned obstacles: the route's, not the walk-around's.
  steering::SteeringConfig along_route;
  bool routed = false;  // Its route was planned on the navigation mesh.
};

// kWaiting: stopped for another walker, standing until the way clears.
enum class Phase : std::uint8_t { kStanding, kWalking, kFinalStep, kClosingStep, kWaiting, kDone };

// Where an actor is in its walk: what every update reads. Hot.
struct WalkerMotion {
  Phase phase = Phase::kStanding;
  // The root segment in progress, from root.from, reaching heading `segment_end_yaw` after
  // `segment_duration` s, where it is at `segment_end_position`.
  record::RootArc root;
  double segment_end_yaw = 0.0;
  double segment_duration = 0.0;
  Vec2 segment_end_position = Vec2::Zero();
  double next_footfall_s = 0.0;
  Vec2 planted[2] = {Vec2::Zero(), Vec2::Zero()};  // Left, right foot centres. [m] [world]
  record::Foot last_landed = record::Foot::kLeft;
  int footfalls = 0;  // Landed since it last stood.
  int restarts = 0;   // Times it set off again after stopping short of the goal.
  // The closing step under way ends in a wait and a fresh look (a stop to let someone by, a turn
  // on the spot), not in setting off again at once.
  bool wait_after_closing = false;
  bool off_route = false;    // Took a way out from others: plan the route again.
  double next_look_s = 0.0;  // When, waiting, it next looks whether the way is clear. [s]
};

// One actor's entries in the crowd's arrays.
struct WalkerParts {
  WalkerSetup* setup = nullptr;
  WalkerMotion* motion = nullptr;
  navigation::RouteFollower* route = nullptr;
  affordance::ObstacleVerdicts* verdicts = nullptr;
  steering::SteeringState* steering = nullptr;
  gait::CrossingTracker* gait = nullptr;
  record::ActorRecord* record = nullptr;
};

// The others as every walker sees them at the step's start: `crowd` (this one at `self`), and the
// same hashed by place. Only read, so that the update depends on no actor order.
struct OthersView {
  std::span<const steering::Neighbour> crowd;
  const CrowdGrid* grid = nullptr;
  std::size_t self = 0;
};

// Room an update works in, one per thread, reused by every actor it updates.
struct Workspace {
  Workspace();
  std::vector<perception::Percept> percepts;
  std::vector<ObstacleId> ids;
  std::vector<ObstacleId> planned_ids;
  std::vector<std::uint32_t> near_ids;
  std::vector<steering::Neighbour> neighbours;
};

// From the start through the waypoints to the goal, in straight lines. [m]
double StraightPathLength(const scene::ActorDesc& desc);

// Fills one actor's parts at the start of its walk: its setup, its route (planned on `navmesh`,
// or straight lines between the waypoints without one), its record's room.
void InitWalker(const WalkerParts& parts, ActorId id, const scene::ActorDesc& desc,
                const body::Body& body, const world::World& world,
                const navigation::NavMesh* navmesh, const SimConfig& config);

class Walker {
 public:
  Walker(const WalkerParts& parts, const world::World& world, const SimConfig& config)
      : setup_(*parts.setup),
        desc_(*parts.setup->desc),
        body_(parts.setup->body),
        m_(*parts.motion),
        route_(*parts.route),
        verdicts_(*parts.verdicts),
        steering_(*parts.steering),
        gait_(*parts.gait),
        record_(*parts.record),
        world_(world),
        config_(config) {}

  // Advances from t to t + dt: perceives at t, decides, then handles every footfall in (t, t + dt].
  void Tick(double t, double dt, const OthersView& others, Workspace& work);
  // How this actor shows itself to the others at time t.
  steering::Neighbour View(double t) const;
  bool done() const { return m_.phase == Phase::kDone; }
  // Ends the walk of an actor still walking at `end_time` (out of time).
  void Stop(double end_time);

 private:
  record::RootKey RootAtTime(double t) const;
  // Starts the root segment from `start` toward heading `end_yaw`, `duration` long.
  void SetSegment(const record::RootKey& start, double end_yaw, double duration);
  void Perceive(double t, double dt);
  void Start(double t);
  void OnFootfall(double t);
  void End(double t, record::EndReason reason);
  // Stands at `root` from t until a step is safe.
  void Wait(double t, const record::RootKey& root);
  // With a bounded history (SimConfig::history_steps), lets the oldest of the record go.
  void ForgetOldest();

  // The coming step (walker_step.cc): its heading (route, detours, the planned obstacles, the
  // others), its kind (setting off, walking, slowing, the last step, the closing one), its length
  // and its footstep.
  void PlanNextStep(double t);
  struct Heading;
  Heading ChooseHeading(const record::RootKey& root, double crowding);
  // Where the route has the walker head from `position`: its pursuit point, or, packed in a
  // crowd, the furthest corner it can walk to straight.
  Vec2 RouteTarget(const Vec2& position, double crowding);
  // Whether the walker can walk straight from `from` to `to`, keeping the route's clearance (as a
  // crowd at `crowding` has it) from what the route was planned around.
  bool StraightWayIsClear(const Vec2& from, const Vec2& to, double crowding);
  // Whether a walker standing at `from`, facing `facing`, can set off along `heading` with its
  // body no more than brushing the planned obstacles, over its first step and the closing step
  // after it.
  bool FirstStepIsClear(const Vec2& from, const Vec2& facing, const Vec2& heading);
  // The planned obstacles within `radius_m` of `center`, in work_->planned_ids.
  std::span<const ObstacleId> PlannedWithin(const Vec2& center, double radius_m);
  // The step among the others; false when the walker stands waiting instead.
  bool StepAmongOthers(double t, const record::RootKey& root, Heading& h);
  // The others weighed for the coming step, added to work_->neighbours.
  void GatherNeighbours(const record::RootKey& root);
  // Lets go what is walked around and no longer in the way, and what both feet are past.
  void LetGoPassedObstacles(const record::RootKey& root, const Heading& h);
  // How the coming step goes: its duration and the pelvis' speed, and where its foot lands when
  // that is not a step ahead of the pelvis (the last step, the closing one). Sets the phase.
  struct Stride {
    double duration = 0.0;          // [s]
    double speed = 0.0;             // Of the pelvis. [m/s]
    bool explicit_landing = false;  // The foot lands `land_along` ahead of the pelvis now.
    double land_along = 0.0;        // [m]
    // Otherwise it lands this far ahead of where the pelvis ends the step. [m]
    double reach = 0.0;
  };
  Stride ChooseStride(double t, const record::RootKey& root, const Heading& h, double foot_along);
  // Starts the coming step: its root segment and its footstep.
  void CommitStep(double t, record::RootKey root, const Heading& h);

  const WalkerSetup& setup_;
  const scene::ActorDesc& desc_;
  const body::Body& body_;
  WalkerMotion& m_;
  navigation::RouteFollower& route_;
  affordance::ObstacleVerdicts& verdicts_;
  steering::SteeringState& steering_;
  gait::CrossingTracker& gait_;
  record::ActorRecord& record_;
  const world::World& world_;
  const SimConfig& config_;
  // Valid during Tick.
  const OthersView* others_ = nullptr;
  Workspace* work_ = nullptr;
};

}  // namespace tauwalk::sim
