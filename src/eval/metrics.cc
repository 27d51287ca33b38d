#include "tauwalk/eval/metrics.h"
#include "tauwalk/core/statistics.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <tuple>
#include <utility>

#include "tauwalk/gait/swing.h"

namespace tauwalk::eval {
namespace {

using record::ActorRecord;
using record::Footstep;

// Steps left out of the step length and width figures at each end of a walk: the start accelerates
// from standing and the stop brings the feet together, so neither is a steady step.
constexpr int kStartSteps = 2;
constexpr int kStopSteps = 2;
// tracecheck.py's rule for a step "adjusted" before a crossing: its length departs from the normal
// step length by more than 10 %, and only the 8 steps before the lead swing are reported.
constexpr double kAdjustedStepTolerance = 0.10;
constexpr int kAdjustedStepsWindow = 8;
// Durations and lengths below these are degenerate (a swing in place, two keys at one time).
constexpr double kMinDurationS = 1e-9;
constexpr double kMinLengthM = 1e-9;
// Two contact events of one kind with one obstacle belong to one episode when the second begins no
// later than this after the first ends. [s]
constexpr double kEpisodeGapS = 1e-9;

// ---------------------------------------------------------------- small helpers

// Footstep indices in landing order. The record promises landing order already; a stable sort by
// land_s keeps it when it holds (tracecheck.py sorts the same way) and repairs it when it does not.
std::vector<int> LandingOrder(const std::vector<Footstep>& steps) {
  std::vector<int> order(steps.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return steps[a].land_s < steps[b].land_s; });
  return order;
}

bool IsKnownObstacle(const world::World& world, ObstacleId id) {
  return id.valid() && id.index() < world.obstacles().size();
}

// When the actor stopped: the latest of its end time, last landing and last root key.
double EndTime(const ActorRecord& actor) {
  double end = actor.time_s;
  for (const Footstep& s : actor.footsteps) end = std::max(end, s.land_s);
  if (!actor.root.empty()) end = std::max(end, actor.root.back().t);
  return end;
}

double StartTime(const ActorRecord& actor) {
  return actor.root.empty() ? actor.start_time_s : actor.root.front().t;
}

// Where the root stopped; an actor with no root path stands between its stance feet.
Vec2 FinalRootPosition(const ActorRecord& actor) {
  return actor.root.empty() ? Vec2(0.5 * (actor.stance_left + actor.stance_right))
                            : actor.root.back().position;
}

// ---------------------------------------------------------------- gait

// Between keys the root moves at key.speed (RootKey), so the path length is speed x duration.
double RootPathLength(const std::vector<record::RootKey>& root) {
  double length = 0.0;
  for (std::size_t k = 0; k + 1 < root.size(); ++k) {
    length += root[k].speed * std::max(root[k + 1].t - root[k].t, 0.0);
  }
  return length;
}

// The intervals during which at least one foot is in the air, disjoint and sorted, so the time both
// feet are down over any window is the window minus its overlap with them.
class AirborneTimeline {
 public:
  explicit AirborneTimeline(const std::vector<Footstep>& steps) {
    std::vector<world::Interval> swings;
    swings.reserve(steps.size());
    for (const Footstep& s : steps) {
      if (s.land_s > s.lift_s) swings.push_back({s.lift_s, s.land_s});
    }
    std::sort(swings.begin(), swings.end(), [](const world::Interval& a, const world::Interval& b) {
      return std::tie(a.lo, a.hi) < std::tie(b.lo, b.hi);
    });
    for (const world::Interval& s : swings) {
      if (!spans_.empty() && s.lo <= spans_.back().hi) {
        spans_.back().hi = std::max(spans_.back().hi, s.hi);
      } else {
        spans_.push_back(s);
      }
    }
  }

  double AirborneWithin(double t0, double t1) const {
    auto it = std::upper_bound(spans_.begin(), spans_.end(), t0,
                               [](double t, const world::Interval& s) { return t < s.hi; });
    double airborne = 0.0;
    for (; it != spans_.end() && it->lo < t1; ++it) {
      airborne += std::max(std::min(it->hi, t1) - std::max(it->lo, t0), 0.0);
    }
    return airborne;
  }

 private:
  std::vector<world::Interval> spans_;
};

// Stance and double support per gait cycle: from a landing of one foot to that foot's next landing.
void MeasureCycles(const std::vector<Footstep>& steps, const std::vector<int>& order,
                   GaitFigures& gait) {
  const AirborneTimeline airborne(steps);
  std::vector<double> stance;
  std::vector<double> double_support;
  int last_landing[2] = {-1, -1};  // per foot, the footstep that planted it
  for (int j : order) {
    const Footstep& next = steps[j];
    int& previous = last_landing[static_cast<int>(next.foot)];
    if (previous >= 0) {
      const Footstep& plant = steps[previous];
      const double cycle = next.land_s - plant.land_s;
      if (cycle > kMinDurationS) {
        stance.push_back((next.lift_s - plant.land_s) / cycle);
        const double both_down = cycle - airborne.AirborneWithin(plant.land_s, next.land_s);
        double_support.push_back(both_down / cycle);
      }
    }
    previous = j;
  }
  gait.stance_fraction = Median(std::move(stance));
  gait.double_support_fraction = Median(std::move(double_support));
}

// Step length and width between consecutive landings, along the mean heading of the two feet.
void MeasureSteps(const std::vector<Footstep>& steps, const std::vector<int>& order,
                  GaitFigures& gait) {
  const int n = static_cast<int>(order.size());
  if (n < 2) return;
  int first = kStartSteps;
  int last = n - 1 - kStopSteps;
  if (first > last) {  // too short to have steady steps: use them all
    first = 1;
    last = n - 1;
  }
  std::vector<double> lengths;
  std::vector<double> widths;
  for (int k = first; k <= last; ++k) {
    const Footstep& a = steps[order[k - 1]];
    const Footstep& b = steps[order[k]];
    Vec2 heading = YawToDirection(a.to_yaw) + YawToDirection(b.to_yaw);
    // Opposed feet have no mean heading; the later foot's is the better guess.
    heading = heading.norm() > kMinLengthM ? heading.normalized() : YawToDirection(b.to_yaw);
    const Vec2 advance = b.to - a.to;
    lengths.push_back(advance.dot(heading));
    widths.push_back(std::abs(advance.dot(LeftOf(heading))));
  }
  const auto [min_it, max_it] = std::minmax_element(lengths.begin(), lengths.end());
  gait.step_length_min_m = *min_it;
  gait.step_length_max_m = *max_it;
  gait.step_length_median_m = Median(std::move(lengths));
  gait.step_width_median_m = Median(std::move(widths));
}

GaitFigures MeasureGait(const ActorRecord& actor, const std::vector<int>& order) {
  GaitFigures gait;
  const std::vector<Footstep>& steps = actor.footsteps;
  gait.steps = static_cast<int>(steps.size());
  gait.distance_m = RootPathLength(actor.root);
  if (steps.empty()) return gait;
  double first_lift = std::numeric_limits<double>::infinity();
  double last_land = -std::numeric_limits<double>::infinity();
  for (const Footstep& s : steps) {
    first_lift = std::min(first_lift, s.lift_s);
    last_land = std::max(last_land, s.land_s);
  }
  gait.walking_time_s = std::max(last_land - first_lift, 0.0);
  if (gait.walking_time_s > kMinDurationS) {
    gait.speed_mps = gait.distance_m / gait.walking_time_s;
    gait.cadence_steps_per_min = 60.0 * gait.steps / gait.walking_time_s;
  }
  MeasureSteps(steps, order, gait);
  MeasureCycles(steps, order, gait);
  return gait;
}

// ---------------------------------------------------------------- contacts

// One contact before episodes are merged: obstacle and kind, the time span it lasts, its depth.
struct ContactEvent {
  std::uint32_t obstacle = 0;
  ContactKind kind = ContactKind::kBody;
  double begin_s = 0.0;
  double end_s = 0.0;
  double depth_m = 0.0;
};

auto EventKey(const ContactEvent& e) {
  return std::make_tuple(static_cast<int>(e.kind), e.obstacle, e.begin_s, e.end_s, e.depth_m);
}

// Merges overlapping or touching events of one kind with one obstacle into episodes, each reported
// at its first moment with its deepest depth, ordered by time, then kind, then obstacle.
std::vector<Contact> MergeEpisodes(std::vector<ContactEvent> events, const world::World& world) {
  std::sort(events.begin(), events.end(),
            [](const ContactEvent& a, const ContactEvent& b) { return EventKey(a) < EventKey(b); });
  std::vector<ContactEvent> episodes;
  for (const ContactEvent& e : events) {
    ContactEvent* open = episodes.empty() ? nullptr : &episodes.back();
    if (open != nullptr && open->kind == e.kind && open->obstacle == e.obstacle &&
        e.begin_s <= open->end_s + kEpisodeGapS) {
      open->end_s = std::max(open->end_s, e.end_s);
      open->depth_m = std::max(open->depth_m, e.depth_m);
    } else {
      episodes.push_back(e);
    }
  }
  std::sort(episodes.begin(), episodes.end(), [](const ContactEvent& a, const ContactEvent& b) {
    return std::make_tuple(a.begin_s, static_cast<int>(a.kind), a.obstacle) <
           std::make_tuple(b.begin_s, static_cast<int>(b.kind), b.obstacle);
  });
  std::vector<Contact> contacts;
  contacts.reserve(episodes.size());
  for (const ContactEvent& e : episodes) {
    const world::Obstacle& o = world.obstacle(ObstacleId(e.obstacle));
    contacts.push_back(Contact{o.id, o.name, e.kind, e.begin_s, e.depth_m});
  }
  return contacts;
}

// A planted foot: where and how it stands, and for how long.
struct Plant {
  Vec2 centre = Vec2::Zero();
  double yaw = 0.0;
  double begin_s = 0.0;
  double end_s = 0.0;
};

// How deep a planted foot stands on `o`, or nothing when it does not. The foot rectangle is sampled
// at its corners, edge midpoints and centre; the obstacle's centre is added when it lies under the
// foot, so a can smaller than the foot is not missed between the samples.
std::optional<double> FootDepth(const world::Obstacle& o, const Plant& plant,
                                const body::Body& body) {
  const Vec2 forward = YawToDirection(plant.yaw);
  const Vec2 left = LeftOf(forward);
  const double half_width = 0.5 * body.foot_width;
  std::optional<double> depth;
  const auto sample = [&](const Vec2& p) {
    if (world::Contains(o, p)) depth = std::max(depth.value_or(0.0), world::DepthInside(o, p));
  };
  for (const double along : {-body.heel_behind_centre, 0.0, body.toe_ahead_of_centre}) {
    for (const double side : {-half_width, 0.0, half_width}) {
      sample(plant.centre + along * forward + side * left);
    }
  }
  const Vec2 offset = o.center - plant.centre;
  const double along = offset.dot(forward);
  if (along >= -body.heel_behind_centre && along <= body.toe_ahead_of_centre &&
      std::abs(offset.dot(left)) <= half_width) {
    sample(o.center);
  }
  return depth;
}

// Every planted foot: the two stance feet, then each landing, each held until that foot next lifts.
std::vector<Plant> Plants(const ActorRecord& actor, const std::vector<int>& order) {
  const std::vector<Footstep>& steps = actor.footsteps;
  const double end = EndTime(actor);
  // Each plant ends when that foot next lifts: walk the landings from the last back, carrying per
  // foot the lift-off that follows; what is left at the front ends the stance plants.
  double next_lift[2] = {end, end};
  std::vector<double> plant_end(steps.size(), end);
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    const Footstep& s = steps[*it];
    double& lift = next_lift[static_cast<int>(s.foot)];
    plant_end[*it] = lift;
    lift = s.lift_s;
  }
  std::vector<Plant> plants;
  plants.reserve(steps.size() + 2);
  const double start = StartTime(actor);
  plants.push_back(
      {actor.stance_left, actor.stance_yaw, start, next_lift[static_cast<int>(record::Foot::kLeft)]});
  plants.push_back({actor.stance_right, actor.stance_yaw, start,
                    next_lift[static_cast<int>(record::Foot::kRight)]});
  for (int i : order) {
    plants.push_back({steps[i].to, steps[i].to_yaw, steps[i].land_s, plant_end[i]});
  }
  return plants;
}

void FindFootContacts(const world::World& world, const ActorRecord& actor,
                      const std::vector<int>& order, std::vector<ObstacleId>& candidates,
                      std::vector<ContactEvent>& events) {
  const body::Body& body = actor.body;
  const double reach = std::hypot(std::max(body.heel_behind_centre, body.toe_ahead_of_centre),
                                  0.5 * body.foot_width);
  for (const Plant& plant : Plants(actor, order)) {
    world.QueryDisc(plant.centre, reach, candidates);
    for (ObstacleId id : candidates) {
      if (const std::optional<double> depth = FootDepth(world.obstacle(id), plant, body)) {
        events.push_back(
            {id.index(), ContactKind::kFootOnObstacle, plant.begin_s, plant.end_s, *depth});
      }
    }
  }
}

// The root at kRootSampleRateHz over its recorded span, both ends included; none without a root
// path.
std::vector<record::RootKey> SampleRoot(const ActorRecord& actor) {
  if (actor.root.empty()) return {};
  const double start = actor.root.front().t;
  const double end = actor.root.back().t;
  const double span = std::max(end - start, 0.0);
  const auto count = static_cast<std::size_t>(std::ceil(span * kRootSampleRateHz - 1e-9));
  std::vector<record::RootKey> samples;
  samples.reserve(count + 1);
  for (std::size_t i = 0; i <= count; ++i) {
    const double t = std::min(start + static_cast<double>(i) / kRootSampleRateHz, end);
    samples.push_back(record::RootAt(actor, t));
  }
  return samples;
}

void FindBodyContacts(const world::World& world, const ActorRecord& actor,
                      const std::vector<record::RootKey>& samples, std::vector<ObstacleId>& candidates,
                      std::vector<ContactEvent>& events) {
  const double half_width = actor.body.half_width();
  for (const record::RootKey& sample : samples) {
    world.QueryDisc(sample.position, half_width, candidates);
    for (ObstacleId id : candidates) {
      const world::Obstacle& o = world.obstacle(id);
      // Below the knee the legs step over or against it; the body only meets what stands taller.
      if (o.height <= actor.body.knee_height) continue;
      const double distance = world::DistanceTo(o, sample.position);
      if (distance < half_width) {
        events.push_back({id.index(), ContactKind::kBody, sample.t,
                          sample.t + 1.0 / kRootSampleRateHz, half_width - distance});
      }
    }
  }
}

// ---------------------------------------------------------------- swings over obstacles

// For each obstacle (by id) the footsteps, in landing order, whose centre line crosses it.
using SwingsOver = std::map<std::uint32_t, std::vector<int>>;

// Walks every swing once: collects crossings of knee-high obstacles and swings through anything.
void MeasureSwings(const world::World& world, const ActorRecord& actor,
                   const std::vector<int>& order, std::vector<ObstacleId>& candidates,
                   SwingsOver& swings_over, std::vector<ContactEvent>& events) {
  const body::Body& body = actor.body;
  const double foot_reach =
      std::max(body.heel_behind_centre, body.toe_ahead_of_centre) + body.foot_width;
  for (int i : order) {
    const Footstep& s = actor.footsteps[i];
    const double length = (s.to - s.from).norm();
    if (length < kMinLengthM) continue;
    world.QueryDisc(0.5 * (s.from + s.to), 0.5 * length + foot_reach, candidates);
    for (ObstacleId id : candidates) {
      const world::Obstacle& o = world.obstacle(id);
      if (o.height <= body.knee_height && gait::CrossingFraction(o, s.from, s.to)) {
        swings_over[id.index()].push_back(i);
      }
      const std::optional<world::Interval> over = gait::FootOverInterval(o, s, body);
      if (!over) continue;
      const std::optional<double> clearance = gait::SwingClearance(o, s, body);
      if (clearance && *clearance < 0.0) {
        const double duration = s.land_s - s.lift_s;
        events.push_back({id.index(), ContactKind::kSwingThrough, s.lift_s + over->lo * duration,
                          s.lift_s + over->hi * duration, -*clearance});
      }
    }
  }
}

// tracecheck.py's adjusted_steps_before: over the landings before the lead swing (in landing order,
// `lead_rank` its position), the Euclidean distance between consecutive landings against the normal
// step length; k from 1 to lead_rank - 1, reported as lead_rank - 1 - k (0 = the step that lands
// right before the lead swing), only below kAdjustedStepsWindow, sorted and unique.
std::vector<int> AdjustedStepsBefore(const ActorRecord& actor, const std::vector<int>& order,
                                     int lead_rank) {
  std::vector<int> adjusted;
  const double nominal = actor.body.step_length;
  if (!(nominal > 0.0)) return adjusted;
  for (int k = 1; k < lead_rank; ++k) {
    const double length = (actor.footsteps[order[k]].to - actor.footsteps[order[k - 1]].to).norm();
    const int before = lead_rank - 1 - k;
    if (std::abs(length - nominal) > kAdjustedStepTolerance * nominal &&
        before < kAdjustedStepsWindow) {
      adjusted.push_back(before);
    }
  }
  std::sort(adjusted.begin(), adjusted.end());
  adjusted.erase(std::unique(adjusted.begin(), adjusted.end()), adjusted.end());
  return adjusted;
}

struct OverObstacle {
  double fraction = 0.0;
  double clearance_m = 0.0;
};

// Fraction and clearance of one swing whose centre line crosses `o`. The clearance falls back to
// the apex above the top (tracecheck.py's lead_apex_over_m) should the foot-over interval be empty
// although the centre line crosses the footprint, which exact geometry never gives.
OverObstacle MeasureSwingOver(const world::Obstacle& o, const Footstep& s, const body::Body& body) {
  return {gait::CrossingFraction(o, s.from, s.to).value_or(0.0),
          gait::SwingClearance(o, s, body).value_or(s.apex_m - o.height)};
}

std::vector<CrossingFigures> MeasureCrossings(const world::World& world, const ActorRecord& actor,
                                              const std::vector<int>& order,
                                              const SwingsOver& swings_over) {
  std::vector<int> rank(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) rank[order[k]] = static_cast<int>(k);
  std::vector<CrossingFigures> crossings;
  for (const auto& [index, swings] : swings_over) {
    const world::Obstacle& o = world.obstacle(ObstacleId(index));
    CrossingFigures c;
    c.obstacle = o.id;
    c.obstacle_name = o.name;
    c.obstacle_height_m = o.height;
    c.lead_step = swings[0];
    const OverObstacle lead = MeasureSwingOver(o, actor.footsteps[c.lead_step], actor.body);
    c.lead_fraction = lead.fraction;
    c.lead_clearance_m = lead.clearance_m;
    if (swings.size() > 1) {
      c.trail_step = swings[1];
      const OverObstacle trail = MeasureSwingOver(o, actor.footsteps[c.trail_step], actor.body);
      c.trail_fraction = trail.fraction;
      c.trail_clearance_m = trail.clearance_m;
    }
    c.adjusted_steps_before = AdjustedStepsBefore(actor, order, rank[c.lead_step]);
    crossings.push_back(std::move(c));
  }
  return crossings;
}

// ---------------------------------------------------------------- clearances and totals

double NormalSwingMinClearance(const ActorRecord& actor) {
  std::optional<double> lowest;
  for (const Footstep& s : actor.footsteps) {
    if (!s.crossing) lowest = std::min(lowest.value_or(s.apex_m), s.apex_m);
  }
  return lowest.value_or(0.0);
}

double WalkAroundMinSideClearance(const world::World& world, const ActorRecord& actor,
                                  const std::vector<record::RootKey>& samples) {
  std::vector<std::uint32_t> walked_around;
  for (const record::Decision& d : actor.decisions) {
    if (d.action == record::Action::kWalkAround && IsKnownObstacle(world, d.obstacle)) {
      walked_around.push_back(d.obstacle.index());
    }
  }
  std::sort(walked_around.begin(), walked_around.end());
  walked_around.erase(std::unique(walked_around.begin(), walked_around.end()), walked_around.end());
  std::optional<double> lowest;
  for (std::uint32_t index : walked_around) {
    const world::Obstacle& o = world.obstacle(ObstacleId(index));
    for (const record::RootKey& sample : samples) {
      const double side = world::DistanceTo(o, sample.position) - actor.body.half_width();
      lowest = std::min(lowest.value_or(side), side);
    }
  }
  return lowest.value_or(0.0);
}

void SummarizeCrossings(const std::vector<CrossingFigures>& crossings, Summary& lead_fraction,
                        Summary& trail_fraction, Summary& lead_clearance,
                        Summary& trail_clearance) {
  std::vector<double> lead_fractions, trail_fractions, lead_clearances, trail_clearances;
  for (const CrossingFigures& c : crossings) {
    lead_fractions.push_back(c.lead_fraction);
    lead_clearances.push_back(c.lead_clearance_m);
    if (c.trail_step >= 0) {
      trail_fractions.push_back(c.trail_fraction);
      trail_clearances.push_back(c.trail_clearance_m);
    }
  }
  lead_fraction = Summarize(lead_fractions);
  trail_fraction = Summarize(trail_fractions);
  lead_clearance = Summarize(lead_clearances);
  trail_clearance = Summarize(trail_clearances);
}

ActorMetrics EvaluateActor(const world::World& world, const ActorRecord& actor) {
  ActorMetrics m;
  m.id = actor.name;
  m.reached_goal = actor.reached_goal;
  m.time_s = actor.time_s;
  const std::vector<int> order = LandingOrder(actor.footsteps);
  const std::vector<record::RootKey> samples = SampleRoot(actor);
  m.goal_distance_m = (FinalRootPosition(actor) - actor.goal).norm();
  m.gait = MeasureGait(actor, order);
  for (const record::Decision& d : actor.decisions) {
    if (d.action == record::Action::kStepOver) {
      ++m.step_overs;
    } else {
      ++m.walk_arounds;
    }
  }

  std::vector<ObstacleId> candidates;  // reused by every query
  std::vector<ContactEvent> events;
  SwingsOver swings_over;
  MeasureSwings(world, actor, order, candidates, swings_over, events);
  FindFootContacts(world, actor, order, candidates, events);
  FindBodyContacts(world, actor, samples, candidates, events);
  m.contacts = MergeEpisodes(std::move(events), world);
  m.crossings = MeasureCrossings(world, actor, order, swings_over);
  SummarizeCrossings(m.crossings, m.lead_fraction, m.trail_fraction, m.lead_clearance_m,
                     m.trail_clearance_m);
  m.normal_swing_min_clearance_m = NormalSwingMinClearance(actor);
  m.walk_around_min_side_clearance_m = WalkAroundMinSideClearance(world, actor, samples);
  return m;
}

}  // namespace

const char* ContactKindName(ContactKind k) {
  switch (k) {
    case ContactKind::kFootOnObstacle:
      return "foot_on_obstacle";
    case ContactKind::kSwingThrough:
      return "swing_through";
    case ContactKind::kBody:
      return "body";
  }
  return "unknown";
}

Summary Summarize(const std::vector<double>& values) {
  Summary s;
  if (values.empty()) return s;
  s.count = static_cast<int>(values.size());
  s.min = values.front();
  s.max = values.front();
  double sum = 0.0;
  for (double v : values) {
    sum += v;
    s.min = std::min(s.min, v);
    s.max = std::max(s.max, v);
  }
  s.mean = sum / s.count;
  return s;
}

RunMetrics Evaluate(const world::World& world, const record::RunRecord& run) {
  RunMetrics metrics;
  std::vector<CrossingFigures> all_crossings;
  for (const ActorRecord& actor : run.actors) {
    ActorMetrics m = EvaluateActor(world, actor);
    metrics.actors_reached_goal += m.reached_goal ? 1 : 0;
    metrics.step_overs += m.step_overs;
    metrics.walk_arounds += m.walk_arounds;
    metrics.contacts += static_cast<int>(m.contacts.size());
    all_crossings.insert(all_crossings.end(), m.crossings.begin(), m.crossings.end());
    metrics.actors.push_back(std::move(m));
  }
  SummarizeCrossings(all_crossings, metrics.lead_fraction, metrics.trail_fraction,
                     metrics.lead_clearance_m, metrics.trail_clearance_m);
  return metrics;
}

const ActorMetrics* FindActorMetrics(const RunMetrics& metrics, std::size_t index,
                                     const std::string& id) {
  if (index < metrics.actors.size() && metrics.actors[index].id == id) {
    return &metrics.actors[index];
  }
  for (const ActorMetrics& actor : metrics.actors) {
    if (actor.id == id) return &actor;
  }
  return nullptr;
}

}  // namespace tauwalk::eval
