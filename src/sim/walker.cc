#include "sim/walker.h"

#include <algorithm>
#include <cmath>
#include <span>
#include <string>

namespace tauwalk::sim {
namespace {

// A walker standing for others looks again about this often, as people glance up while they wait;
// each at its own pace (kWaitLookSpread either way), so that walkers who stopped together do not
// all set off at the same instant into the same gap. [s]
constexpr double kWaitLookS = 0.2;
constexpr double kWaitLookSpread = 0.25;
// How many times a walker that stopped short of its goal sets off again before it gives up.
constexpr int kMaxRestarts = 5;
// Room for decisions and crossings; a bounded history keeps the last kDecisionsKept of each once
// the room is full.
constexpr std::size_t kDecisionsReserved = 16;
constexpr std::size_t kDecisionsKept = 8;
// The record is reserved for this many times the steps of the route. [>= 1]
constexpr double kRecordSpare = 1.5;
// The others on the grid cells round a walker, before those out of range are dropped: a crowd of
// about 0.3 people per m² over the 9 cells of 10 m (a denser one grows the buffer, once).
constexpr std::size_t kNearIdsReserved = 256;

// A number in [0, 1) from the actor's id: the same for the same id, whatever the actor order.
// FNV-1a over the characters, then MurmurHash3's 64-bit finaliser: FNV alone leaves ids that differ
// only in their last character ("agent_0", "agent_1") within 2^-20 of each other in the high bits.
double IdFraction(const std::string& id) {
  std::uint64_t h = 14695981039346656037ULL;
  for (const char c : id) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ULL;
  }
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdULL;
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ULL;
  h ^= h >> 33;
  return static_cast<double>(h >> 11) / 9007199254740992.0;  // 2^53
}

// Along a polyline. [m]
double PolylineLength(std::span<const Vec2> points) {
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  return length;
}

}  // namespace

double StraightPathLength(const scene::ActorDesc& desc) {
  double length = 0.0;
  Vec2 at = desc.start;
  for (const Vec2& w : desc.waypoints) {
    length += (w - at).norm();
    at = w;
  }
  return length + (desc.goal - at).norm();
}

Workspace::Workspace() {
  percepts.reserve(16);
  ids.reserve(32);
  planned_ids.reserve(32);
  near_ids.reserve(kNearIdsReserved);
  neighbours.reserve(kMostNeighbours);
}

void InitWalker(const WalkerParts& parts, ActorId id, const scene::ActorDesc& desc,
                const body::Body& body, const world::World& world,
                const navigation::NavMesh* navmesh, const SimConfig& config) {
  WalkerSetup& setup = *parts.setup;
  record::ActorRecord& record = *parts.record;
  setup.desc = &desc;
  setup.body = body;
  setup.routed = navmesh != nullptr;
  record.id = id;
  record.name = desc.id;
  record.body = body;
  record.goal = desc.goal;
  record.start_time_s = desc.start_time;
  *parts.verdicts = affordance::ObstacleVerdicts(world.obstacles().size());
  *parts.gait = gait::CrossingTracker(world.obstacles().size());
  setup.look_interval_s = kWaitLookS * (1.0 + kWaitLookSpread * (2.0 * IdFraction(desc.id) - 1.0));
  setup.along_route = config.steering;
  setup.along_route.side_clearance_m = config.route_clearance_m;
  navigation::PlannedRoute planned =
      parts.route->Plan(desc.start, desc.waypoints, desc.goal, navmesh);
  record.route = std::move(planned.corners);
  if (planned.unreachable) record.end_detail = std::move(planned.unreachable_reason);
  setup.max_time_s = config.max_time_s > 0.0
                         ? config.max_time_s
                         : desc.start_time + 30.0 + 3.0 * StraightPathLength(desc) / body.speed;
  // Room for the walk the route asks for, with some to spare for detours and waits, so that the
  // record (one footstep and one root key a step) does not grow while the actors walk. A bounded
  // history holds up to twice what it keeps before it lets the older half go, plus the few root
  // keys a stop and a wait add between two steps.
  const double route_length = PolylineLength(parts.route->route());
  const std::size_t kept =
      config.history_steps > 0 ? 2 * static_cast<std::size_t>(config.history_steps) + 8 : 0;
  const auto steps =
      kept > 0 ? kept
               : static_cast<std::size_t>(kRecordSpare * route_length / body.step_length) + 64;
  record.footsteps.reserve(steps);
  record.root.reserve(steps);
  record.decisions.reserve(kDecisionsReserved);
  record.crossings.reserve(kDecisionsReserved);
  // What the route was planned around is known already (the route keeps clear of it): only the
  // rest is looked out for. And only what may be decided about: an obstacle in the way with τ
  // under the decision τ. Its near point is then ahead by less than that τ times the approach
  // speed (τ is the depth over the speed at which it shrinks, and the pelvis covers at most a
  // longest step a step; bounded here twice over), and within the feet's or the body's corridor
  // plus the obstacle's own size. Beyond that disc a percept would be dropped.
  setup.perceived = navmesh != nullptr ? world::ObstacleSet::kUnplanned : world::ObstacleSet::kAll;
  const double fastest = 2.0 * body.speed * std::max(1.0, config.gait.max_step_ratio);
  setup.limits.body_corridor_half_m = body.half_width() + config.steering.side_clearance_m;
  setup.limits.max_depth_in_steps = gait::MaxCrossingDepthInSteps(body, config.gait);
  const double corridor = std::max(gait::CrossingTracker::FeetCorridorHalfWidth(body),
                                   setup.limits.body_corridor_half_m);
  setup.perceived_within_m = std::hypot(config.affordance.decision_tau_s * fastest,
                                        corridor + world.LargestExtent(setup.perceived));
}

record::RootKey Walker::RootAtTime(double t) const {
  const record::RootKey& start = m_.root.from;
  if (m_.phase == Phase::kStanding || t <= start.t) {
    record::RootKey k = start;
    k.t = t;
    return k;
  }
  // Past the segment's end (standing after a stop) the root stays where the segment ended.
  record::RootKey k = m_.root.At(std::min(t - start.t, m_.segment_duration));
  k.t = t;
  return k;
}

void Walker::SetSegment(const record::RootKey& start, double end_yaw, double duration) {
  m_.segment_end_yaw = end_yaw;
  m_.segment_duration = duration;
  m_.root = record::RootArc::Begin(start, end_yaw, duration);
}

steering::Neighbour Walker::View(double t) const {
  steering::Neighbour n;
  n.radius = body_.half_width();
  // Standing at the start until its start time, then walking; once arrived it stands at its goal,
  // or leaves the scene for the others if it is to (ActorDesc::leaves_at_goal).
  if (m_.phase == Phase::kStanding) {
    n.position = desc_.start;
    n.facing = YawToDirection(record_.stance_yaw);
    n.to_go_m = route_.LeftToGo(desc_.start);
    // About to set off: its first step, half a step on toward its way in a step's time.
    const Vec2 way_on = route_.WayOn(desc_.start);
    if (t >= desc_.start_time && way_on.norm() > 1e-6) {
      n.heading_on[0] =
          steering::Leg{(1.0 - kLandingReachSteps) * body_.speed * way_on.normalized()};
    }
    return n;
  }
  if (m_.phase == Phase::kDone) {
    n.position = record_.root.back().position;
    n.present = !(record_.reached_goal && desc_.leaves_at_goal);
    return n;
  }
  const record::RootKey root = RootAtTime(t);
  n.position = root.position;
  n.facing = YawToDirection(root.yaw);
  n.to_go_m = route_.LeftToGo(root.position);
  // The mean velocity over what is left of the step under way: where the step will take it.
  const double left = m_.root.from.t + m_.segment_duration - t;
  if (left > 1e-3) {
    n.velocity = (m_.segment_end_position - root.position) / left;
  } else {
    n.velocity = root.speed * YawToDirection(root.yaw);
  }
  if (route_.on_last_leg() && root.speed > 1e-6) {
    n.stands_in_s = (route_.destination() - root.position).norm() / root.speed;
    // It leaves once its closing step at the goal is done.
    if (!route_.unreachable() && desc_.leaves_at_goal) {
      n.leaves_in_s = n.stands_in_s + body_.step_time;
    }
  }
  const double step_left = std::max(left, 0.0);
  n.stopping[0] = steering::Leg{n.velocity, step_left};
  if (m_.phase == Phase::kClosingStep || m_.phase == Phase::kWaiting) {
    n.stopping[1] = steering::Leg{Vec2::Zero(), step_left};
  } else {
    // The closing step carries the pelvis on over what the leading foot lands ahead of it.
    const Vec2 end_heading = YawToDirection(m_.segment_end_yaw);
    const double lead =
        record_.footsteps.empty()
            ? kLandingReachSteps * body_.step_length
            : (record_.footsteps.back().to - m_.segment_end_position).dot(end_heading);
    const double closing_speed = std::max(lead, 0.0) / body_.step_time;
    n.stopping[1] = steering::Leg{closing_speed * end_heading, step_left + body_.step_time};
  }
  n.heading_on = n.stopping;
  const Vec2 way_on = route_.WayOn(m_.segment_end_position);
  if (m_.phase == Phase::kWalking && way_on.norm() > 1e-6) {
    const double fastest = std::min(1.0, n.velocity.norm() / body_.speed + kSpeedUpPerStep);
    n.heading_on[1] = steering::Leg{fastest * body_.speed * way_on.normalized(), n.stands_in_s};
  }
  return n;
}

void Walker::Tick(double t, double dt, const OthersView& others, Workspace& work) {
  if (m_.phase == Phase::kDone) return;
  others_ = &others;
  work_ = &work;
  if (m_.phase == Phase::kStanding) {
    if (t + dt < desc_.start_time) return;
    Start(std::max(t, desc_.start_time));
  }
  if (m_.phase == Phase::kWaiting) {
    // Standing for another walker: set off again once a step is safe.
    if (t < m_.next_look_s) return;
    m_.next_look_s = t + setup_.look_interval_s;
    // Tries to set off as from a stance; the step planner waits on if no step is safe yet.
    m_.footfalls = 0;
    m_.phase = Phase::kWalking;
    PlanNextStep(t);
    return;
  }
  Perceive(t, dt);
  while ((m_.phase == Phase::kWalking || m_.phase == Phase::kFinalStep ||
          m_.phase == Phase::kClosingStep) &&
         m_.next_footfall_s <= t + dt) {
    OnFootfall(m_.next_footfall_s);
  }
}

void Walker::Perceive(double t, double dt) {
  const record::RootKey root = RootAtTime(t);
  perception::Eye now;
  now.position = root.position;
  now.height = body_.eye_height;
  now.heading = YawToDirection(root.yaw);
  perception::Eye before = now;
  before.position = RootAtTime(t - dt).position;
  // Perceived through the corridor the feet walk: that gives the depth a crossing step must clear.
  perception::PerceiveAll(world_, before, now, dt,
                          gait::CrossingTracker::FeetCorridorHalfWidth(body_), config_.perception,
                          work_->percepts, work_->ids, setup_.perceived, setup_.perceived_within_m);
  verdicts_.Decide(work_->percepts, body_, setup_.limits, config_.affordance, t, record_.decisions);
}

void Walker::Start(double t) {
  const Vec2 first_target = route_.Target(desc_.start);
  Vec2 facing = desc_.facing.value_or(first_target - desc_.start);
  if (facing.norm() < 1e-9) facing = Vec2(1.0, 0.0);
  const double yaw = DirectionToYaw(facing);
  const Vec2 left = LeftOf(YawToDirection(yaw));
  m_.planted[0] = desc_.start + 0.5 * body_.step_width * left;
  m_.planted[1] = desc_.start - 0.5 * body_.step_width * left;
  record_.stance_left = m_.planted[0];
  record_.stance_right = m_.planted[1];
  record_.stance_yaw = yaw;
  SetSegment(record::RootKey{t, desc_.start, yaw, 0.0}, yaw, 0.0);
  // The right foot steps first: the left is taken as the last to have landed.
  m_.last_landed = record::Foot::kLeft;
  m_.phase = Phase::kWalking;
  PlanNextStep(t);
}

void Walker::OnFootfall(double t) {
  const record::Foot landed = record::Other(m_.last_landed);
  m_.planted[record::FootIndex(landed)] = record_.footsteps.back().to;
  m_.last_landed = landed;
  ++m_.footfalls;
  gait_.Landed();
  if (m_.phase == Phase::kClosingStep) {
    const record::RootKey end = RootAtTime(t);
    SetSegment(record::RootKey{t, end.position, end.yaw, 0.0}, m_.segment_end_yaw, 0.0);
    record_.root.push_back(m_.root.from);
    const bool at_goal = (end.position - desc_.goal).norm() <= desc_.goal_radius;
    if (m_.wait_after_closing && !at_goal) {
      m_.wait_after_closing = false;
      Wait(t, m_.root.from);
      return;
    }
    // Stopped short (another walker in the way, or no clear way on just then): start again from
    // standing, a few times, before giving up.
    if (!at_goal && !route_.unreachable() && m_.restarts < kMaxRestarts && t < setup_.max_time_s) {
      ++m_.restarts;
      m_.footfalls = 0;
      m_.phase = Phase::kWalking;
      PlanNextStep(t);
      return;
    }
    End(t, at_goal                ? record::EndReason::kReachedGoal
           : route_.unreachable() ? record::EndReason::kUnreachable
                                  : record::EndReason::kBlocked);
    return;
  }
  if (m_.off_route) {
    m_.off_route = false;
    route_.ReplanFrom(RootAtTime(t).position);
  }
  PlanNextStep(t);
}

void Walker::End(double t, record::EndReason reason) {
  m_.phase = Phase::kDone;
  record_.end_reason = reason;
  record_.reached_goal = reason == record::EndReason::kReachedGoal;
  record_.time_s = t;
}

void Walker::Wait(double t, const record::RootKey& root) {
  m_.phase = Phase::kWaiting;
  m_.next_look_s = t + setup_.look_interval_s;
  if (record_.root.empty()) record_.root.push_back(root);
}

void Walker::Stop(double end_time) {
  if (m_.phase == Phase::kDone) return;
  record_.root.push_back(RootAtTime(end_time));
  End(end_time, record::EndReason::kTimeLimit);
}

void Walker::ForgetOldest() {
  const auto keep = static_cast<std::size_t>(config_.history_steps);
  if (keep == 0) return;
  // Once twice as many are held as are kept, the older half goes: a move within the capacity
  // reserved, a step's worth at a time on average, and no allocation.
  const auto forget = [](auto& list, std::size_t full, std::size_t last) {
    if (list.size() < full) return;
    list.erase(list.begin(), list.end() - static_cast<std::ptrdiff_t>(last));
  };
  const std::size_t before = record_.footsteps.size();
  forget(record_.footsteps, 2 * keep, keep);
  record_.first_footstep += static_cast<int>(before - record_.footsteps.size());
  forget(record_.root, 2 * keep, keep);
  // Decisions and crossings come an obstacle at a time, far fewer than steps: the last few do.
  forget(record_.decisions, kDecisionsReserved, kDecisionsKept);
  forget(record_.crossings, kDecisionsReserved, kDecisionsKept);
}

}  // namespace tauwalk::sim
