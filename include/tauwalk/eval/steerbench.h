// SteerBench-comparable scores, measured on the locomotion record and the world geometry alone, so
// a tauwalk run can be set beside the steering algorithms scored with SteerSuite.
//
// Sources. SteerBench is Singh, Kapadia, Faloutsos & Reinman, "SteerBench: a benchmark suite for
// evaluating steering behaviors", Computer Animation and Virtual Worlds, 2009 (CASA 2008). The
// exact definitions below are those of SteerSuite's SteerLib as released
// (github.com/SteerSuite/Release):
// the per-frame metrics of steerlib/src/AgentMetricsCollector.cpp (AgentMetricsCollector::update),
// the constants of steerlib/include/benchmarking/AgentMetricsCollector.h (E_S, E_W, MASS,
// COLLISION_EPSILON), the composite score of steerlib/src/CompositeTechnique02.cpp, and SteerSim's
// default fixed frame rate, DEFAULT_FIXED_FPS 20, in steerlib/src/SimulationOptions.cpp.
//
// Sampling. SteerLib measures an agent once per simulation frame, 20 frames per second by default.
// The tauwalk root moves continuously (arcs between keys, record::RootAt), so it is resampled at that
// rate: samples p_0..p_N at t_k = t_start + k / 20 s, the last one clamped to the actor's end (so
// the final frame is shorter when the walk is not a whole number of frames). Frame k (1..N) runs
// from t_{k-1} to t_k, dt_k = t_k - t_{k-1}, with velocity v_k = (p_k - p_{k-1}) / dt_k. An actor
// spans t_start = its first root key to t_end = the later of its last root key and
// ActorRecord::time_s.
//
// Per actor (SteerLib's AgentMetrics field in brackets):
// - time_s = sum dt_k = t_end - t_start [totalTimeEnabled]. [s]
// - distance_m = sum |p_k - p_{k-1}| [totalDistanceTraveled]. [m]
// - effort_j_per_kg = sum (e_s + e_w |v_k|^2) dt_k, e_s = 2.23 J/(kg s), e_w = 1.26 J s/(kg m^2):
//   the metabolic energy of walking per kg of body mass [pleEnergy with MASS 1; E_S, E_W, the
//   constants of the PLEdestrians least-effort model, Guy et al., SCA 2010]. [J/kg]
// - kinetic_energy_sum = sum_k 0.5 |v_k|^2 [sumTotalOfInstantaneousKineticEnergies]: a per-frame
//   sum with unit mass, not a time integral (SteerLib's own comment calls it time dependent; at
//   20 Hz it is 20 x the integral of 0.5|v|^2 dt). This, not effort, is composite02's energy term.
//   [m^2/s^2, summed over frames]
// - acceleration_sum = sum_k |v_k - v_{k-1}| / dt_k [sumTotalOfInstantaneousAcceleration]: a
//   per-frame sum of acceleration magnitudes; the first frame has no earlier velocity and adds 0,
//   as in SteerLib. composite02's acceleration term. [m/s^2, summed over frames]
// - total_acceleration_mps = sum_k |v_k - v_{k-1}| [totalAcceleration, "total (integral)
//   acceleration"]. [m/s]
// - speed_change_mps = sum_k ||v_k| - |v_{k-1}|| [totalChangeInSpeed]. [m/s]
// - degrees_turned_deg = sum_k |angle between the headings at t_{k-1} and t_k| [totalDegreesTurned,
//   measured on the agent's forward direction: here the root's yaw]. [deg]
// - collisions [numUniqueCollisions = getNumThresholdedCollisions(0, 0)]: a collision begins at a
//   sample where the actor's body disc penetrates an object by more than
//   kSteerBenchCollisionEpsilonM and did not at the previous sample; it counts once however long
//   it lasts, and again if the actor leaves and comes back. The body disc is centred on the root
//   with radius half the shoulder width (body::Body::half_width(); SteerSuite's agents are discs
//   too, of the radius their test case gives). The objects:
//   (a) obstacles the actor cannot step over: height >= SteerBenchConfig::max_height_over_leg x
//       its leg length (the step-over affordance limit, 0.4 L). Penetration: radius - distance to
//       the footprint. Lower obstacles, which the actor may step over, are NOT counted;
//   (b) other actors, at their root position at the same instant, while they are in the run
//       (their own t_start to t_end; SteerSuite disables an agent that has finished). Penetration:
//       the sum of the two radii - the distance between the roots. Each of the two counts it.
// - composite02 = 50 collisions + 1 time_s + 1 kinetic_energy_sum + 1 acceleration_sum
//   [CompositeBenchmarkTechnique02: weights alpha 50, beta 1, gamma 1, delta 1, on
//   getNumThresholdedCollisions(0, 0), totalTimeEnabled, sumTotalOfInstantaneousKineticEnergies and
//   sumTotalOfInstantaneousAcceleration]. Lower is better.
// - length_ratio = distance_m / reference_length_m. Not a SteerLib figure: the reference is the
//   shortest path when the caller supplies one (SteerBenchRoute::shortest_path_m, from navigation),
//   otherwise the straight line from the first root position through the actor's waypoints to its
//   goal; `reference` says which.
// A frame shorter than 1 / 20 s (only ever the last) adds its per-frame terms (kinetic_energy_sum,
// acceleration_sum) in proportion to its length; every whole frame adds them exactly as SteerLib.
// The run's mean is the plain mean over actors of each figure; its composite02 is the same weighted
// sum of the mean figures, which is the mean of the actors' scores (SteerLib's
// _computeTotalBenchmarkScore). Figures with nothing to measure are 0, never NaN.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "tauwalk/affordance/affordance.h"
#include "tauwalk/core/vec.h"
#include "tauwalk/scene/scene_desc.h"
#include "tauwalk/record/locomotion_record.h"
#include "tauwalk/world/world.h"

namespace tauwalk::eval {

// SteerSim's default fixed frame rate, at which SteerLib measures agents. [Hz]
inline constexpr double kSteerBenchSampleRateHz = 20.0;
// SteerLib's COLLISION_EPSILON: a penetration must exceed this to be a collision. [m]
inline constexpr double kSteerBenchCollisionEpsilonM = 0.001;
// PLE metabolic constants (SteerLib's E_S and E_W): standing [J/(kg s)] and walking [J s/(kg m^2)].
inline constexpr double kEffortStandingJPerKgS = 2.23;
inline constexpr double kEffortWalkingJSPerKgM2 = 1.26;
// CompositeBenchmarkTechnique02's weights.
inline constexpr double kComposite02CollisionWeight = 50.0;    // alpha
inline constexpr double kComposite02TimeWeight = 1.0;          // beta
inline constexpr double kComposite02EnergyWeight = 1.0;        // gamma
inline constexpr double kComposite02AccelerationWeight = 1.0;  // delta

struct SteerBenchConfig {
  // An obstacle is counted for collisions when height / leg length is at least this: the step-over
  // affordance limit. Pass the run's affordance config to score it as it was simulated. (0, 0.88]
  double max_height_over_leg = affordance::AffordanceConfig{}.max_height_over_leg;
};

// What an actor's path is compared with for length_ratio. Actor i of the run takes routes[i].
struct SteerBenchRoute {
  // Length of the shortest path from start to goal, from the navigation module. [m] [finite, >= 0]
  // Absent: the straight line through `waypoints` is used.
  std::optional<double> shortest_path_m;
  std::vector<Vec2> waypoints;  // The scene's waypoints, before the goal. [m] [world]
};

enum class ReferencePath : std::uint8_t {
  kShortestPath,  // SteerBenchRoute::shortest_path_m
  kStraightLine,  // first root position to goal
  kViaWaypoints,  // first root position, straight through each waypoint, to goal
};
// "shortest_path", "straight_line", "straight_line_via_waypoints".
const char* ReferencePathName(ReferencePath r);

enum class SteerBenchCollisionKind : std::uint8_t { kObstacle, kActor };
// "obstacle", "actor".
const char* SteerBenchCollisionKindName(SteerBenchCollisionKind k);

// One unique collision: from the sample the bodies first overlap to the one they part.
struct SteerBenchCollision {
  SteerBenchCollisionKind kind = SteerBenchCollisionKind::kObstacle;
  std::string with;      // The obstacle's scene id, or the other actor's id.
  double t_s = 0.0;      // Its first sample. [s]
  double depth_m = 0.0;  // Deepest penetration while it lasted. [m]
};

// The figures of the motion: an actor's, or their mean over the run.
struct SteerBenchMotion {
  double time_s = 0.0;                  // [s]
  double distance_m = 0.0;              // [m]
  double length_ratio = 0.0;            // distance / reference; 0 when the reference is 0.
  double effort_j_per_kg = 0.0;         // [J/kg]
  double kinetic_energy_sum = 0.0;      // [m^2/s^2, summed over frames]
  double acceleration_sum = 0.0;        // [m/s^2, summed over frames]
  double total_acceleration_mps = 0.0;  // [m/s]
  double speed_change_mps = 0.0;        // [m/s]
  double degrees_turned_deg = 0.0;      // [deg]
  double composite02 = 0.0;
};

struct SteerBenchActorScore : SteerBenchMotion {
  std::string id;
  double body_radius_m = 0.0;  // The body disc: half the shoulder width. [m]
  int obstacle_collisions = 0;
  int actor_collisions = 0;
  int collisions() const { return obstacle_collisions + actor_collisions; }
  ReferencePath reference = ReferencePath::kStraightLine;
  double reference_length_m = 0.0;                    // [m]
  std::vector<SteerBenchCollision> collision_events;  // By time, then kind, then object.
};

// Means over the actors (all 0 for a run without actors).
struct SteerBenchMean : SteerBenchMotion {
  int actors = 0;
  double collisions = 0.0;
  double obstacle_collisions = 0.0;
  double actor_collisions = 0.0;
};

struct SteerBenchScores {
  double max_height_over_leg = 0.0;          // The config it was scored with.
  std::vector<SteerBenchActorScore> actors;  // In the record's actor order.
  SteerBenchMean mean;
};

// Scores every actor of `run` in `world`. Actor i takes routes[i] when i < routes.size(), else no
// shortest path and no waypoints. Same input, same output. Cost: per actor, one disc query per
// sample; between actors, a bounding-box test per pair and a per-sample check only for the pairs
// whose boxes and time spans overlap (fine for tens to hundreds of actors; not a crowd broad
// phase).
SteerBenchScores ScoreSteerBench(const world::World& world, const record::RunRecord& run,
                                 std::span<const SteerBenchRoute> routes = {},
                                 const SteerBenchConfig& config = {});

// One route per actor of `scene` (scene order, as in the record): its waypoints, no shortest path.
std::vector<SteerBenchRoute> RoutesFromScene(const scene::SceneDesc& scene);

// The composite02 score of the four SteerLib terms.
double Composite02(double collisions, double time_s, double kinetic_energy_sum,
                   double acceleration_sum);

}  // namespace tauwalk::eval
