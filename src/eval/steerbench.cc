#include "tauwalk/eval/steerbench.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <tuple>
#include <utility>

#include "tauwalk/core/assert.h"

namespace tauwalk::eval {
namespace {

using record::ActorRecord;

// Slack when counting frames, so that a walk lasting a whole number of frames (up to rounding) does
// not get a last frame of a few nanoseconds, whose velocity would be all rounding error. [frames]
constexpr double kFrameSlack = 1e-6;
// The step-over affordance's range (affordance.h: up to the 0.88 L a person can step up).
constexpr double kMaxStepOverLimit = 0.88;

// Samples per chunk of a track: actors are compared sample by sample only over chunks whose boxes
// meet, so that a crowd costs about what its close encounters cost.
constexpr std::size_t kChunkSamples = 40;

struct Box {
  Vec2 lo = Vec2::Zero();
  Vec2 hi = Vec2::Zero();
  bool Meets(const Box& b) const {
    return lo.x() <= b.hi.x() && b.lo.x() <= hi.x() && lo.y() <= b.hi.y() && b.lo.y() <= hi.y();
  }
};

// An actor's root resampled at kSteerBenchSampleRateHz: what SteerLib would have seen of it, frame
// by frame.
struct Track {
  double start = 0.0;
  double end = 0.0;
  double radius = 0.0;  // Body disc. [m]
  std::vector<double> t;
  std::vector<Vec2> position;
  std::vector<double> yaw;
  // A box holding every disc the body occupies between t.front() and t.back(), samples or not.
  Vec2 lo = Vec2::Zero();
  Vec2 hi = Vec2::Zero();

  // Per kChunkSamples samples, a box holding the body at each of them and between them.
  std::vector<Box> chunks;

  bool Present(double time) const { return !t.empty() && time >= start && time <= end; }
  // Whether the body may be within `box` at a sample time in [t0, t1].
  bool MayMeet(const Box& box, double t0, double t1) const {
    if (t.empty() || t1 < start || t0 > end) return false;
    const auto chunk_at = [&](double time) {
      const double k = std::floor((std::clamp(time, start, end) - start) * kSteerBenchSampleRateHz);
      return std::min(static_cast<std::size_t>(k) / kChunkSamples, chunks.size() - 1);
    };
    for (std::size_t c = chunk_at(t0); c <= chunk_at(t1); ++c) {
      if (chunks[c].Meets(box)) return true;
    }
    return false;
  }
};

Track MakeTrack(const ActorRecord& actor) {
  Track track;
  track.radius = actor.body.half_width();
  if (actor.root.empty()) return track;
  track.start = actor.root.front().t;
  track.end = std::max(actor.root.back().t, actor.time_s);
  const double span = std::max(track.end - track.start, 0.0);
  const auto frames = static_cast<std::size_t>(
      std::max(std::ceil(span * kSteerBenchSampleRateHz - kFrameSlack), 0.0));
  track.t.reserve(frames + 1);
  track.position.reserve(frames + 1);
  track.yaw.reserve(frames + 1);
  for (std::size_t k = 0; k <= frames; ++k) {
    // Each time from its frame index, not by accumulation, so the frames do not drift; the last one
    // is the end itself (a shorter frame when the span is not a whole number of frames).
    const double time =
        k == frames ? track.end : track.start + static_cast<double>(k) / kSteerBenchSampleRateHz;
    const record::RootKey root = record::RootAt(actor, time);
    track.t.push_back(time);
    track.position.push_back(root.position);
    track.yaw.push_back(root.yaw);
  }
  // Between two samples the root is at most half a frame of its fastest speed from one of them.
  double max_speed = 0.0;
  for (const record::RootKey& key : actor.root) max_speed = std::max(max_speed, std::abs(key.speed));
  const double grow = track.radius + max_speed / kSteerBenchSampleRateHz;
  track.lo = track.position.front();
  track.hi = track.position.front();
  for (const Vec2& p : track.position) {
    track.lo = track.lo.cwiseMin(p);
    track.hi = track.hi.cwiseMax(p);
  }
  track.lo.array() -= grow;
  track.hi.array() += grow;
  for (std::size_t first = 0; first < track.position.size(); first += kChunkSamples) {
    Box box{track.position[first], track.position[first]};
    const std::size_t last = std::min(first + kChunkSamples, track.position.size());
    for (std::size_t k = first; k < last; ++k) {
      box.lo = box.lo.cwiseMin(track.position[k]);
      box.hi = box.hi.cwiseMax(track.position[k]);
    }
    // Grown like the whole track's box: another actor is looked up between its own samples.
    box.lo.array() -= grow;
    box.hi.array() += grow;
    track.chunks.push_back(box);
  }
  return track;
}

bool BoxesOverlap(const Track& a, const Track& b) {
  return a.lo.x() <= b.hi.x() && b.lo.x() <= a.hi.x() && a.lo.y() <= b.hi.y() &&
         b.lo.y() <= a.hi.y();
}

// ---------------------------------------------------------------- motion

// Time, distance, effort, energy, acceleration and turning over the frames of `track`, as
// AgentMetricsCollector::update accumulates them (steerbench.h). A frame shorter than 1 / 20 s
// (only ever the last) adds its per-frame terms in proportion to its length, so that a sum over
// frames stays rate x a time integral and a last frame of a microsecond cannot dominate it.
void MeasureMotion(const Track& track, SteerBenchActorScore& score) {
  if (track.t.empty()) return;
  score.time_s = track.end - track.start;
  Vec2 previous_velocity = Vec2::Zero();
  bool has_previous = false;
  for (std::size_t k = 1; k < track.t.size(); ++k) {
    const double dt = track.t[k] - track.t[k - 1];
    if (dt <= 0.0) continue;
    const double frame_share = dt * kSteerBenchSampleRateHz;
    const Vec2 displacement = track.position[k] - track.position[k - 1];
    const Vec2 velocity = displacement / dt;
    const double speed_squared = velocity.squaredNorm();
    score.distance_m += displacement.norm();
    score.effort_j_per_kg +=
        (kEffortStandingJPerKgS + kEffortWalkingJSPerKgM2 * speed_squared) * dt;
    score.kinetic_energy_sum += 0.5 * speed_squared * frame_share;
    if (has_previous) {
      const double change = (velocity - previous_velocity).norm();
      score.total_acceleration_mps += change;
      score.acceleration_sum += change / dt * frame_share;
      score.speed_change_mps += std::abs(velocity.norm() - previous_velocity.norm());
    }
    score.degrees_turned_deg += RadToDeg(std::abs(WrapAngle(track.yaw[k] - track.yaw[k - 1])));
    previous_velocity = velocity;
    has_previous = true;
  }
}

// ---------------------------------------------------------------- collisions

// A collision before it is named: the object's index (obstacle id or actor index).
struct CollisionEvent {
  SteerBenchCollisionKind kind = SteerBenchCollisionKind::kObstacle;
  std::uint32_t object = 0;
  double t_s = 0.0;
  double depth_m = 0.0;
};

// The objects overlapped at the previous sample, sorted by object, each with its open event.
using OpenCollisions = std::vector<std::pair<std::uint32_t, std::size_t>>;

// Records that the body penetrates `object` by `depth` at time `t`: a new unique collision unless
// it already did at the previous sample (SteerLib's _checkAndUpdateOneCollision). Objects must come
// in increasing order within one sample.
void Touch(SteerBenchCollisionKind kind, std::uint32_t object, double t, double depth,
           const OpenCollisions& open, OpenCollisions& next, std::vector<CollisionEvent>& events) {
  const auto it = std::lower_bound(open.begin(), open.end(), object,
                                   [](const std::pair<std::uint32_t, std::size_t>& o,
                                      std::uint32_t key) { return o.first < key; });
  if (it != open.end() && it->first == object) {
    events[it->second].depth_m = std::max(events[it->second].depth_m, depth);
    next.emplace_back(object, it->second);
  } else {
    events.push_back({kind, object, t, depth});
    next.emplace_back(object, events.size() - 1);
  }
}

// (a) Obstacles the actor cannot step over.
int FindObstacleCollisions(const world::World& world, const ActorRecord& actor, const Track& track,
                           double max_height_over_leg, std::vector<ObstacleId>& candidates,
                           std::vector<CollisionEvent>& events) {
  const std::size_t before = events.size();
  const double min_height = max_height_over_leg * actor.body.leg_length;
  OpenCollisions open;
  OpenCollisions next;
  for (std::size_t k = 0; k < track.t.size(); ++k) {
    next.clear();
    world.QueryDisc(track.position[k], track.radius, candidates);  // by id
    for (ObstacleId id : candidates) {
      const world::Obstacle& o = world.obstacle(id);
      if (o.height < min_height) continue;  // one it may step over: not counted
      const double depth = track.radius - world::DistanceTo(o, track.position[k]);
      if (depth > kSteerBenchCollisionEpsilonM) {
        Touch(SteerBenchCollisionKind::kObstacle, id.index(), track.t[k], depth, open, next,
              events);
      }
    }
    std::swap(open, next);
  }
  return static_cast<int>(events.size() - before);
}

// (b) Other actors, at the same instant, while they are in the run.
int FindActorCollisions(const record::RunRecord& run, const std::vector<Track>& tracks,
                        std::size_t self, std::vector<CollisionEvent>& events) {
  const Track& track = tracks[self];
  if (track.t.empty()) return 0;
  std::vector<std::uint32_t> others;  // could meet this actor: spans and boxes overlap
  for (std::size_t j = 0; j < tracks.size(); ++j) {
    const Track& other = tracks[j];
    if (j == self || other.t.empty()) continue;
    if (other.end < track.start || other.start > track.end || !BoxesOverlap(track, other)) continue;
    others.push_back(static_cast<std::uint32_t>(j));
  }
  if (others.empty()) return 0;
  const std::size_t before = events.size();
  OpenCollisions open;
  OpenCollisions next;
  std::vector<std::uint32_t> near;  // others that may meet it within the chunk
  for (std::size_t k = 0; k < track.t.size(); ++k) {
    if (k % kChunkSamples == 0) {
      const std::size_t last = std::min(k + kChunkSamples, track.t.size()) - 1;
      near.clear();
      for (std::uint32_t j : others) {
        if (tracks[j].MayMeet(track.chunks[k / kChunkSamples], track.t[k], track.t[last])) {
          near.push_back(j);
        }
      }
    }
    next.clear();
    const double t = track.t[k];
    for (std::uint32_t j : near) {
      const Track& other = tracks[j];
      if (!other.Present(t)) continue;
      const Vec2 there = record::RootAt(run.actors[j], t).position;
      const double depth = track.radius + other.radius - (track.position[k] - there).norm();
      if (depth > kSteerBenchCollisionEpsilonM) {
        Touch(SteerBenchCollisionKind::kActor, j, t, depth, open, next, events);
      }
    }
    std::swap(open, next);
  }
  return static_cast<int>(events.size() - before);
}

std::vector<SteerBenchCollision> NameEvents(std::vector<CollisionEvent> events,
                                            const world::World& world, const record::RunRecord& run) {
  std::sort(events.begin(), events.end(), [](const CollisionEvent& a, const CollisionEvent& b) {
    return std::make_tuple(a.t_s, static_cast<int>(a.kind), a.object) <
           std::make_tuple(b.t_s, static_cast<int>(b.kind), b.object);
  });
  std::vector<SteerBenchCollision> named;
  named.reserve(events.size());
  for (const CollisionEvent& e : events) {
    const std::string& with = e.kind == SteerBenchCollisionKind::kObstacle
                                  ? world.obstacle(ObstacleId(e.object)).name
                                  : run.actors[e.object].name;
    named.push_back({e.kind, with, e.t_s, e.depth_m});
  }
  return named;
}

// ---------------------------------------------------------------- reference path

void MeasureReference(const ActorRecord& actor, const SteerBenchRoute* route,
                      SteerBenchActorScore& score) {
  if (route != nullptr && route->shortest_path_m) {
    TAUWALK_ASSERT(std::isfinite(*route->shortest_path_m) && *route->shortest_path_m >= 0.0);
    score.reference = ReferencePath::kShortestPath;
    score.reference_length_m = *route->shortest_path_m;
  } else {
    Vec2 at = actor.root.empty() ? Vec2(0.5 * (actor.stance_left + actor.stance_right))
                                 : actor.root.front().position;
    double length = 0.0;
    const bool via_waypoints = route != nullptr && !route->waypoints.empty();
    if (via_waypoints) {
      for (const Vec2& w : route->waypoints) {
        TAUWALK_ASSERT(IsFinite(w));
        length += (w - at).norm();
        at = w;
      }
    }
    length += (actor.goal - at).norm();
    score.reference = via_waypoints ? ReferencePath::kViaWaypoints : ReferencePath::kStraightLine;
    score.reference_length_m = length;
  }
  score.length_ratio =
      score.reference_length_m > 0.0 ? score.distance_m / score.reference_length_m : 0.0;
}

SteerBenchMean MeanOf(const std::vector<SteerBenchActorScore>& actors) {
  SteerBenchMean mean;
  mean.actors = static_cast<int>(actors.size());
  if (actors.empty()) return mean;
  // The motion figures averaged (composite02 is worked out from the means below).
  constexpr std::array<double SteerBenchMotion::*, 9> kAveraged = {
      &SteerBenchMotion::time_s,
      &SteerBenchMotion::distance_m,
      &SteerBenchMotion::length_ratio,
      &SteerBenchMotion::effort_j_per_kg,
      &SteerBenchMotion::kinetic_energy_sum,
      &SteerBenchMotion::acceleration_sum,
      &SteerBenchMotion::total_acceleration_mps,
      &SteerBenchMotion::speed_change_mps,
      &SteerBenchMotion::degrees_turned_deg};
  for (const SteerBenchActorScore& a : actors) {
    mean.collisions += a.collisions();
    mean.obstacle_collisions += a.obstacle_collisions;
    mean.actor_collisions += a.actor_collisions;
    for (double SteerBenchMotion::*figure : kAveraged) mean.*figure += a.*figure;
  }
  const double n = static_cast<double>(actors.size());
  mean.collisions /= n;
  mean.obstacle_collisions /= n;
  mean.actor_collisions /= n;
  for (double SteerBenchMotion::*figure : kAveraged) mean.*figure /= n;
  // SteerLib's total score: the weights applied to the means (the mean of the actors' scores).
  mean.composite02 =
      Composite02(mean.collisions, mean.time_s, mean.kinetic_energy_sum, mean.acceleration_sum);
  return mean;
}

}  // namespace

const char* ReferencePathName(ReferencePath r) {
  switch (r) {
    case ReferencePath::kShortestPath:
      return "shortest_path";
    case ReferencePath::kStraightLine:
      return "straight_line";
    case ReferencePath::kViaWaypoints:
      return "straight_line_via_waypoints";
  }
  return "unknown";
}

const char* SteerBenchCollisionKindName(SteerBenchCollisionKind k) {
  switch (k) {
    case SteerBenchCollisionKind::kObstacle:
      return "obstacle";
    case SteerBenchCollisionKind::kActor:
      return "actor";
  }
  return "unknown";
}

double Composite02(double collisions, double time_s, double kinetic_energy_sum,
                   double acceleration_sum) {
  return kComposite02CollisionWeight * collisions + kComposite02TimeWeight * time_s +
         kComposite02EnergyWeight * kinetic_energy_sum +
         kComposite02AccelerationWeight * acceleration_sum;
}

SteerBenchScores ScoreSteerBench(const world::World& world, const record::RunRecord& run,
                                 std::span<const SteerBenchRoute> routes,
                                 const SteerBenchConfig& config) {
  TAUWALK_ASSERT(std::isfinite(config.max_height_over_leg) && config.max_height_over_leg > 0.0 &&
                 config.max_height_over_leg <= kMaxStepOverLimit);
  SteerBenchScores scores;
  scores.max_height_over_leg = config.max_height_over_leg;

  // Every track first: an actor's collisions with the others read their tracks.
  std::vector<Track> tracks;
  tracks.reserve(run.actors.size());
  for (const ActorRecord& actor : run.actors) tracks.push_back(MakeTrack(actor));

  std::vector<ObstacleId> candidates;  // reused by every query
  std::vector<CollisionEvent> events;
  scores.actors.reserve(run.actors.size());
  for (std::size_t i = 0; i < run.actors.size(); ++i) {
    const ActorRecord& actor = run.actors[i];
    SteerBenchActorScore score;
    score.id = actor.name;
    score.body_radius_m = tracks[i].radius;
    MeasureMotion(tracks[i], score);
    MeasureReference(actor, i < routes.size() ? &routes[i] : nullptr, score);
    events.clear();
    score.obstacle_collisions = FindObstacleCollisions(
        world, actor, tracks[i], config.max_height_over_leg, candidates, events);
    score.actor_collisions = FindActorCollisions(run, tracks, i, events);
    score.collision_events = NameEvents(std::move(events), world, run);
    score.composite02 = Composite02(score.collisions(), score.time_s, score.kinetic_energy_sum,
                                    score.acceleration_sum);
    scores.actors.push_back(std::move(score));
  }
  scores.mean = MeanOf(scores.actors);
  return scores;
}

std::vector<SteerBenchRoute> RoutesFromScene(const scene::SceneDesc& scene) {
  std::vector<SteerBenchRoute> routes;
  routes.reserve(scene.actors.size());
  for (const scene::ActorDesc& actor : scene.actors)
    routes.push_back({std::nullopt, actor.waypoints});
  return routes;
}

}  // namespace tauwalk::eval
