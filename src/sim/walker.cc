#include "sim/walker.h"

#include <algorithm>
#include <cmath>
#include <span>

#include "tauwalk/record/root_motion.h"
#include "tauwalk/affordance/affordance.h"
#include "tauwalk/gait/swing.h"
#include "tauwalk/steering/social.h"
#include "tauwalk/steering/steering.h"

namespace tauwalk::sim {
namespace {

// How far ahead the steering checks its path. [m]
constexpr double kSteeringLookAheadM = 8.0;
// A final step shorter than this fraction of the normal one is folded into the closing step.
constexpr double kShortestFinalStep = 0.25;
// Lateral margin added to the feet's reach when deciding whether a low obstacle is in their way.
// [m]
constexpr double kFeetLateralMarginM = 0.03;
// How far inside an obstacle's lateral extent each foot's line must run to count as passing over
// it.
constexpr double kLineOverMarginM = 0.05;
// The part of a normal swing (fractions of its length) over which the sole holds its clearance.
constexpr double kNormalHoldBegin = 0.3;
constexpr double kNormalHoldEnd = 0.7;
// A step that turns by the most a step may turn is this much slower (and so shorter); less of a
// turn slows it with the square of the turn.
constexpr double kTurnSlowing = 0.2;
// A walker standing for others looks again about this often, as people glance up while they wait;
// each at its own pace (kWaitLookSpread either way), so that walkers who stopped together do not
// all set off at the same instant into the same gap. [s]
constexpr double kWaitLookS = 0.2;
constexpr double kWaitLookSpread = 0.25;
// A walker that has stood this long for others, with no safe step toward its goal, takes any safe
// way. [s]
constexpr double kWayOutAfterS = 1.0;
// Among others, a step may be faster than the last by at most this fraction of the walker's
// speed (about 0.6 m/s^2 at 1.3 m/s): a walker gathers speed over steps. [fraction]
constexpr double kSpeedUpPerStep = 0.25;
// At most this many neighbours, the nearest, are weighed for a step: people attend to those
// around them, not to a whole crowd (RVO2 weighs 10 by default, DetourCrowd 6). No SteerSuite
// case of up to 20 agents has more.
constexpr std::size_t kMostNeighbours = 20;
// How far along the route the walker heads for. [m]
constexpr double kRouteLookAheadM = 0.8;
// A route corner the walker is past, on the way to the next, counts as passed within this. [m]
constexpr double kCornerPassedWithinM = 2.0;
// How many times a walker that stopped short of its goal sets off again before it gives up.
constexpr int kMaxRestarts = 5;
// Landing foot centre ahead of the pelvis at heel strike, in normal steps.
constexpr double kLandingReachSteps = 0.5;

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

double SideSign(Foot f) { return f == Foot::kLeft ? 1.0 : -1.0; }
int FootIndex(Foot f) { return f == Foot::kLeft ? 0 : 1; }

// Along a polyline. [m]
double PolylineLength(std::span<const Vec2> points) {
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  return length;
}

double PathLength(const scene::ActorDesc& desc) {
  double length = 0.0;
  Vec2 at = desc.start;
  for (const Vec2& w : desc.waypoints) {
    length += (w - at).norm();
    at = w;
  }
  return length + (desc.goal - at).norm();
}

}  // namespace

// Room for the obstacles being stepped over or walked around at once.
constexpr std::size_t kHurdlesReserved = 8;
// Room for decisions and crossings; a bounded history keeps the last kDecisionsKept of each once
// the room is full.
constexpr std::size_t kDecisionsReserved = 16;
constexpr std::size_t kDecisionsKept = 8;
// The record is reserved for this many times the steps of the route. [>= 1]
constexpr double kRecordSpare = 1.5;
// The others on the grid cells round a walker, before those out of range are dropped: a crowd of
// about 0.3 people per m² over the 9 cells of 10 m (a denser one grows the buffer, once).
constexpr std::size_t kNearIdsReserved = 256;

Walker::Walker(ActorId id, const scene::ActorDesc& desc, const body::Body& body,
               const world::World& world, const navigation::NavMesh* navmesh,
               const SimConfig& config)
    : world_(world),
      config_(config),
      desc_(desc),
      body_(body),
      navmesh_(navmesh),
      destination_(desc.goal) {
  record_.id = id;
  record_.name = desc.id;
  record_.body = body;
  record_.goal = desc.goal;
  record_.start_time_s = desc.start_time;
  verdicts_.assign(world.obstacles().size(), Verdict::kNone);
  swung_over_.assign(world.obstacles().size(), false);
  look_interval_s_ = kWaitLookS * (1.0 + kWaitLookSpread * (2.0 * IdFraction(desc.id) - 1.0));
  along_route_ = config.steering;
  along_route_.side_clearance_m = config.route_clearance_m;
  PlanRoute();
  max_time_s_ = config.max_time_s > 0.0
                    ? config.max_time_s
                    : desc.start_time + 30.0 + 3.0 * PathLength(desc) / body.speed;
  // Room for the walk the route asks for, with some to spare for detours and waits, so that the
  // record (one footstep and one root key a step) does not grow while the actors walk; and for
  // the buffers each step fills.
  const double route_length = PolylineLength(route_);
  // A bounded history holds up to twice what it keeps before it lets the older half go, plus the
  // few root keys a stop and a wait add between two steps.
  const std::size_t kept =
      config.history_steps > 0 ? 2 * static_cast<std::size_t>(config.history_steps) + 8 : 0;
  const auto steps =
      kept > 0 ? kept
               : static_cast<std::size_t>(kRecordSpare * route_length / body.step_length) + 64;
  record_.footsteps.reserve(steps);
  record_.root.reserve(steps);
  record_.decisions.reserve(kDecisionsReserved);
  record_.crossings.reserve(kDecisionsReserved);
  neighbours_.reserve(kMostNeighbours);
  near_ids_.reserve(kNearIdsReserved);
  // What the route was planned around is known already (the route keeps clear of it): only the
  // rest is looked out for. And only what may be decided about: an obstacle in the way with τ
  // under the decision τ. Its near point is then ahead by less than that τ times the approach
  // speed (τ is the depth over the speed at which it shrinks, and the pelvis covers at most a
  // longest step a step; bounded here twice over), and within the feet's or the body's corridor
  // plus the obstacle's own size. Beyond that disc a percept would be dropped.
  perceived_ = navmesh != nullptr ? world::ObstacleSet::kUnplanned : world::ObstacleSet::kAll;
  const double fastest = 2.0 * body.speed * std::max(1.0, config.gait.max_step_ratio);
  const double corridor =
      std::max(FeetCorridorHalfWidth(), body.half_width() + config.steering.side_clearance_m);
  perceived_within_m_ = std::hypot(config.affordance.decision_tau_s * fastest,
                                   corridor + world.LargestExtent(perceived_));
  percepts_.reserve(16);
  scratch_ids_.reserve(32);
  planned_ids_.reserve(32);
  // What is to be stepped over or walked around comes a few obstacles at a time.
  hurdles_.reserve(kHurdlesReserved);
  avoid_.reserve(kHurdlesReserved);
  memories_.reserve(kHurdlesReserved);
  keep_out_.reserve(kHurdlesReserved);
  keep_out_lateral_.reserve(kHurdlesReserved);
}

Vec2 Walker::Target(const Vec2& position) const {
  // Pursuit of a point kRouteLookAheadM along the route from where the walker is, so that it keeps
  // to the route's lines (which keep clear of the planned obstacles) and rounds its corners; it
  // never looks past a scene waypoint, which must be visited, or past the destination.
  // On the last leg (or a route of one line) the walker heads for the destination itself.
  if (TargetIsGoal()) return destination_;
  const std::vector<Vec2>& c = route_;
  std::size_t k = next_waypoint_;  // the segment c[k] -> c[k + 1]
  if (c.size() < 2 || k + 1 >= c.size()) return destination_;
  Vec2 a = c[k];
  Vec2 along = c[k + 1] - a;
  double length = along.norm();
  double s = length > 1e-9 ? std::clamp((position - a).dot(along) / length, 0.0, length) : 0.0;
  double ahead = kRouteLookAheadM;
  for (;;) {
    const Vec2 direction = length > 1e-9 ? Vec2(along / length) : Vec2(Vec2::Zero());
    if (ahead <= length - s) return a + (s + ahead) * direction;
    const bool last = k + 2 >= c.size();
    if (last || is_scene_waypoint_[k]) return c[k + 1];  // is_scene_waypoint_[k] is corner k + 1
    ahead -= length - s;
    ++k;
    a = c[k];
    along = c[k + 1] - a;
    length = along.norm();
    s = 0.0;
  }
}

void Walker::PlanRoute() {
  // Leg by leg through the waypoints; a leg that cannot be completed ends the route where the
  // planner got closest, and the actor goes there.
  std::vector<Vec2> corners = {desc_.start};
  std::vector<bool> scene_waypoint = {false};
  std::vector<Vec2> stops = desc_.waypoints;
  stops.push_back(desc_.goal);
  for (const Vec2& stop : stops) {
    if (navmesh_ == nullptr) {
      corners.push_back(stop);
      scene_waypoint.push_back(true);
      continue;
    }
    const Result<navigation::Route> route = navmesh_->FindRoute(corners.back(), stop);
    if (!route.ok()) {
      unreachable_ = true;
      record_.end_detail = route.errors().front().message;
      break;
    }
    for (std::size_t i = 1; i < route.value().corners.size(); ++i) {
      corners.push_back(route.value().corners[i]);
      scene_waypoint.push_back(i + 1 == route.value().corners.size() && route.value().reaches_goal);
    }
    if (!route.value().reaches_goal) {
      unreachable_ = true;
      record_.end_detail = route.value().reason;
      break;
    }
  }
  record_.route = corners;
  destination_ = corners.back();
  Follow(corners, scene_waypoint);
  // Room for the routes planned anew on the way, which seldom have more corners than the first.
  const std::size_t room = 2 * route_.size() + 16;
  route_.reserve(room);  // Swapped with replan_.corners at each.
  waypoints_.reserve(room);
  is_scene_waypoint_.reserve(room);
  replan_.corners.reserve(room);
  replan_.scene_waypoint.reserve(room);
  replan_.found.corners.reserve(room);
}

void Walker::Follow(std::vector<Vec2>& corners, const std::vector<bool>& scene_waypoint) {
  route_.swap(corners);
  const std::size_t end = route_.size() > 1 ? route_.size() - 1 : 1;
  waypoints_.assign(route_.begin() + 1, route_.begin() + static_cast<std::ptrdiff_t>(end));
  is_scene_waypoint_.assign(scene_waypoint.begin() + 1,
                            scene_waypoint.begin() + static_cast<std::ptrdiff_t>(end));
  next_waypoint_ = 0;
  ++route_version_;
}

Vec2 Walker::WayOn(const Vec2& from) const {
  WayOnCache& c = way_on_cache_;
  if (!(c.valid && c.from == from && c.waypoint == next_waypoint_ &&
        c.route_version == route_version_)) {
    c = {true, from, next_waypoint_, route_version_, Target(from) - from};
  }
  return c.way_on;
}

void Walker::ReplanFrom(const Vec2& from) {
  if (navmesh_ == nullptr || unreachable_) return;
  std::size_t stop = next_waypoint_;
  while (stop < waypoints_.size() && !is_scene_waypoint_[stop]) ++stop;
  const Vec2 target = stop < waypoints_.size() ? waypoints_[stop] : destination_;
  // Into buffers kept for it, which the route followed then swaps with: replanning as it walks
  // allocates nothing once they have grown.
  if (!navmesh_->FindRoute(from, target, replan_.found).ok() || !replan_.found.reaches_goal) {
    return;  // The old route stands.
  }
  std::vector<Vec2>& corners = replan_.corners;
  std::vector<bool>& scene_waypoint = replan_.scene_waypoint;
  corners.assign(1, from);
  scene_waypoint.assign(1, false);
  const std::vector<Vec2>& found = replan_.found.corners;
  for (std::size_t i = 1; i + 1 < found.size(); ++i) {
    corners.push_back(found[i]);
    scene_waypoint.push_back(false);
  }
  // The stop itself, exactly as before, then the rest of the old route.
  for (std::size_t i = stop; i < waypoints_.size(); ++i) {
    corners.push_back(waypoints_[i]);
    scene_waypoint.push_back(is_scene_waypoint_[i]);
  }
  corners.push_back(destination_);
  scene_waypoint.push_back(true);
  Follow(corners, scene_waypoint);
}

double Walker::FeetCorridorHalfWidth() const {
  return 0.5 * body_.step_width + 0.5 * body_.foot_width + kFeetLateralMarginM;
}

RootKey Walker::RootAtTime(double t) const {
  if (phase_ == Phase::kStanding || t <= segment_start_.t) {
    RootKey k = segment_start_;
    k.t = t;
    return k;
  }
  // Past the segment's end (standing after a stop) the root stays where the segment ended.
  RootKey k = segment_arc_.At(std::min(t - segment_start_.t, segment_duration_));
  k.t = t;
  return k;
}

void Walker::SetSegment(const RootKey& start, double end_yaw, double duration) {
  segment_start_ = start;
  segment_end_yaw_ = end_yaw;
  segment_duration_ = duration;
  segment_arc_ = RootArc::Begin(start, end_yaw, duration);
}

perception::Eye Walker::EyeAt(double t, const Vec2& heading) const {
  perception::Eye eye;
  eye.position = RootAtTime(t).position;
  eye.height = body_.eye_height;
  eye.heading = heading;
  return eye;
}

steering::Neighbour Walker::View(double t) const {
  steering::Neighbour n;
  n.radius = body_.half_width();
  // Standing at the start until its start time, then walking; once arrived it stands at its goal,
  // or leaves the scene for the others if it is to (ActorDesc::leaves_at_goal).
  if (phase_ == Phase::kStanding) {
    n.position = desc_.start;
    // About to set off: its first step, half a step on toward its way in a step's time.
    const Vec2 way_on = WayOn(desc_.start);
    if (t >= desc_.start_time && way_on.norm() > 1e-6) {
      n.heading_on[0] =
          steering::Leg{(1.0 - kLandingReachSteps) * body_.speed * way_on.normalized()};
    }
    return n;
  }
  if (phase_ == Phase::kDone) {
    n.position = record_.root.back().position;
    n.present = !(record_.reached_goal && desc_.leaves_at_goal);
    return n;
  }
  const RootKey root = RootAtTime(t);
  n.position = root.position;
  // The mean velocity over what is left of the step under way: where the step will take it.
  const double left = segment_start_.t + segment_duration_ - t;
  if (left > 1e-3) {
    n.velocity = (segment_end_position_ - root.position) / left;
  } else {
    n.velocity = root.speed * YawToDirection(root.yaw);
  }
  if (TargetIsGoal() && root.speed > 1e-6) {
    n.stands_in_s = (destination_ - root.position).norm() / root.speed;
    // It leaves once its closing step at the goal is done.
    if (!unreachable_ && desc_.leaves_at_goal) n.leaves_in_s = n.stands_in_s + body_.step_time;
  }
  const double step_left = std::max(left, 0.0);
  n.stopping[0] = steering::Leg{n.velocity, step_left};
  if (phase_ == Phase::kClosingStep || phase_ == Phase::kWaiting) {
    n.stopping[1] = steering::Leg{Vec2::Zero(), step_left};
  } else {
    // The closing step carries the pelvis on over the half step the leading foot is ahead.
    const double closing_speed = kLandingReachSteps * body_.step_length / body_.step_time;
    n.stopping[1] = steering::Leg{closing_speed * YawToDirection(segment_end_yaw_),
                                  step_left + body_.step_time};
  }
  n.heading_on = n.stopping;
  const Vec2 way_on = WayOn(segment_end_position_);
  if (phase_ == Phase::kWalking && way_on.norm() > 1e-6) {
    const double fastest = std::min(1.0, n.velocity.norm() / body_.speed + kSpeedUpPerStep);
    n.heading_on[1] = steering::Leg{fastest * body_.speed * way_on.normalized(), n.stands_in_s};
  }
  return n;
}

void Walker::Tick(double t, double dt, std::span<const steering::Neighbour> crowd,
                  const CrowdGrid& grid, std::size_t self) {
  if (phase_ == Phase::kDone) return;
  crowd_ = crowd;
  grid_ = &grid;
  self_ = self;
  if (phase_ == Phase::kStanding) {
    if (t + dt < desc_.start_time) return;
    Start(std::max(t, desc_.start_time));
  }
  if (phase_ == Phase::kWaiting) {
    // Standing for another walker: set off again once a step is safe.
    if (t < next_look_s_) return;
    next_look_s_ = t + look_interval_s_;
    // Tries to set off as from a stance; the step planner waits on if no step is safe yet.
    footfalls_ = 0;
    phase_ = Phase::kWalking;
    PlanNextStep(t);
    return;
  }
  Perceive(t, dt);
  while (
      (phase_ == Phase::kWalking || phase_ == Phase::kFinalStep || phase_ == Phase::kClosingStep) &&
      next_footfall_s_ <= t + dt) {
    OnFootfall(next_footfall_s_);
  }
}

void Walker::Perceive(double t, double dt) {
  const Vec2 heading = YawToDirection(RootAtTime(t).yaw);
  const perception::Eye now = EyeAt(t, heading);
  const perception::Eye before = EyeAt(t - dt, heading);
  // Perceived through the corridor the feet walk: that gives the depth a crossing step must clear.
  perception::PerceiveAll(world_, before, now, dt, FeetCorridorHalfWidth(), config_.perception,
                          percepts_, scratch_ids_, perceived_, perceived_within_m_);
  const double body = (body_.half_width() + config_.steering.side_clearance_m) / body_.eye_height;
  for (const perception::Percept& p : percepts_) {
    const std::size_t i = p.obstacle.index();
    if (verdicts_[i] != Verdict::kNone || !p.tau_s) continue;
    if (*p.tau_s >= config_.affordance.decision_tau_s) continue;
    // Above the knee an obstacle is in the way when it meets the body's corridor (its side plus the
    // clearance kept); below the knee only when it meets the feet's. All read off body-scaled image
    // quantities: H/e and lateral offsets over e.
    const bool above_knee = p.height_over_eye * body_.eye_height >= body_.knee_height;
    const bool in_the_way =
        above_knee ? (p.lateral_max_over_eye >= -body && p.lateral_min_over_eye <= body)
                   : p.in_path;
    if (!in_the_way) continue;
    const affordance::Verdict v = affordance::Decide(p, body_, config_.affordance,
                                                       gait::MaxCrossingDepthInSteps(body_, config_.gait));
    Decision d;
    d.obstacle = p.obstacle;
    d.t_s = t;
    d.tau_s = *p.tau_s;
    d.height_over_eye = p.height_over_eye;
    d.height_over_leg = v.height_over_leg;
    d.depth_over_step = v.depth_in_steps;
    d.action = v.action;
    d.reason = v.reason;
    record_.decisions.push_back(d);
    if (d.action == record::Action::kStepOver) {
      verdicts_[i] = Verdict::kStepOver;
      hurdles_.push_back(p.obstacle);
    } else {
      verdicts_[i] = Verdict::kWalkAround;
      avoid_.push_back(p.obstacle);
    }
  }
}

void Walker::Start(double t) {
  const Vec2 first_target = Target(desc_.start);
  Vec2 facing = desc_.facing.value_or(first_target - desc_.start);
  if (facing.norm() < 1e-9) facing = Vec2(1.0, 0.0);
  const double yaw = DirectionToYaw(facing);
  const Vec2 left = LeftOf(YawToDirection(yaw));
  planted_[0] = desc_.start + 0.5 * body_.step_width * left;
  planted_[1] = desc_.start - 0.5 * body_.step_width * left;
  record_.stance_left = planted_[0];
  record_.stance_right = planted_[1];
  record_.stance_yaw = yaw;
  SetSegment(RootKey{t, desc_.start, yaw, 0.0}, yaw, 0.0);
  // The right foot steps first: the left is taken as the last to have landed.
  last_landed_ = Foot::kLeft;
  phase_ = Phase::kWalking;
  PlanNextStep(t);
}

void Walker::OnFootfall(double t) {
  const Foot landed = Other(last_landed_);
  planted_[FootIndex(landed)] = record_.footsteps.back().to;
  last_landed_ = landed;
  ++footfalls_;
  previous_steps_[1] = previous_steps_[0];
  previous_steps_[0] = pending_step_length_;
  if (phase_ == Phase::kClosingStep) {
    const RootKey end = RootAtTime(t);
    SetSegment(RootKey{t, end.position, end.yaw, 0.0}, segment_end_yaw_, 0.0);
    record_.root.push_back(segment_start_);
    const bool at_goal = (end.position - desc_.goal).norm() <= desc_.goal_radius;
    if (wait_after_closing_ && !at_goal) {
      wait_after_closing_ = false;
      Wait(t, segment_start_);
      return;
    }
    // Stopped short (another walker in the way, or no clear way on just then): start again from
    // standing, a few times, before giving up.
    if (!at_goal && !unreachable_ && restarts_ < kMaxRestarts && t < max_time_s_) {
      ++restarts_;
      footfalls_ = 0;
      phase_ = Phase::kWalking;
      PlanNextStep(t);
      return;
    }
    End(t, at_goal        ? EndReason::kReachedGoal
           : unreachable_ ? EndReason::kUnreachable
                          : EndReason::kBlocked);
    return;
  }
  if (off_route_) {
    off_route_ = false;
    ReplanFrom(RootAtTime(t).position);
  }
  PlanNextStep(t);
}

void Walker::End(double t, EndReason reason) {
  phase_ = Phase::kDone;
  record_.end_reason = reason;
  record_.reached_goal = reason == EndReason::kReachedGoal;
  record_.time_s = t;
}

void Walker::PlanNextStep(double t) {
  ForgetOldest();
  RootKey root = RootAtTime(t);
  if (t >= max_time_s_) {
    root.speed = 0.0;
    record_.root.push_back(root);
    End(t, EndReason::kTimeLimit);
    return;
  }
  // A corner counts as passed within the waypoint radius, or -- for a route corner, where the turn
  // can be too sharp to come that close -- once the walker is past it on the way to the next one
  // and near it. Scene waypoints must be visited.
  const auto passed = [&](std::size_t i) {
    const Vec2& corner = waypoints_[i];
    const Vec2 from_corner = root.position - corner;
    if (from_corner.norm() <= config_.steering.waypoint_radius_m) return true;
    if (is_scene_waypoint_[i] || from_corner.norm() > kCornerPassedWithinM) return false;
    const Vec2 next = i + 1 < waypoints_.size() ? waypoints_[i + 1] : destination_;
    return from_corner.dot(next - corner) > 0.0;
  };
  while (!TargetIsGoal() && passed(next_waypoint_)) ++next_waypoint_;

  // Heading for the coming step.
  const Vec2 current = YawToDirection(root.yaw);
  Vec2 heading = current;
  const Vec2 to_target = Target(root.position) - root.position;
  // What lies ahead is judged over the way to the corner headed for (or the goal), not just to
  // the pursuit point.
  const Vec2 corner = TargetIsGoal() ? destination_ : waypoints_[next_waypoint_];
  const double ahead = std::max(to_target.norm(), (corner - root.position).norm());
  // With no clear way on, the walker stops where it is (feet together) rather than walk into what
  // it is avoiding; the run ends for it as blocked. Planned routes around such things are the
  // route planner's job, not this reactive layer's.
  bool blocked = false;
  // A target inside the circle the walk turns on at its fullest turn cannot be reached by walking
  // on: people turn on the spot, with short steps turned twice as far. Setting off from standing,
  // the first step may turn as far.
  steer_ = config_.steering;
  const bool turn_on_the_spot = phase_ == Phase::kWalking && TargetIsBeyondTurn(root, to_target);
  if (turn_on_the_spot || footfalls_ == 0) steer_.max_turn_per_step_deg *= 2.0;
  const double most = DegToRad(steer_.max_turn_per_step_deg);
  // Standing with the way on (or the way out from others) further round than a first step turns:
  // the feet turn the walker on the spot first, a closing step at a time.
  const Vec2 way = way_out_.value_or(to_target);
  const double off_way = way.norm() > 1e-6 ? WrapAngle(DirectionToYaw(way) - root.yaw) : 0.0;
  if (phase_ == Phase::kWalking && footfalls_ == 0 && std::abs(off_way) > most) {
    blocked = true;
    wait_after_closing_ = true;
    heading = YawToDirection(root.yaw + std::clamp(off_way, -most, most));
  }
  if (phase_ == Phase::kWalking && !blocked && to_target.norm() > 1e-6) {
    bool clear = true;
    heading = steering::ChooseHeading(world_, avoid_, root.position, current, to_target,
                                      std::min(ahead, kSteeringLookAheadM), body_, steer_, &clear,
                                      &detour_side_);
    if (!clear && (footfalls_ > 0 || restarts_ > 0)) {
      blocked = true;
      heading = current;
    }
  }
  // An obstacle walked around is let go once the straight way to the target no longer meets it;
  // should it come back into the way it is perceived and decided afresh.
  if (to_target.norm() > 1e-6) {
    const Vec2 target_direction = to_target.normalized();
    std::erase_if(avoid_, [&](ObstacleId id) {
      const bool in_the_way =
          !steering::PathIsClear(world_, std::span(&id, 1), root.position, target_direction, ahead,
                                 body_, config_.steering);
      if (!in_the_way) verdicts_[id.index()] = Verdict::kNone;
      return !in_the_way;
    });
  }
  if (avoid_.empty()) detour_side_ = 0;
  RecordPassedHurdles(root, heading);
  // The route keeps clear of the planned obstacles along its lines, but the walk rounds its corners
  // and turns for others: the step's heading must keep the route's clearance from them too. Done
  // before the others are considered, whose choice then only turns to headings that are clear.
  if (phase_ == Phase::kWalking && !blocked && navmesh_ != nullptr) {
    const std::optional<Vec2> kept = KeepClearOfPlanned(root, current, heading);
    if (kept) {
      heading = *kept;
    } else if (footfalls_ > 0) {
      // Walking on would meet a wall (turned away from the route for others, say): stand, and
      // turn on the spot to where the way goes on.
      blocked = true;
      wait_after_closing_ = true;
      heading = current;
    }
  }
  // Other walkers: the step turns or shortens to keep clear of them, unless a crossing is being
  // timed (its steps are fixed by the obstacle) or the walk is starting or ending.
  double speed_fraction = 1.0;
  if (phase_ == Phase::kWalking && !blocked && hurdles_.empty() && !lock_) {
    if (!StepAmongOthers(t, root, to_target, most, &heading, &speed_fraction, &blocked)) return;
    // Sharp turns are taken with shorter steps.
    const double turn = std::acos(std::clamp(heading.dot(current), -1.0, 1.0));
    const double full = DegToRad(config_.steering.max_turn_per_step_deg);
    speed_fraction =
        std::min(speed_fraction, 1.0 - kTurnSlowing * std::pow(std::min(turn / full, 1.0), 2.0));
    if (turn_on_the_spot) speed_fraction = config_.social.min_speed_fraction;
  }

  const double yaw = DirectionToYaw(heading);
  const Foot swing_foot = Other(last_landed_);
  const Vec2 planted = planted_[FootIndex(last_landed_)];
  const double foot_along = (planted - root.position).dot(heading);
  // How far ahead of the pelvis the foot lands: half a step, so that the pelvis is midway between
  // the feet at each heel strike.
  const double reach = kLandingReachSteps * body_.step_length;
  const double nominal = body_.step_length;
  const double v = body_.speed;

  double step_length = nominal;
  double duration = 0.0;
  double speed = v;
  double land_along = 0.0;  // Landing foot centre along `heading` from the root now.
  bool explicit_landing = false;

  const double goal_along = (destination_ - root.position).dot(heading);
  const double remaining = goal_along - foot_along;
  const bool goal_is_close = phase_ == Phase::kWalking && TargetIsGoal() && footfalls_ > 0 &&
                             remaining <= nominal && to_target.norm() <= reach + nominal;
  // Within the goal's radius the walk is over (a goal radius wider than the reach is met before the
  // last step would land level with the goal).
  const bool arrived = phase_ == Phase::kWalking && TargetIsGoal() && !unreachable_ &&
                       footfalls_ > 0 && (desc_.goal - root.position).norm() <= desc_.goal_radius;
  if (phase_ == Phase::kFinalStep || blocked || arrived ||
      (goal_is_close && remaining < kShortestFinalStep * nominal)) {
    // The other foot closes beside the last one; the pelvis settles between them.
    phase_ = Phase::kClosingStep;
    explicit_landing = true;
    land_along = foot_along;
    duration = body_.step_time;
    // Standing already, the feet turn the walker where it stands.
    speed = footfalls_ == 0 ? 0.0 : std::max(0.0, foot_along) / duration;
    step_length = 0.0;
  } else if (goal_is_close) {
    // The last step lands a foot level with the goal.
    phase_ = Phase::kFinalStep;
    explicit_landing = true;
    step_length = remaining;
    land_along = goal_along;
    // At the pace chosen for the others around, as any step.
    duration = step_length / (speed_fraction * v);
    speed = std::max(0.0, goal_along - reach) / duration;
  } else if (footfalls_ == 0) {
    // Gait initiation: the pelvis starts from rest and covers what is left of the first step after
    // the reach, so the first foot lands one normal step ahead of the stance.
    duration = body_.step_time;
    speed = (nominal - reach) / duration;
  } else if (speed_fraction < 1.0) {
    // Slower for another walker: a shorter step at the body's walk ratio (step length grows with
    // the square root of speed, body.h).
    speed = speed_fraction * v;
    step_length = nominal * std::sqrt(speed_fraction);
    duration = step_length / speed;
  } else {
    step_length = ChooseStepLength(t, root, heading, foot_along);
    duration = step_length / v;
  }

  if (phase_ != Phase::kClosingStep) {  // Walking on: the wait is over.
    waiting_since_s_ = -1.0;
    way_out_.reset();
  }
  root.speed = speed;
  SetSegment(root, yaw, duration);
  record_.root.push_back(root);
  segment_end_position_ = segment_arc_.At(duration).position;

  Footstep step;
  step.foot = swing_foot;
  step.from = planted_[FootIndex(swing_foot)];
  // The swinging foot last landed two footsteps ago (footsteps alternate), or stands in the stance.
  const std::size_t count = record_.footsteps.size();
  step.from_yaw = count >= 2 ? record_.footsteps[count - 2].to_yaw : record_.stance_yaw;
  const Vec2 end_heading = YawToDirection(yaw);
  const Vec2 lateral = LateralOffset(swing_foot, footfalls_ + 1) * LeftOf(end_heading);
  if (explicit_landing) {
    step.to = root.position + land_along * heading + lateral;
  } else {
    step.to = segment_end_position_ + reach * end_heading + lateral;
  }
  step.to_yaw = yaw;
  step.land_s = t + duration;
  step.lift_s = t + std::min(body_.double_support, 0.45) * duration;
  step.apex_m = config_.gait.normal_clearance_over_leg * body_.leg_length;
  // The toe passes lowest through mid swing (minimum toe clearance), rising from toe-off and
  // falling to the heel strike around it.
  step.hold_begin = kNormalHoldBegin;
  step.hold_end = kNormalHoldEnd;
  ShapeSwing(step);
  record_.footsteps.push_back(step);
  pending_step_length_ = (step.to - planted).dot(heading);
  next_footfall_s_ = step.land_s;
}

bool Walker::StepAmongOthers(double t, const RootKey& root, const Vec2& to_target, double most,
                             Vec2* heading, double* speed_fraction, bool* blocked) {
  const Vec2 current = YawToDirection(root.yaw);
  GatherNeighbours(root);
  steering::SocialChoice social = AvoidWalkers(root, way_out_.value_or(*heading), false);
  Vec2 wanted = to_target.norm() > 1e-6 ? Vec2(to_target.normalized()) : current;
  if (social.stop) way_out_.reset();  // The way out closed too: look afresh.
  // Stood too long with no step safe toward the goal (others standing around it, as in a knot
  // where each waits for the next): any safe way will do, turning on the spot to take it; the
  // route is planned again from where it leads.
  if (social.stop && footfalls_ == 0 && waiting_since_s_ >= 0.0 &&
      t - waiting_since_s_ >= kWayOutAfterS) {
    const steering::SocialChoice way_out = AvoidWalkers(root, *heading, true);
    if (!way_out.stop) {
      off_route_ = true;
      if (way_out.heading.dot(current) >= std::cos(most) - 1e-9) {
        social = way_out;
      } else {
        way_out_ = way_out.heading;
        wanted = way_out.heading;
      }
    }
  }
  *heading = social.heading;
  *speed_fraction = social.speed_fraction;
  // No step is safe from the others: stop (feet together) and let them by; standing, stay.
  if (social.stop) {
    const double off = WrapAngle(DirectionToYaw(wanted) - root.yaw);
    if (footfalls_ == 0 && std::abs(off) <= DegToRad(config_.steering.max_turn_per_step_deg)) {
      if (waiting_since_s_ < 0.0) waiting_since_s_ = t;
      Wait(t, root);
      return false;
    }
    // Stopping, or standing turned away from where it wants to go: the closing step brings the
    // feet together, turning toward the target on the spot as it does, so that the way on is
    // one step when it opens.
    *blocked = true;
    wait_after_closing_ = true;
    if (waiting_since_s_ < 0.0) waiting_since_s_ = t;
    *heading = footfalls_ == 0 ? YawToDirection(root.yaw + std::clamp(off, -most, most)) : current;
  }
  return true;
}

bool Walker::TargetIsBeyondTurn(const RootKey& root, const Vec2& to_target) const {
  const double distance = to_target.norm();
  if (distance < 1e-6) return false;
  const double full = DegToRad(config_.steering.max_turn_per_step_deg);
  const double bearing =
      std::acos(std::clamp(to_target.dot(YawToDirection(root.yaw)) / distance, -1.0, 1.0));
  if (bearing <= full) return false;
  // Behind the walker (past a right angle), however far: people turn round on the spot rather
  // than walk a loop.
  if (bearing > kPi / 2) return true;
  // The circle a walk at normal steps turns on, each step turning the most it may: a target at
  // `bearing` lies inside it nearer than its chord 2 r sin(bearing).
  const double turning_radius = body_.step_length / (2.0 * std::sin(0.5 * full));
  return distance < 2.0 * turning_radius * std::sin(bearing);
}

std::optional<Vec2> Walker::KeepClearOfPlanned(const RootKey& root, const Vec2& current,
                                               const Vec2& heading) {
  // Two steps on, and the closing step that may have to follow: a turn of at most a step's limit
  // each step starts early enough to round a corner of what the route passed close by.
  const double look_ahead = (2.0 + kLandingReachSteps) * body_.step_length;
  world_.QueryDisc(root.position, look_ahead + body_.half_width() + config_.route_clearance_m + 1.0,
                   planned_ids_);
  std::erase_if(planned_ids_, [&](ObstacleId id) { return !world_.obstacle(id).planned; });
  if (planned_ids_.empty()) return heading;
  if (steering::PathIsClear(world_, planned_ids_, root.position, heading, look_ahead, body_,
                            along_route_)) {
    return heading;
  }
  bool clear = true;
  steering::SteeringConfig route = along_route_;
  route.max_turn_per_step_deg = steer_.max_turn_per_step_deg;
  const Vec2 kept = steering::ChooseHeading(world_, planned_ids_, root.position, current, heading,
                                            look_ahead, body_, route, &clear);
  if (clear) return kept;
  // Closer in than the route keeps (squeezed there by others): any heading the body fits by.
  route.side_clearance_m = 0.05;
  const Vec2 squeezed = steering::ChooseHeading(world_, planned_ids_, root.position, current,
                                                heading, look_ahead, body_, route, &clear);
  if (clear) return squeezed;
  return std::nullopt;
}

void Walker::Wait(double t, const RootKey& root) {
  phase_ = Phase::kWaiting;
  next_look_s_ = t + look_interval_s_;
  if (record_.root.empty()) record_.root.push_back(root);
}

void Walker::GatherNeighbours(const RootKey& root) {
  neighbours_.clear();
  grid_->Within(root.position, config_.social.neighbour_range_m, near_ids_);
  std::erase_if(near_ids_, [&](std::uint32_t i) { return i == self_; });
  if (near_ids_.size() > kMostNeighbours) {
    // In a dense crowd only the nearest count, ordered by where they are (not by the actors'
    // order, so that the choice does not depend on it; two at the very same place by index).
    const auto nearer = [&](std::uint32_t a, std::uint32_t b) {
      const Vec2& pa = crowd_[a].position;
      const Vec2& pb = crowd_[b].position;
      const double da = (pa - root.position).squaredNorm();
      const double db = (pb - root.position).squaredNorm();
      if (da != db) return da < db;
      if (pa.x() != pb.x()) return pa.x() < pb.x();
      if (pa.y() != pb.y()) return pa.y() < pb.y();
      return a < b;
    };
    const auto last = near_ids_.begin() + static_cast<std::ptrdiff_t>(kMostNeighbours);
    std::nth_element(near_ids_.begin(), last, near_ids_.end(), nearer);
    near_ids_.erase(last, near_ids_.end());
    std::sort(near_ids_.begin(), near_ids_.end(), nearer);
  } else {
    // As a scan of the crowd would meet them.
    std::sort(near_ids_.begin(), near_ids_.end());
  }
  for (const std::uint32_t i : near_ids_) neighbours_.push_back(crowd_[i]);
}

steering::SocialChoice Walker::AvoidWalkers(const RootKey& root, const Vec2& heading,
                                            bool any_way) {
  steering::SocialChoice none;
  none.heading = heading;
  if (neighbours_.empty()) return none;
  // A turn away from a walker must keep clear of the obstacles around, and stay within the turn
  // a step allows from the way the walker faces now.
  const double look_ahead = 2.0 * body_.step_length;
  world_.QueryDisc(root.position,
                   look_ahead + body_.half_width() + config_.steering.side_clearance_m,
                   scratch_ids_);
  std::erase_if(scratch_ids_,
                [&](ObstacleId id) { return verdicts_[id.index()] == Verdict::kStepOver; });
  // What the route was planned around is passed as closely as the route passes it; the rest keeps
  // the walk-around clearance.
  planned_ids_.clear();
  if (navmesh_ != nullptr) {
    for (const ObstacleId id : scratch_ids_) {
      if (world_.obstacle(id).planned) planned_ids_.push_back(id);
    }
    std::erase_if(scratch_ids_, [&](ObstacleId id) { return world_.obstacle(id).planned; });
  }
  const Vec2 current = YawToDirection(root.yaw);
  const double max_turn = any_way ? kPi : DegToRad(steer_.max_turn_per_step_deg);
  const auto is_clear = [&](const Vec2& direction) {
    return direction.dot(current) >= std::cos(max_turn) - 1e-9 &&
           steering::PathIsClear(world_, scratch_ids_, root.position, direction, look_ahead, body_,
                                 config_.steering) &&
           steering::PathIsClear(world_, planned_ids_, root.position, direction, look_ahead, body_,
                                 along_route_);
  };
  steering::SocialWalker self;
  self.position = root.position;
  self.preferred = heading;
  self.facing = YawToDirection(root.yaw);
  self.speed = body_.speed;
  self.radius = body_.half_width();
  self.step_time_s = body_.step_time;
  self.setting_off = footfalls_ == 0;
  self.fastest_fraction = std::clamp(root.speed / body_.speed + kSpeedUpPerStep,
                                     config_.social.min_speed_fraction, 1.0);
  self.stop_distance_m = kLandingReachSteps * body_.step_length;
  if (TargetIsGoal()) self.stands_after_m = std::max((destination_ - root.position).norm(), 1e-3);
  if (TargetIsGoal() && !unreachable_ && desc_.leaves_at_goal) {
    self.leaves_after_m = self.stands_after_m;
  }
  return steering::ChooseSocialStep(self, neighbours_, max_turn, config_.social, is_clear);
}

void Walker::CollectHurdles(double t, const RootKey& root, const Vec2& heading, double foot_along) {
  keep_out_.clear();
  keep_out_lateral_.clear();
  const double dt = config_.dt_s;
  perception::Eye now;
  now.position = root.position;
  now.height = body_.eye_height;
  now.heading = heading;
  perception::Eye before = now;
  // The eye one update earlier, on the way the root came: tau from two images of each point.
  before.position = RootAtTime(t - dt).position;
  const double approach = std::max((now.position - before.position).dot(heading) / dt, 1e-6);
  for (const ObstacleId id : hurdles_) {
    const std::optional<perception::Percept> p = perception::PerceiveObstacle(
        world_.obstacle(id), before, now, dt, FeetCorridorHalfWidth(), config_.perception);
    HurdleMemory* memory = nullptr;
    for (HurdleMemory& m : memories_) {
      if (m.obstacle == id) memory = &m;
    }
    if (p && p->in_path && p->tau_s && p->tau_far_s) {
      // Seen: distances ahead of the eye from tau, d = v tau at the speed the actor walks.
      if (memory == nullptr) memory = &memories_.emplace_back();
      memory->obstacle = id;
      memory->origin = now.position;
      memory->heading = heading;
      memory->near = approach * *p->tau_s;
      memory->far = approach * *p->tau_far_s;
      memory->lateral = {p->lateral_min_over_eye * body_.eye_height,
                         p->lateral_max_over_eye * body_.eye_height};
      for (const Foot foot : {last_landed_, Other(last_landed_)}) {
        // The chord along this foot's own line: seen by an eye above that line.
        perception::Eye line_now = now;
        perception::Eye line_before = before;
        const Vec2 offset = LateralOffset(foot, footfalls_ + 1) * LeftOf(heading);
        line_now.position += offset;
        line_before.position += offset;
        const std::optional<perception::Percept> q = perception::PerceiveObstacle(
            world_.obstacle(id), line_before, line_now, dt, 0.0, config_.perception);
        const bool on_line = q && q->in_path && q->tau_s && q->tau_far_s;
        memory->middle[FootIndex(foot)] = on_line ? approach * 0.5 * (*q->tau_s + *q->tau_far_s)
                                                  : 0.5 * (memory->near + memory->far);
      }
    }
    // Once under the eye an obstacle is out of sight; the actor goes by where it saw it last and
    // how far it has walked since, as people do in the last steps before crossing.
    if (memory == nullptr) continue;
    const double walked = (now.position - memory->origin).dot(memory->heading);
    gait::Hurdle h;
    h.obstacle = id;
    h.near = memory->near - walked - foot_along;
    h.far = memory->far - walked - foot_along;
    h.middle[0] = memory->middle[FootIndex(last_landed_)] - walked - foot_along;
    h.middle[1] = memory->middle[FootIndex(Other(last_landed_))] - walked - foot_along;
    // Insertion keeps both lists ordered by distance (there are only a few hurdles at a time).
    const auto at = std::find_if(keep_out_.begin(), keep_out_.end(),
                                 [&](const gait::Hurdle& k) { return k.near > h.near; });
    const auto offset = at - keep_out_.begin();
    keep_out_.insert(at, h);
    keep_out_lateral_.insert(keep_out_lateral_.begin() + offset, memory->lateral);
  }
}

Walker::Lock Walker::MakeLock(ObstacleId obstacle, int lead_landing,
                              const world::Interval& lateral) const {
  Lock lock;
  lock.obstacle = obstacle;
  lock.lead_landing = lead_landing;
  // Crossing fractions refer to each foot's own line of travel. An obstacle narrower than the step
  // width (a can) would pass between the two lines, so for the four footfalls of the crossing the
  // feet close in on its middle, both lines running over it.
  const double half = 0.5 * body_.step_width;
  // Each line should run over it by a quarter of its width, or 5 cm, whichever is less.
  const double margin = std::min(0.25 * lateral.length(), kLineOverMarginM);
  const bool both_lines_over = lateral.lo + margin <= -half && lateral.hi - margin >= half;
  if (!both_lines_over) {
    lock.narrow = true;
    lock.lateral_centre = lateral.mid();
    lock.lateral_half = std::min(half, 0.5 * lateral.length() - margin);
  }
  return lock;
}

double Walker::LateralOffset(Foot foot, int footfall) const {
  if (lock_ && lock_->narrow && footfall >= lock_->lead_landing - 2 &&
      footfall <= lock_->lead_landing + 1) {
    return lock_->lateral_centre + SideSign(foot) * lock_->lateral_half;
  }
  return 0.5 * body_.step_width * SideSign(foot);
}

double Walker::ChooseStepLength(double t, const RootKey& root, const Vec2& heading,
                                double foot_along) {
  const double nominal = body_.step_length;
  CollectHurdles(t, root, heading, foot_along);
  gait::PlannerContext context;
  context.normal_step = nominal;
  context.previous_steps[0] = previous_steps_[0];
  context.previous_steps[1] = previous_steps_[1];
  context.heel = body_.heel_behind_centre;
  context.toe = body_.toe_ahead_of_centre;
  context.keep_out = keep_out_;

  const auto find = [&](ObstacleId id) -> const gait::Hurdle* {
    for (const gait::Hurdle& h : keep_out_) {
      if (h.obstacle == id) return &h;
    }
    return nullptr;
  };

  // A crossing under way keeps its lead footfall; it is re-solved each step on fresh perception.
  if (lock_) {
    const gait::Hurdle* h = find(lock_->obstacle);
    const int m = lock_->lead_landing - footfalls_;
    if (h != nullptr && m >= 0) {
      const gait::CrossingPlan plan = gait::PlanCrossing(context, *h, m, config_.gait);
      if (plan.feasible) return plan.steps[0];
    }
    lock_.reset();
  }

  // The nearest hurdle whose tau, counted from the coming footfall, is within look_ahead steps --
  // tau(obstacle) - tau(foot) < 2 t_s, the paper's rule -- or one step more. The extra step lets
  // the planner choose which footfall leads: a deep obstacle met in an unlucky phase of the gait
  // cannot be given 0.8 / 0.35 by the last two steps alone (0.6-1.4 of normal). The adjustments
  // themselves stay within the last two steps: a plan whose lead lands four footfalls ahead keeps
  // this step normal and is not locked in.
  for (const gait::Hurdle& h : keep_out_) {
    // Already under the feet (the trail foot still to pass it): nothing left to time.
    if (h.near < context.toe + config_.gait.edge_margin_m) continue;
    if (h.near - nominal >= (config_.gait.look_ahead_steps + 1.0) * nominal) break;
    const gait::CrossingPlan plan = gait::PlanBestCrossing(context, h, config_.gait);
    const std::size_t index = static_cast<std::size_t>(&h - keep_out_.data());
    if (plan.feasible) {
      if (plan.lead_landing <= 3) {
        lock_ = MakeLock(h.obstacle, footfalls_ + plan.lead_landing, keep_out_lateral_[index]);
      }
      return plan.steps[0];
    }
    SwitchToWalkAround(h.obstacle, t, "no foot placement clears it");
    break;
  }

  // No crossing to prepare: a normal step, unless it would land on something; then the nearest
  // clear length, shorter first.
  if (gait::FootfallIsClear(context, nominal, config_.gait.edge_margin_m)) return nominal;
  const double lo = config_.gait.min_step_ratio * nominal;
  const double hi = config_.gait.max_step_ratio * nominal;
  for (double d = 0.005; d <= hi - lo; d += 0.005) {
    if (nominal - d >= lo &&
        gait::FootfallIsClear(context, nominal - d, config_.gait.edge_margin_m)) {
      return nominal - d;
    }
    if (nominal + d <= hi &&
        gait::FootfallIsClear(context, nominal + d, config_.gait.edge_margin_m)) {
      return nominal + d;
    }
  }
  return lo;
}

void Walker::SwitchToWalkAround(ObstacleId id, double t, const char* why) {
  std::erase(hurdles_, id);
  verdicts_[id.index()] = Verdict::kWalkAround;
  avoid_.push_back(id);
  Decision d;
  d.obstacle = id;
  d.t_s = t;
  const world::Obstacle& o = world_.obstacle(id);
  d.height_over_eye = o.height / body_.eye_height;
  d.height_over_leg = o.height / body_.leg_length;
  d.action = record::Action::kWalkAround;
  d.reason = why;
  record_.decisions.push_back(d);
}

void Walker::ShapeSwing(Footstep& step) {
  const Vec2 mid = 0.5 * (step.from + step.to);
  const double radius = 0.5 * (step.to - step.from).norm() + body_.foot_length;
  world_.QueryDisc(mid, radius, scratch_ids_);
  for (const ObstacleId id : scratch_ids_) {
    const world::Obstacle& o = world_.obstacle(id);
    const std::optional<world::Interval> over = gait::FootOverInterval(o, step, body_);
    if (!over) continue;
    const double clearance = (swung_over_[id.index()] ? config_.gait.trail_clearance_over_leg
                                                      : config_.gait.lead_clearance_over_leg) *
                             body_.leg_length;
    swung_over_[id.index()] = true;
    const double apex = o.height + clearance;
    if (!step.crossing) {
      step.crossing = true;
      step.apex_m = apex;
      step.hold_begin = over->lo;
      step.hold_end = over->hi;
    } else {
      step.apex_m = std::max(step.apex_m, apex);
      step.hold_begin = std::min(step.hold_begin, over->lo);
      step.hold_end = std::max(step.hold_end, over->hi);
    }
  }
}

void Walker::RecordPassedHurdles(const RootKey& root, const Vec2& heading) {
  const double rear_foot = std::min((planted_[0] - root.position).dot(heading),
                                    (planted_[1] - root.position).dot(heading));
  std::erase_if(hurdles_, [&](ObstacleId id) {
    const world::Obstacle& o = world_.obstacle(id);
    const std::optional<world::Interval> strip =
        world::StripInterval(o, root.position, heading, FeetCorridorHalfWidth());
    const double behind = rear_foot - body_.heel_behind_centre;
    const bool passed =
        strip ? strip->hi < behind
              : (world::ClosestPoint(o, root.position) - root.position).dot(heading) < behind;
    if (!passed) return false;
    // The swings that went over it, in landing order: the first leads, the second trails.
    Crossing c;
    c.obstacle = id;
    const int first = record_.first_footstep;
    for (int i = 0; i < static_cast<int>(record_.footsteps.size()); ++i) {
      const Footstep& s = record_.footsteps[static_cast<std::size_t>(i)];
      if (!gait::CrossingFraction(o, s.from, s.to)) continue;
      if (c.lead_step < 0) {
        c.lead_step = first + i;
      } else if (c.trail_step < 0) {
        c.trail_step = first + i;
      }
    }
    if (c.lead_step >= 0) {
      const Footstep& lead = record_.footsteps[static_cast<std::size_t>(c.lead_step - first)];
      c.lead = lead.foot;
      c.lead_fraction = *gait::CrossingFraction(o, lead.from, lead.to);
      c.lead_clearance_m = gait::SwingClearance(o, lead, body_).value_or(0.0);
      if (c.trail_step >= 0) {
        const Footstep& trail = record_.footsteps[static_cast<std::size_t>(c.trail_step - first)];
        c.trail_fraction = *gait::CrossingFraction(o, trail.from, trail.to);
        c.trail_clearance_m = gait::SwingClearance(o, trail, body_).value_or(0.0);
      }
      record_.crossings.push_back(c);
    }
    if (lock_ && lock_->obstacle == id) lock_.reset();
    std::erase_if(memories_, [&](const HurdleMemory& m) { return m.obstacle == id; });
    return true;
  });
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

ActorRecord Walker::TakeRecord(double end_time) {
  if (phase_ != Phase::kDone) {
    record_.root.push_back(RootAtTime(end_time));
    End(end_time, EndReason::kTimeLimit);
  }
  return std::move(record_);
}

}  // namespace tauwalk::sim
