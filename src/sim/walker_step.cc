// The coming step of one walker: where it heads (the route's target, detours around what it walks
// around, the route's clearance from the planned obstacles, the others), what kind of step it is
// and where its foot lands. Each concern is asked of its stage; this file only orders them.
#include <algorithm>
#include <cmath>
#include <span>

#include "sim/walker.h"
#include "tauwalk/gait/swing.h"

namespace tauwalk::sim {
namespace {

// How far ahead the steering checks its path. [m]
constexpr double kSteeringLookAheadM = 8.0;
// Packed in a crowd, a walker looks this far along its route for the furthest corner it can head
// for straight. [m]
constexpr double kFurthestVisibleM = 15.0;
// A final step shorter than this fraction of the normal one is folded into the closing step.
constexpr double kShortestFinalStep = 0.25;
// The part of a normal swing (fractions of its length) over which the sole holds its clearance.
constexpr double kNormalHoldBegin = 0.3;
constexpr double kNormalHoldEnd = 0.7;
// A step that turns by the most a step may turn is this much slower (and so shorter); less of a
// turn slows it with the square of the turn.
constexpr double kTurnSlowing = 0.2;
// Standing with no first step clear toward its target, a walker looks for one this much further
// round each way, this many times (to a half turn).
constexpr double kFirstStepTurnDeg = 15.0;
constexpr int kFirstStepTurns = 12;
// How far into a wall, as a fraction of its half width, a walker pressed against it by others may
// have its body. [fraction]
constexpr double kBrushingDepth = 0.5;

}  // namespace

// The heading of the coming step, as the stages shape it.
struct Walker::Heading {
  Vec2 current{1.0, 0.0};         // Faced now.
  Vec2 heading{1.0, 0.0};         // Of the coming step.
  Vec2 to_target = Vec2::Zero();  // To the route's target.
  double ahead = 0.0;             // How far ahead the way is judged. [m]
  double max_turn_deg = 0.0;      // The most this step may turn. [deg]
  bool turn_on_the_spot = false;  // The target lies inside the walk's turning circle.
  // No clear way on: the feet close together (a stop, or a turn on the spot).
  bool blocked = false;
  double speed_fraction = 1.0;  // Of the walker's speed, for the others around.
  // How crowded it is around, by everyone and by those going its way (steering::SocialWalker).
  double crowding = 0.0;
  double stream = 0.0;
  // The pace was slowed for the others: shuffling among them, steps shorten at a steady cadence
  // (body::StepTimeAtPace) and land half a step ahead. A step slowed for a turn alone keeps the
  // walk ratio and the normal reach.
  bool paced_by_others = false;
};

void Walker::PlanNextStep(double t) {
  ForgetOldest();
  record::RootKey root = RootAtTime(t);
  if (t >= setup_.max_time_s) {
    root.speed = 0.0;
    record_.root.push_back(root);
    End(t, record::EndReason::kTimeLimit);
    return;
  }
  work_->neighbours.clear();
  if (m_.phase == Phase::kWalking) GatherNeighbours(root);
  const std::span<const steering::Neighbour> around = work_->neighbours;
  const double crowding =
      steering::CrowdingAt(steering::LocalDensity(root.position, around), config_.social);
  if (setup_.routed && crowding >= config_.social.dense_crowding) {
    const auto visible = [&](const Vec2& point) {
      return StraightWayIsClear(root.position, point, crowding);
    };
    route_.PassCorners(root.position, config_.steering.waypoint_radius_m, visible);
  } else {
    route_.PassCorners(root.position, config_.steering.waypoint_radius_m);
  }
  Heading h = ChooseHeading(root, crowding);
  h.stream = steering::Crowding(root.position, YawToDirection(root.yaw), around, config_.social);
  // Other walkers: the step turns or shortens to keep clear of them, unless a crossing is being
  // timed (its steps are fixed by the obstacle) or the walk is starting or ending.
  if (m_.phase == Phase::kWalking && !h.blocked && verdicts_.to_step_over().empty() &&
      !gait_.timing_a_crossing()) {
    if (!StepAmongOthers(t, root, h)) return;
    // Sharp turns are taken with shorter steps.
    const double turn = std::acos(std::clamp(h.heading.dot(h.current), -1.0, 1.0));
    const double full = DegToRad(config_.steering.max_turn_per_step_deg);
    h.speed_fraction =
        std::min(h.speed_fraction, 1.0 - kTurnSlowing * std::pow(std::min(turn / full, 1.0), 2.0));
    if (h.turn_on_the_spot) {
      h.speed_fraction = std::min(h.speed_fraction, config_.social.min_speed_fraction);
    }
  }
  CommitStep(t, root, h);
}

Walker::Heading Walker::ChooseHeading(const record::RootKey& root, double crowding) {
  Heading h;
  h.crowding = crowding;
  h.current = YawToDirection(root.yaw);
  h.heading = h.current;
  h.to_target = RouteTarget(root.position, crowding) - root.position;
  // What lies ahead is judged over the way to the corner headed for (or the goal), not just to
  // the pursuit point.
  h.ahead = std::max(h.to_target.norm(), (route_.next_corner() - root.position).norm());
  // A target inside the circle the walk turns on at its fullest turn cannot be reached by walking
  // on: people turn on the spot, with short steps turned twice as far. Setting off from standing,
  // the first step may turn as far.
  h.max_turn_deg = config_.steering.max_turn_per_step_deg;
  h.turn_on_the_spot = m_.phase == Phase::kWalking &&
                       steering::TargetIsBeyondTurn(root.yaw, h.to_target, body_.step_length,
                                                    config_.steering.max_turn_per_step_deg);
  if (h.turn_on_the_spot || m_.footfalls == 0) h.max_turn_deg *= 2.0;
  const double most = DegToRad(h.max_turn_deg);
  // Standing with the way on (or the way out from others) further round than a first step turns:
  // the feet turn the walker on the spot first, a closing step at a time.
  const Vec2 way = steering_.way_out.value_or(h.to_target);
  const double off_way = way.norm() > 1e-6 ? WrapAngle(DirectionToYaw(way) - root.yaw) : 0.0;
  if (m_.phase == Phase::kWalking && m_.footfalls == 0 && std::abs(off_way) > most) {
    h.blocked = true;
    m_.wait_after_closing = true;
    h.heading = YawToDirection(root.yaw + std::clamp(off_way, -most, most));
  }
  // Around what is walked around. With no clear way on, the walker stops where it is (feet
  // together) rather than walk into it; the run ends for it as blocked. Planned routes around
  // such things are the route planner's job, not this reactive layer's.
  steering::SteeringConfig steer = steering::InCrowd(config_.steering, h.crowding);
  steer.max_turn_per_step_deg = h.max_turn_deg;
  if (m_.phase == Phase::kWalking && !h.blocked && h.to_target.norm() > 1e-6) {
    bool clear = true;
    h.heading = steering::ChooseHeading(
        world_, verdicts_.to_walk_around(), root.position, h.current, h.to_target,
        std::min(h.ahead, kSteeringLookAheadM), body_, steer, &clear, &steering_.detour_side);
    if (!clear && (m_.footfalls > 0 || m_.restarts > 0)) {
      h.blocked = true;
      h.heading = h.current;
    }
  }
  LetGoPassedObstacles(root, h);
  // The route keeps clear of the planned obstacles along its lines, but the walk rounds its corners
  // and turns for others: the step's heading must keep the route's clearance from them too. Done
  // before the others are considered, whose choice then only turns to headings that are clear.
  if (m_.phase == Phase::kWalking && !h.blocked && setup_.routed) {
    // Two steps on, and the closing step that may have to follow: a turn of at most a step's
    // limit each step starts early enough to round a corner of what the route passed close by.
    steering::SteeringConfig route = steering::InCrowd(setup_.along_route, h.crowding);
    route.max_turn_per_step_deg = h.max_turn_deg;
    const std::optional<Vec2> kept = steering::KeepClearOfPlanned(
        world_, root.position, h.current, h.heading, (2.0 + kLandingReachSteps) * body_.step_length,
        body_, route, work_->planned_ids);
    // The way on lies behind, and the only heading that keeps clear walks away from it (along a
    // wall it was turned toward): better to stand and turn on the spot.
    const bool walks_away =
        kept && h.turn_on_the_spot && h.to_target.norm() > 1e-6 && kept->dot(h.to_target) < 0.0;
    if (kept && !walks_away) {
      h.heading = *kept;
    } else if (m_.footfalls > 0) {
      // Walking on would meet a wall (turned away from the route for others, say): stand, and
      // turn on the spot to where the way goes on.
      h.blocked = true;
      m_.wait_after_closing = true;
      h.heading = h.current;
    } else if (!FirstStepIsClear(root.position, h.current, h.heading)) {
      // Standing, the walker sets off all the same when its first step, and the closing step that
      // may follow it, keep its body off the walls (pressed close to one by others, say): going
      // on, it steers clear as it walks. When they do not, it turns on the spot toward a first
      // step that does, the nearest to where it is going (not toward a way out from the others:
      // it led here).
      steering_.way_out.reset();
      if (!StraightWayIsClear(root.position, route_.next_corner(), h.crowding)) {
        // Pushed off its route by others, it has the corner it heads for behind a wall: the
        // route is planned afresh from where it stands.
        route_.ReplanFrom(root.position);
        h.to_target = RouteTarget(root.position, h.crowding) - root.position;
      }
      const Vec2 wanted = h.to_target.norm() > 1e-6 ? Vec2(h.to_target.normalized()) : h.current;
      // Right before left, a turn of kFirstStepTurnDeg more each time round; with none clear, the
      // half turn.
      const auto clear_facing = [&](const Vec2& direction) {
        return FirstStepIsClear(root.position, direction, direction);
      };
      const double wanted_yaw = DirectionToYaw(wanted);
      Vec2 turned = wanted;
      bool clear = clear_facing(turned);
      for (int i = 1; i <= kFirstStepTurns && !clear; ++i) {
        for (const double side : {-1.0, 1.0}) {
          turned = YawToDirection(wanted_yaw + side * DegToRad(i * kFirstStepTurnDeg));
          clear = clear_facing(turned);
          if (clear) break;
        }
      }
      const double off = WrapAngle(DirectionToYaw(turned) - root.yaw);
      if (FirstStepIsClear(root.position, h.current, turned)) {
        h.heading = turned;  // Clear from where it faces: it sets off that way.
      } else {
        h.blocked = true;
        m_.wait_after_closing = true;
        h.heading = YawToDirection(root.yaw + std::clamp(off, -most, most));
      }
    }
  }
  return h;
}

Vec2 Walker::RouteTarget(const Vec2& position, double crowding) {
  if (!setup_.routed || crowding < config_.social.dense_crowding) return route_.Target(position);
  // Packed in, the way straight to a corner further on, or to the goal itself.
  const auto visible = [&](const Vec2& corner) {
    return StraightWayIsClear(position, corner, crowding);
  };
  return route_.FurthestVisible(position, kFurthestVisibleM, visible);
}

bool Walker::FirstStepIsClear(const Vec2& from, const Vec2& facing, const Vec2& heading) {
  // Pressed close to a wall by others, a walker may brush it with a shoulder, but its body goes no
  // further in than half its width: the pelvis keeps that (and the planning slack) from it over
  // the most the pelvis covers, a step with the closing step after it (ChooseStride), along the
  // chord between the way it faces and the heading (as the pelvis turns through a step).
  const Vec2 bisector = facing + heading;
  const Vec2 chord = bisector.squaredNorm() > 1e-12 ? Vec2(bisector.normalized()) : heading;
  steering::SteeringConfig brushing = setup_.along_route;
  brushing.side_clearance_m = -kBrushingDepth * body_.half_width();
  const double reach = body_.step_length;
  const std::span<const ObstacleId> planned = PlannedWithin(from, reach + body_.half_width() + 1.0);
  return steering::PathIsClear(world_, planned, from, chord, reach, body_, brushing) &&
         steering::PathIsClear(world_, planned, from, heading, reach, body_, brushing);
}

bool Walker::StraightWayIsClear(const Vec2& from, const Vec2& to, double crowding) {
  const steering::SteeringConfig clearance = steering::InCrowd(setup_.along_route, crowding);
  const Vec2 way = to - from;
  const double length = way.norm();
  if (length < 1e-6) return true;
  const std::span<const ObstacleId> planned = PlannedWithin(
      from + 0.5 * way, 0.5 * length + body_.half_width() + clearance.side_clearance_m + 1.0);
  return steering::PathIsClear(world_, planned, from, way / length, length, body_, clearance);
}

std::span<const ObstacleId> Walker::PlannedWithin(const Vec2& center, double radius_m) {
  std::vector<ObstacleId>& planned = work_->planned_ids;
  world_.QueryDisc(center, radius_m, planned);
  std::erase_if(planned, [&](ObstacleId id) { return !world_.obstacle(id).planned; });
  return planned;
}

void Walker::LetGoPassedObstacles(const record::RootKey& root, const Heading& h) {
  // An obstacle walked around is let go once the straight way to the target no longer meets it;
  // should it come back into the way it is perceived and decided afresh.
  if (h.to_target.norm() > 1e-6) {
    const Vec2 target_direction = h.to_target.normalized();
    verdicts_.ReleaseWalkedAround([&](ObstacleId id) {
      return steering::PathIsClear(world_, std::span(&id, 1), root.position, target_direction,
                                   h.ahead, body_, config_.steering);
    });
  }
  const Vec2& heading = h.heading;
  if (verdicts_.to_walk_around().empty()) steering_.detour_side = 0;
  // What is stepped over is done with once both feet are past it: the crossing is read back from
  // the swings that went over it.
  verdicts_.PassSteppedOver([&](ObstacleId id) {
    const world::Obstacle& o = world_.obstacle(id);
    if (!gait::CrossingTracker::BothFeetPast(o, root.position, heading, m_.planted, body_)) {
      return false;
    }
    if (const std::optional<record::Crossing> c = gait::CrossingFromSwings(o, record_, body_)) {
      record_.crossings.push_back(*c);
    }
    gait_.Passed(id);
    return true;
  });
}

bool Walker::StepAmongOthers(double t, const record::RootKey& root, Heading& h) {
  steering::StepAmongOthersInput in;
  in.self.crowding = h.crowding;
  in.self.stream = h.stream;
  in.self.to_go_m = route_.LeftToGo(root.position);
  in.self.position = root.position;
  in.self.facing = YawToDirection(root.yaw);
  in.self.speed = body_.speed;
  in.self.radius = body_.half_width();
  in.self.step_time_s = body_.step_time;
  in.self.setting_off = m_.footfalls == 0;
  // Packed in a stream, people keep up with the one ahead as it moves off (shorter steps,
  // quicker to speed).
  const double speed_up =
      h.stream >= config_.social.dense_crowding ? kSpeedUpPerStepInStream : kSpeedUpPerStep;
  in.self.fastest_fraction =
      std::clamp(root.speed / body_.speed + speed_up, config_.social.min_speed_fraction, 1.0);
  in.self.stop_distance_m = kLandingReachSteps * body_.step_length;
  if (route_.on_last_leg()) {
    in.self.stands_after_m = std::max((route_.destination() - root.position).norm(), 1e-3);
    if (!route_.unreachable() && desc_.leaves_at_goal) {
      in.self.leaves_after_m = in.self.stands_after_m;
    }
  }
  in.t_s = t;
  in.yaw = root.yaw;
  in.heading = h.heading;
  in.to_target = h.to_target;
  in.turn_rad = DegToRad(h.max_turn_deg);
  in.normal_turn_rad = DegToRad(config_.steering.max_turn_per_step_deg);
  in.standing = m_.footfalls == 0;
  // A turn away from a walker must keep clear of the obstacles around (not those stepped over):
  // what the route was planned around as closely as the route passes it, the rest with the
  // walk-around clearance.
  const double look_ahead = 2.0 * body_.step_length;
  std::vector<ObstacleId>& unplanned = work_->ids;
  std::vector<ObstacleId>& planned = work_->planned_ids;
  if (!work_->neighbours.empty()) {
    world_.QueryDisc(root.position,
                     look_ahead + body_.half_width() + config_.steering.side_clearance_m,
                     unplanned);
    std::erase_if(unplanned, [&](ObstacleId id) { return verdicts_.steps_over(id); });
    planned.clear();
    if (setup_.routed) {
      for (const ObstacleId id : unplanned) {
        if (world_.obstacle(id).planned) planned.push_back(id);
      }
      std::erase_if(unplanned, [&](ObstacleId id) { return world_.obstacle(id).planned; });
    }
  }
  const steering::SteeringConfig around = steering::InCrowd(config_.steering, h.crowding);
  const steering::SteeringConfig along_route = steering::InCrowd(setup_.along_route, h.crowding);
  const auto path_clear = [&](const Vec2& direction) {
    return steering::PathIsClear(world_, unplanned, root.position, direction, look_ahead, body_,
                                 around) &&
           steering::PathIsClear(world_, planned, root.position, direction, look_ahead, body_,
                                 along_route);
  };
  const steering::OthersStep step =
      steering::StepAmongOthers(steering_, in, work_->neighbours, config_.social, path_clear);
  if (step.took_way_out) m_.off_route = true;
  if (step.action == steering::OthersAction::kWait) {
    Wait(t, root);
    return false;
  }
  h.heading = step.heading;
  h.speed_fraction = step.speed_fraction;
  h.paced_by_others = step.speed_fraction < 1.0;
  if (step.action == steering::OthersAction::kStop) {
    h.blocked = true;
    m_.wait_after_closing = true;
  }
  return true;
}

void Walker::GatherNeighbours(const record::RootKey& root) {
  std::vector<steering::Neighbour>& neighbours = work_->neighbours;
  std::vector<std::uint32_t>& near_ids = work_->near_ids;
  const std::span<const steering::Neighbour> crowd = others_->crowd;
  others_->grid->Within(root.position, config_.social.neighbour_range_m, near_ids);
  const auto self = static_cast<std::uint32_t>(others_->self);
  std::erase_if(near_ids, [&](std::uint32_t i) { return i == self; });
  if (near_ids.size() > kMostNeighbours) {
    // In a dense crowd only the nearest count, ordered by where they are (not by the actors'
    // order, so that the choice does not depend on it; two at the very same place by index).
    const auto nearer = [&](std::uint32_t a, std::uint32_t b) {
      const Vec2& pa = crowd[a].position;
      const Vec2& pb = crowd[b].position;
      const double da = (pa - root.position).squaredNorm();
      const double db = (pb - root.position).squaredNorm();
      if (da != db) return da < db;
      if (pa.x() != pb.x()) return pa.x() < pb.x();
      if (pa.y() != pb.y()) return pa.y() < pb.y();
      return a < b;
    };
    const auto last = near_ids.begin() + static_cast<std::ptrdiff_t>(kMostNeighbours);
    std::nth_element(near_ids.begin(), last, near_ids.end(), nearer);
    near_ids.erase(last, near_ids.end());
    std::sort(near_ids.begin(), near_ids.end(), nearer);
  } else {
    // As a scan of the crowd would meet them.
    std::sort(near_ids.begin(), near_ids.end());
  }
  for (const std::uint32_t i : near_ids) neighbours.push_back(crowd[i]);
}

Walker::Stride Walker::ChooseStride(double t, const record::RootKey& root, const Heading& h,
                                    double foot_along) {
  const Vec2& heading = h.heading;
  // How far ahead of the pelvis the foot lands: half a step, so that the pelvis is midway between
  // the feet at each heel strike.
  const double reach = kLandingReachSteps * body_.step_length;
  const double nominal = body_.step_length;
  const double v = body_.speed;
  Stride stride;
  stride.speed = v;
  stride.reach = reach;
  double step_length = nominal;  // Along `heading`, from the planted foot. [m]
  // Paced by others packed in a stream, steps keep nearly the normal cadence (body.h).
  const double longest_step_s = h.stream >= config_.social.dense_crowding
                                    ? body::kLongestPackedStepTimeS
                                    : body::kLongestStepTimeS;

  const Vec2& destination = route_.destination();
  const double goal_along = (destination - root.position).dot(heading);
  const double remaining = goal_along - foot_along;
  const bool walking = m_.phase == Phase::kWalking && m_.footfalls > 0;
  const bool goal_is_close = walking && route_.on_last_leg() && remaining <= nominal &&
                             h.to_target.norm() <= reach + nominal;
  // Within the goal's radius the walk is over (a goal radius wider than the reach is met before the
  // last step would land level with the goal).
  const bool arrived = walking && route_.on_last_leg() && !route_.unreachable() &&
                       (desc_.goal - root.position).norm() <= desc_.goal_radius;
  if (m_.phase == Phase::kFinalStep || h.blocked || arrived ||
      (goal_is_close && remaining < kShortestFinalStep * nominal)) {
    // The other foot closes beside the last one; the pelvis settles between them.
    m_.phase = Phase::kClosingStep;
    stride.explicit_landing = true;
    stride.land_along = foot_along;
    stride.duration = body_.step_time;
    // Standing already, the feet turn the walker where it stands.
    stride.speed = m_.footfalls == 0 ? 0.0 : std::max(0.0, foot_along) / stride.duration;
  } else if (goal_is_close) {
    // The last step lands a foot level with the goal.
    m_.phase = Phase::kFinalStep;
    stride.explicit_landing = true;
    step_length = remaining;
    stride.land_along = goal_along;
    // At the pace chosen for the others around, as any step.
    stride.duration = step_length / (h.speed_fraction * v);
    stride.speed = std::max(0.0, goal_along - reach) / stride.duration;
  } else if (m_.footfalls == 0) {
    // Gait initiation: the pelvis starts from rest and covers what is left of the first step after
    // the reach, so the first foot lands one step ahead of the stance: a normal one, or among
    // others one as short as the pace they leave room for (at the walk ratio, below).
    if (h.paced_by_others) {
      stride.duration = body::StepTimeAtPace(body_.step_time, h.speed_fraction, longest_step_s);
      const double first_step = h.speed_fraction * v * stride.duration;
      stride.reach = kLandingReachSteps * first_step;
      stride.speed = (first_step - stride.reach) / stride.duration;
    } else {
      stride.duration = body_.step_time;
      stride.speed = (nominal - reach) / stride.duration;
    }
  } else if (h.speed_fraction < 1.0) {
    // Slower, for a sharp turn or for the others: a shorter step. At the body's walk ratio (step
    // length grows with the square root of speed, body.h); among others no longer than the
    // longest step, its foot landing half of it ahead of the pelvis.
    stride.speed = h.speed_fraction * v;
    if (h.paced_by_others) {
      stride.duration = body::StepTimeAtPace(body_.step_time, h.speed_fraction, longest_step_s);
      step_length = stride.speed * stride.duration;
      stride.reach = kLandingReachSteps * step_length;
    } else {
      step_length = nominal * std::sqrt(h.speed_fraction);
      stride.duration = step_length / stride.speed;
    }
  } else {
    gait::StepStart start;
    start.eye_before = RootAtTime(t - config_.dt_s).position;
    start.eye_now = root.position;
    start.heading = heading;
    start.dt_s = config_.dt_s;
    start.foot_along_m = foot_along;
    start.last_landed = m_.last_landed;
    start.footfalls = m_.footfalls;
    const gait::StepLengthChoice choice = gait_.ChooseStepLength(
        start, verdicts_.to_step_over(), world_, body_, config_.gait, config_.perception);
    if (choice.walk_around) {
      verdicts_.WalkAroundInstead(world_.obstacle(*choice.walk_around), body_, t, choice.why,
                                  record_.decisions);
    }
    step_length = choice.length_m;
    stride.duration = step_length / v;
  }
  return stride;
}

void Walker::CommitStep(double t, record::RootKey root, const Heading& h) {
  const Vec2& heading = h.heading;
  const double yaw = DirectionToYaw(heading);
  const record::Foot swing_foot = record::Other(m_.last_landed);
  const Vec2 planted = m_.planted[record::FootIndex(m_.last_landed)];
  const double foot_along = (planted - root.position).dot(heading);
  const Stride stride = ChooseStride(t, root, h, foot_along);
  const double duration = stride.duration;
  if (m_.phase != Phase::kClosingStep) steering_.WalkOn();  // Walking on: the wait is over.
  root.speed = stride.speed;
  SetSegment(root, yaw, duration);
  record_.root.push_back(root);
  m_.segment_end_position = m_.root.At(duration).position;

  record::Footstep step;
  step.foot = swing_foot;
  step.from = m_.planted[record::FootIndex(swing_foot)];
  // The swinging foot last landed two footsteps ago (footsteps alternate), or stands in the stance.
  const std::size_t count = record_.footsteps.size();
  step.from_yaw = count >= 2 ? record_.footsteps[count - 2].to_yaw : record_.stance_yaw;
  const Vec2 end_heading = YawToDirection(yaw);
  const Vec2 lateral =
      gait_.LateralOffset(swing_foot, m_.footfalls + 1, body_) * LeftOf(end_heading);
  if (stride.explicit_landing) {
    step.to = root.position + stride.land_along * heading + lateral;
  } else {
    step.to = m_.segment_end_position + stride.reach * end_heading + lateral;
  }
  step.to_yaw = yaw;
  step.land_s = t + duration;
  step.lift_s = t + std::min(body_.double_support, 0.45) * duration;
  step.apex_m = config_.gait.normal_clearance_over_leg * body_.leg_length;
  // The toe passes lowest through mid swing (minimum toe clearance), rising from toe-off and
  // falling to the heel strike around it.
  step.hold_begin = kNormalHoldBegin;
  step.hold_end = kNormalHoldEnd;
  gait_.ShapeSwing(step, world_, body_, config_.gait, work_->ids);
  record_.footsteps.push_back(step);
  gait_.StepPlanned((step.to - planted).dot(heading));
  m_.next_footfall_s = step.land_s;
}

}  // namespace tauwalk::sim
