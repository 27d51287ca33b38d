#include "tauwalk/gait/crossing_tracker.h"

#include <algorithm>

#include "tauwalk/gait/swing.h"

namespace tauwalk::gait {
namespace {

// Lateral margin added to the feet's reach when deciding whether a low obstacle is in their way.
// [m]
constexpr double kFeetLateralMarginM = 0.03;
// How far inside an obstacle's lateral extent each foot's line must run to count as passing over
// it. [m]
constexpr double kLineOverMarginM = 0.05;
// Room for the obstacles being stepped over at once: they come a few at a time.
constexpr std::size_t kHurdlesReserved = 8;

}  // namespace

CrossingTracker::CrossingTracker(std::size_t obstacles) : swung_over_(obstacles, false) {
  memories_.reserve(kHurdlesReserved);
  keep_out_.reserve(kHurdlesReserved);
  keep_out_lateral_.reserve(kHurdlesReserved);
}

double CrossingTracker::FeetCorridorHalfWidth(const body::Body& body) {
  return 0.5 * body.step_width + 0.5 * body.foot_width + kFeetLateralMarginM;
}

void CrossingTracker::CollectHurdles(const StepStart& start, std::span<const ObstacleId> hurdles,
                                     const world::World& world, const body::Body& body,
                                     const perception::PerceptionConfig& perception) {
  keep_out_.clear();
  keep_out_lateral_.clear();
  const double dt = start.dt_s;
  const Vec2& heading = start.heading;
  perception::Eye now;
  now.position = start.eye_now;
  now.height = body.eye_height;
  now.heading = heading;
  perception::Eye before = now;
  // The eye one update earlier, on the way the root came: tau from two images of each point.
  before.position = start.eye_before;
  const double approach = std::max((now.position - before.position).dot(heading) / dt, 1e-6);
  const double corridor = FeetCorridorHalfWidth(body);
  for (const ObstacleId id : hurdles) {
    const std::optional<perception::Percept> p = perception::PerceiveObstacle(
        world.obstacle(id), before, now, dt, corridor, perception);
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
      memory->lateral = {p->lateral_min_over_eye * body.eye_height,
                         p->lateral_max_over_eye * body.eye_height};
      for (const record::Foot foot : {start.last_landed, record::Other(start.last_landed)}) {
        // The chord along this foot's own line: seen by an eye above that line.
        perception::Eye line_now = now;
        perception::Eye line_before = before;
        const Vec2 offset = LateralOffset(foot, start.footfalls + 1, body) * LeftOf(heading);
        line_now.position += offset;
        line_before.position += offset;
        const std::optional<perception::Percept> q = perception::PerceiveObstacle(
            world.obstacle(id), line_before, line_now, dt, 0.0, perception);
        const bool on_line = q && q->in_path && q->tau_s && q->tau_far_s;
        memory->middle[record::FootIndex(foot)] = on_line ? approach * 0.5 * (*q->tau_s + *q->tau_far_s)
                                                  : 0.5 * (memory->near + memory->far);
      }
    }
    // Once under the eye an obstacle is out of sight; the actor goes by where it saw it last and
    // how far it has walked since, as people do in the last steps before crossing.
    if (memory == nullptr) continue;
    const double walked = (now.position - memory->origin).dot(memory->heading);
    const double foot_along = start.foot_along_m;
    Hurdle h;
    h.obstacle = id;
    h.near = memory->near - walked - foot_along;
    h.far = memory->far - walked - foot_along;
    h.middle[0] = memory->middle[record::FootIndex(start.last_landed)] - walked - foot_along;
    h.middle[1] = memory->middle[record::FootIndex(record::Other(start.last_landed))] - walked - foot_along;
    // Insertion keeps both lists ordered by distance (there are only a few hurdles at a time).
    const auto at = std::find_if(keep_out_.begin(), keep_out_.end(),
                                 [&](const Hurdle& k) { return k.near > h.near; });
    const auto offset = at - keep_out_.begin();
    keep_out_.insert(at, h);
    keep_out_lateral_.insert(keep_out_lateral_.begin() + offset, memory->lateral);
  }
}

CrossingTracker::Lock CrossingTracker::MakeLock(ObstacleId obstacle, int lead_landing,
                                                const world::Interval& lateral,
                                                const body::Body& body) const {
  Lock lock;
  lock.obstacle = obstacle;
  lock.lead_landing = lead_landing;
  // Crossing fractions refer to each foot's own line of travel. An obstacle narrower than the step
  // width (a can) would pass between the two lines, so for the four footfalls of the crossing the
  // feet close in on its middle, both lines running over it.
  const double half = 0.5 * body.step_width;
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

double CrossingTracker::LateralOffset(record::Foot foot, int footfall,
                                      const body::Body& body) const {
  if (lock_ && lock_->narrow && footfall >= lock_->lead_landing - 2 &&
      footfall <= lock_->lead_landing + 1) {
    return lock_->lateral_centre + record::SideSign(foot) * lock_->lateral_half;
  }
  return 0.5 * body.step_width * record::SideSign(foot);
}

StepLengthChoice CrossingTracker::ChooseStepLength(const StepStart& start,
                                                   std::span<const ObstacleId> hurdles,
                                                   const world::World& world,
                                                   const body::Body& body, const GaitConfig& config,
                                                   const perception::PerceptionConfig& perception) {
  const double nominal = body.step_length;
  CollectHurdles(start, hurdles, world, body, perception);
  PlannerContext context;
  context.normal_step = nominal;
  context.previous_steps[0] = previous_steps_[0];
  context.previous_steps[1] = previous_steps_[1];
  context.heel = body.heel_behind_centre;
  context.toe = body.toe_ahead_of_centre;
  context.keep_out = keep_out_;
  StepLengthChoice choice;

  // A crossing under way keeps its lead footfall; it is re-solved each step on fresh perception.
  if (lock_) {
    const Hurdle* h = nullptr;
    for (const Hurdle& k : keep_out_) {
      if (k.obstacle == lock_->obstacle) {
        h = &k;
        break;
      }
    }
    const int m = lock_->lead_landing - start.footfalls;
    if (h != nullptr && m >= 0) {
      const CrossingPlan plan = PlanCrossing(context, *h, m, config);
      if (plan.feasible) {
        choice.length_m = plan.steps[0];
        return choice;
      }
    }
    lock_.reset();
  }

  // The nearest hurdle whose tau, counted from the coming footfall, is within look_ahead steps --
  // tau(obstacle) - tau(foot) < 2 t_s, the paper's rule -- or one step more. The extra step lets
  // the planner choose which footfall leads: a deep obstacle met in an unlucky phase of the gait
  // cannot be given 0.8 / 0.35 by the last two steps alone (0.6-1.4 of normal). The adjustments
  // themselves stay within the last two steps: a plan whose lead lands four footfalls ahead keeps
  // this step normal and is not locked in.
  for (const Hurdle& h : keep_out_) {
    // Already under the feet (the trail foot still to pass it): nothing left to time.
    if (h.near < context.toe + config.edge_margin_m) continue;
    if (h.near - nominal >= (config.look_ahead_steps + 1.0) * nominal) break;
    const CrossingPlan plan = PlanBestCrossing(context, h, config);
    const std::size_t index = static_cast<std::size_t>(&h - keep_out_.data());
    if (plan.feasible) {
      if (plan.lead_landing <= 3) {
        lock_ = MakeLock(h.obstacle, start.footfalls + plan.lead_landing, keep_out_lateral_[index],
                         body);
      }
      choice.length_m = plan.steps[0];
      return choice;
    }
    choice.walk_around = h.obstacle;
    choice.why = "no foot placement clears it";
    break;
  }

  // No crossing to prepare: a normal step, unless it would land on something; then the nearest
  // clear length, shorter first.
  choice.length_m = config.min_step_ratio * nominal;
  if (FootfallIsClear(context, nominal, config.edge_margin_m)) {
    choice.length_m = nominal;
    return choice;
  }
  const double lo = config.min_step_ratio * nominal;
  const double hi = config.max_step_ratio * nominal;
  for (double d = 0.005; d <= hi - lo; d += 0.005) {
    if (nominal - d >= lo && FootfallIsClear(context, nominal - d, config.edge_margin_m)) {
      choice.length_m = nominal - d;
      return choice;
    }
    if (nominal + d <= hi && FootfallIsClear(context, nominal + d, config.edge_margin_m)) {
      choice.length_m = nominal + d;
      return choice;
    }
  }
  return choice;
}

void CrossingTracker::ShapeSwing(record::Footstep& step, const world::World& world,
                                 const body::Body& body, const GaitConfig& config,
                                 std::vector<ObstacleId>& scratch) {
  const Vec2 mid = 0.5 * (step.from + step.to);
  const double radius = 0.5 * (step.to - step.from).norm() + body.foot_length;
  world.QueryDisc(mid, radius, scratch);
  for (const ObstacleId id : scratch) {
    const world::Obstacle& o = world.obstacle(id);
    const std::optional<world::Interval> over = FootOverInterval(o, step, body);
    if (!over) continue;
    const double clearance = (swung_over_[id.index()] ? config.trail_clearance_over_leg
                                                      : config.lead_clearance_over_leg) *
                             body.leg_length;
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

bool CrossingTracker::BothFeetPast(const world::Obstacle& obstacle, const Vec2& pelvis,
                                   const Vec2& heading, const Vec2 (&planted)[2],
                                   const body::Body& body) {
  const double rear_foot =
      std::min((planted[0] - pelvis).dot(heading), (planted[1] - pelvis).dot(heading));
  const std::optional<world::Interval> strip =
      world::StripInterval(obstacle, pelvis, heading, FeetCorridorHalfWidth(body));
  const double behind = rear_foot - body.heel_behind_centre;
  return strip ? strip->hi < behind
               : (world::ClosestPoint(obstacle, pelvis) - pelvis).dot(heading) < behind;
}

void CrossingTracker::Passed(ObstacleId obstacle) {
  if (lock_ && lock_->obstacle == obstacle) lock_.reset();
  std::erase_if(memories_, [&](const HurdleMemory& m) { return m.obstacle == obstacle; });
}

std::optional<record::Crossing> CrossingFromSwings(const world::Obstacle& obstacle,
                                                   const record::ActorRecord& record,
                                                   const body::Body& body) {
  // The swings that went over it, in landing order: the first leads, the second trails.
  record::Crossing c;
  c.obstacle = obstacle.id;
  const int first = record.first_footstep;
  for (int i = 0; i < static_cast<int>(record.footsteps.size()); ++i) {
    const record::Footstep& s = record.footsteps[static_cast<std::size_t>(i)];
    if (!CrossingFraction(obstacle, s.from, s.to)) continue;
    if (c.lead_step < 0) {
      c.lead_step = first + i;
    } else if (c.trail_step < 0) {
      c.trail_step = first + i;
    }
  }
  if (c.lead_step < 0) return std::nullopt;
  const record::Footstep& lead = record.footsteps[static_cast<std::size_t>(c.lead_step - first)];
  c.lead = lead.foot;
  c.lead_fraction = *CrossingFraction(obstacle, lead.from, lead.to);
  c.lead_clearance_m = SwingClearance(obstacle, lead, body).value_or(0.0);
  if (c.trail_step >= 0) {
    const record::Footstep& trail =
        record.footsteps[static_cast<std::size_t>(c.trail_step - first)];
    c.trail_fraction = *CrossingFraction(obstacle, trail.from, trail.to);
    c.trail_clearance_m = SwingClearance(obstacle, trail, body).value_or(0.0);
  }
  return c;
}

}  // namespace tauwalk::gait
