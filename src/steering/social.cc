#include "tauwalk/steering/social.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "tauwalk/body/body.h"

namespace tauwalk::steering {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Below this a predicted contact counts as immediate: the energy stays finite and largest. [s]
constexpr double kShortestTauS = 0.05;
// A neighbour slower than this is taken as standing (or shuffling), not as walking. [m/s]
constexpr double kWalkingSpeed = 0.3;
// Heading offsets tried, in order (right before left, so that two walkers meeting head-on both
// pass on the right and do not mirror each other into a dance). [deg]
// Turns past the per-step limit (30 degrees by default) are open only to a walker turning on the
// spot or setting off from standing, whose limit is doubled.
// Past that, the wide turns are for a walker looking for any way out of a knot of others, which it
// turns on the spot to take.
constexpr std::array<double, 22> kTurnsDeg = {0,  -5,   5,   -10,  10,  -15, 15, -20,
                                              20, -30,  30,  -45,  45,  -60, 60, -90,
                                              90, -120, 120, -150, 150, 180};
constexpr std::array<double, 4> kSpeedSteps = {1.0, 0.8, 0.6, 0.0};  // 0: the slowest allowed

}  // namespace

namespace {

// People per square metre within kDensityRadiusM of `position`: the walker and the present
// neighbours there that `counts`. [1/m^2]
template <typename Counts>
double DensityOf(const Vec2& position, std::span<const Neighbour> neighbours, Counts counts) {
  int near = 1;
  for (const Neighbour& n : neighbours) {
    if (n.present && (n.position - position).squaredNorm() <= kDensityRadiusM * kDensityRadiusM &&
        counts(n)) {
      ++near;
    }
  }
  return near / (kPi * kDensityRadiusM * kDensityRadiusM);
}

}  // namespace

double LocalDensity(const Vec2& position, std::span<const Neighbour> neighbours) {
  return DensityOf(position, neighbours, [](const Neighbour&) { return true; });
}

double CrowdingAt(double density, const SocialConfig& config) {
  const double span = config.crowd_density_high - config.crowd_density_low;
  if (span <= 0.0) return density >= config.crowd_density_high ? 1.0 : 0.0;
  return std::clamp((density - config.crowd_density_low) / span, 0.0, 1.0);
}

double StreamDensity(const Vec2& position, const Vec2& facing,
                     std::span<const Neighbour> neighbours) {
  return DensityOf(position, neighbours,
                   [&](const Neighbour& n) { return n.facing.dot(facing) >= kSameWayCosine; });
}

double Crowding(const Vec2& position, const Vec2& facing, std::span<const Neighbour> neighbours,
                const SocialConfig& config) {
  return CrowdingAt(StreamDensity(position, facing, neighbours), config);
}

double FreeDistanceAhead(const Vec2& position, const Vec2& direction, double radius,
                         std::span<const Neighbour> neighbours) {
  double free = kInfinity;
  for (const Neighbour& n : neighbours) {
    if (!n.present) continue;
    const Vec2 p = n.position - position;
    const double along = p.dot(direction);
    if (along <= 0.0) continue;  // Behind, or beside.
    const double reach = radius + n.radius;
    const double lateral2 = p.squaredNorm() - along * along;
    if (lateral2 >= reach * reach) continue;  // Off to one side of the way.
    free = std::min(free, std::max(0.0, along - std::sqrt(reach * reach - lateral2)));
  }
  return free;
}

double TimeToCollision(const Vec2& p, const Vec2& v, double radius) {
  const double c = p.squaredNorm() - radius * radius;
  if (c <= 0.0) return 0.0;
  const double a = v.squaredNorm();
  const double b = p.dot(v);
  if (a <= 0.0 || b <= 0.0) return kInfinity;  // not approaching
  const double discriminant = b * b - a * c;
  if (discriminant <= 0.0) return kInfinity;  // passing clear
  return c / (b + std::sqrt(discriminant));   // the smaller root, without cancellation
}

double TimeToContact(const Vec2& p, std::span<const Leg> own, std::span<const Leg> other,
                     double radius) {
  // Constant relative velocity between consecutive ends of either walker's legs.
  Vec2 at = p;
  double t = 0.0;
  std::size_t i = 0;
  std::size_t j = 0;
  while (true) {
    const Vec2 own_v = i < own.size() ? own[i].velocity : Vec2::Zero();
    const Vec2 other_v = j < other.size() ? other[j].velocity : Vec2::Zero();
    const double own_end = i < own.size() ? own[i].until_s : kInfinity;
    const double other_end = j < other.size() ? other[j].until_s : kInfinity;
    const double end = std::min(own_end, other_end);
    const Vec2 closing = own_v - other_v;
    const double tau = TimeToCollision(at, closing, radius);
    if (t + tau <= end) return t + tau;
    if (!std::isfinite(end)) return kInfinity;
    at -= closing * (end - t);
    t = end;
    if (own_end <= end) ++i;
    if (other_end <= end) ++j;
  }
}

double TimeToCollisionStopping(const Vec2& p, const Vec2& own, double own_stop_s, const Vec2& other,
                               double other_stop_s, double radius) {
  const Leg own_leg{own, own_stop_s};
  const Leg other_leg{other, other_stop_s};
  return TimeToContact(p, std::span(&own_leg, 1), std::span(&other_leg, 1), radius);
}

double InteractionEnergy(double tau_s, const SocialConfig& config) {
  if (!std::isfinite(tau_s)) return 0.0;
  const double tau = std::max(tau_s, kShortestTauS);
  return config.energy_k / (tau * tau) * std::exp(-tau / config.tau0_s);
}

namespace {

// A body's depth (chest to back, with the arms' swing) over its shoulder width. [ratio]
constexpr double kBodyDepthOverWidth = 0.6;
// Up to this crowding walkers keep their shoulders' width from one another all round (as the
// sparse step does); from it to a crowding of 1, one behind another comes closer, down to their
// depth (a queue packed in).
constexpr double kApartUpToCrowding = 0.75;

// How close one body comes to another along its facing, as a fraction of their half widths
// together, at `crowding`. [ratio]
double DepthRatio(double crowding) {
  const double packed =
      std::clamp((crowding - kApartUpToCrowding) / (1.0 - kApartUpToCrowding), 0.0, 1.0);
  return 1.0 - packed * (1.0 - kBodyDepthOverWidth);
}
// Lanes in a crowd are this much of two bodies' reach apart (45 cm: Hoogendoorn & Daamen 2005):
// one whose centre is off a walker's way by less than this is in its lane. [ratio]
constexpr double kLaneOverReach = 0.5;
// How far, beyond a step's own length, a crossing walker is looked for. [m]
constexpr double kCrossingReachM = 2.0;
// One whose centre is off a walker's line by this much of the two bodies' reach is beside it.
constexpr double kBesideOverReach = 0.7;
// Paces a walker packed in a crowd tries for a heading, fastest first. [fraction]
constexpr std::array<double, 8> kCrowdPaces = {1.0, 0.85, 0.7, 0.55, 0.4, 0.3, 0.2, 0.1};

// Where a neighbour would stand should it stop as soon as it can (Neighbour::stopping). [m]
Vec2 StopPoint(const Neighbour& n) {
  Vec2 at = n.position;
  double from = 0.0;
  for (const Leg& leg : n.stopping) {
    if (!std::isfinite(leg.until_s) || leg.until_s <= from) continue;
    at += leg.velocity * (leg.until_s - from);
    from = leg.until_s;
  }
  return at;
}

// How far a walker can walk along `direction` before its body touches that of a neighbour at `q`
// facing `facing`; infinity when it never would. Bodies are shallower than they are wide: the two
// together are taken as an ellipse round the neighbour, `across_m` (the sum of the half widths)
// across its facing and `along_m` along it (DepthRatio of that), so one behind the other come
// closer than two side by side. Touching already, any way that does not press further in is free
// (the bodies slide past each other); one that does has no room. [m]
double RoomTo(const Vec2& position, const Vec2& direction, double across_m, double along_m,
              const Vec2& q, const Vec2& facing) {
  const Vec2 p = q - position;
  const Vec2 u = facing;
  const Vec2 v = LeftOf(facing);
  const double pu = p.dot(u) / along_m;
  const double pv = p.dot(v) / across_m;
  const double du = direction.dot(u) / along_m;
  const double dv = direction.dot(v) / across_m;
  // |p - s d|^2 in the ellipse's scaled frame: a s^2 - 2 b s + c; contact where it is 1.
  const double a = du * du + dv * dv;
  const double b = pu * du + pv * dv;
  const double c = pu * pu + pv * pv;
  if (c <= 1.0) return b > 1e-9 ? 0.0 : kInfinity;
  if (b <= 0.0 || a <= 0.0) return kInfinity;
  const double discriminant = b * b - a * (c - 1.0);
  if (discriminant <= 0.0) return kInfinity;
  return (c - 1.0) / (b + std::sqrt(discriminant));
}

// The room ahead of a walker along a heading.
struct Room {
  // To the one ahead in its lane, where it is now: the time gap is kept to it. [m]
  double in_lane = std::numeric_limits<double>::infinity();
  // To the others, where they would stand should they stop as soon as they can: the step, and the
  // closing step that could follow, must fit in it. [m]
  double stopped = std::numeric_limits<double>::infinity();
};

Room RoomAhead(const Vec2& position, const Vec2& direction, double radius, double to_go_m,
               double press, double depth_ratio, std::span<const Neighbour> neighbours) {
  Room room;
  for (const Neighbour& n : neighbours) {
    if (!n.present) continue;
    // Packed in a queue, who has less of the way to go goes first: the other, going the same way,
    // waits behind. (Each may have the other a little ahead, side by side, both heading for one
    // door; an order both agree on leaves no ring of walkers each waiting for the next.) Not so
    // for one coming the other way.
    // Only one beside (well off its line, or more to its side than ahead: shoulder to shoulder):
    // one in front is in the way, whatever the order.
    if (n.facing.dot(direction) > 0.0 && n.to_go_m > to_go_m) {
      const Vec2 p = n.position - position;
      const double reach = radius + n.radius;
      const double along = p.dot(direction);
      const double lateral2 = p.squaredNorm() - along * along;
      if (lateral2 >= kBesideOverReach * kBesideOverReach * reach * reach ||
          along * along < lateral2) {
        continue;
      }
    }
    // Packed in, two passing the other way turn their shoulders to slide past each other: their
    // bodies come as close as their depths, whichever side.
    const bool oncoming = n.facing.dot(direction) < -kSameWayCosine;
    const double across = press * (radius + n.radius) * (oncoming ? depth_ratio : 1.0);
    const double along = across * (oncoming ? 1.0 : depth_ratio);
    // In lanes about half a body apart (45 cm, overlapping like a zipper: Hoogendoorn & Daamen
    // 2005), people keep their headway to the one ahead in their own lane; the one ahead in the
    // next lane, staggered, only has to leave room for the bodies.
    // Those crossing or coming the other way are kept the time gap from whatever lane they are in.
    const bool same_way = n.facing.dot(direction) >= kSameWayCosine;
    const double lane = same_way ? kLaneOverReach : 1.0;
    room.in_lane = std::min(
        room.in_lane, RoomTo(position, direction, lane * across, along, n.position, n.facing));
    // One going the same way from behind (no further along this way than the walker) keeps clear
    // of it, as a follower does: where that one would stop is its own concern. (Its stop point can
    // lie beside the walker's way on, in the next lane, as the lanes close up at a door.)
    if (same_way && (n.position - position).dot(direction) <= 0.0) continue;
    room.stopped =
        std::min(room.stopped, RoomTo(position, direction, across, along, StopPoint(n), n.facing));
  }
  return room;
}

// Whether a step along `chord` at `speed` for `step_s` would run the walker's body through that of
// one crossing its way, should that one walk on or stop as soon as it can: the bodies' centres
// coming closer than their depths (shoulders may press; bodies do not pass through each other).
bool CrossesSomeone(const SocialWalker& self, const Vec2& chord, double speed, double step_s,
                    std::span<const Neighbour> neighbours) {
  const std::array<Leg, 2> own = {Leg{speed * chord, step_s}, Leg{Vec2::Zero()}};
  const double depth_ratio = DepthRatio(self.crowding);
  const double horizon = step_s + kCrossingReachM / std::max(speed, 1e-6);
  for (const Neighbour& n : neighbours) {
    if (!n.present) continue;
    const Vec2 p = n.position - self.position;
    const double depths = depth_ratio * self.press * (self.radius + n.radius);
    if (p.squaredNorm() > horizon * horizon * 4.0 + 1.0) continue;  // Too far to meet.
    if (p.squaredNorm() <= depths * depths) continue;  // Already that close: the room decides.
    const Leg walking_on{n.velocity};
    if (TimeToContact(p, own, std::span(&walking_on, 1), depths) < step_s ||
        TimeToContact(p, own, n.stopping, depths) < step_s) {
      return true;
    }
  }
  return false;
}

// How much a walker heading along `direction` at `speed` would meet those coming the other way,
// should they walk on as they go: the interaction energy of the time until the bodies touch,
// summed. Packed in, people pick the way behind one going their way rather than into one coming at
// them (the way lanes form in counterflow: Moussaid, Helbing & Theraulaz 2011).
double OncomingEnergy(const SocialWalker& self, const Vec2& direction, double speed,
                      std::span<const Neighbour> neighbours, const SocialConfig& config) {
  const Vec2 velocity = speed * direction;
  double energy = 0.0;
  for (const Neighbour& n : neighbours) {
    if (!n.present || n.facing.dot(self.facing) > -kSameWayCosine) continue;
    const Vec2 p = n.position - self.position;
    const double reach = self.radius + n.radius;
    if (p.squaredNorm() <= reach * reach) continue;  // Touching already: the room decides.
    const double tau = TimeToCollision(p, velocity - n.velocity, reach);
    if (tau < config.max_tau_s) energy += InteractionEnergy(tau, config);
  }
  return energy;
}

}  // namespace

SocialChoice ChooseCrowdStep(const SocialWalker& self, std::span<const Neighbour> neighbours,
                             double max_turn_rad, const SocialConfig& config,
                             FunctionRef<bool(const Vec2&)> is_clear) {
  const Vec2& preferred = self.preferred;
  const double yaw = DirectionToYaw(preferred);
  const double depth_ratio = DepthRatio(self.crowding);
  SocialChoice best;
  best.heading = preferred;
  best.stop = true;
  best.least_tau_s = kInfinity;
  double best_cost = kInfinity;
  for (const double turn_deg : kTurnsDeg) {
    const double turn = DegToRad(turn_deg);
    if (std::abs(turn) > max_turn_rad + 1e-9) continue;
    const Vec2 direction = turn_deg == 0.0 ? preferred : YawToDirection(yaw + turn);
    if (turn_deg != 0.0 && !is_clear(direction)) continue;
    const double turn_cost = config.turn_weight * (1.0 - direction.dot(preferred));
    if (turn_cost >= best_cost) continue;
    // The pelvis covers the step along the chord between the way it faces and the new heading.
    const Vec2 bisector = self.facing + direction;
    const Vec2 chord = bisector.squaredNorm() > 1e-12 ? Vec2(bisector.normalized()) : direction;
    const auto room_along = [&](const Vec2& way) {
      return RoomAhead(self.position, way, self.radius, self.to_go_m, self.press, depth_ratio,
                       neighbours);
    };
    const Room along_chord = room_along(chord);
    // Turning on from the way it faces, the chord is a way of its own; walking on, the same one.
    const Room along_heading = chord == direction ? along_chord : room_along(direction);
    const double room_in_lane = std::min(along_chord.in_lane, along_heading.in_lane);
    const double room_stopped = std::min(along_chord.stopped, along_heading.stopped);
    for (const double pace : kCrowdPaces) {
      const double fraction = std::min(pace, self.fastest_fraction);
      if (fraction < config.slowest_following_fraction) break;
      const double slow = 1.0 - fraction;
      const double cost = turn_cost + config.slow_weight * slow * slow;
      if (cost >= best_cost) break;  // Slower paces only cost more.
      const double step_s =
          body::StepTimeAtPace(self.step_time_s, fraction, body::kLongestPackedStepTimeS);
      // The step, and the closing step that could follow it (half of it), must fit in the room
      // ahead along its chord and its heading; and the pace keeps the time gap to the one ahead.
      const double needed = 1.5 * fraction * self.speed * step_s;
      if (needed > room_stopped || fraction * self.speed * config.time_gap_s > room_in_lane) {
        continue;
      }
      if (CrossesSomeone(self, chord, fraction * self.speed, step_s, neighbours)) continue;
      const double total =
          cost + OncomingEnergy(self, direction, fraction * self.speed, neighbours, config);
      if (total >= best_cost) break;
      best_cost = total;
      best.heading = direction;
      best.speed_fraction = fraction;
      best.stop = false;
      break;  // The fastest pace that fits this heading.
    }
  }
  best.adjusted = best.stop || best.speed_fraction != 1.0 || best.heading != preferred;
  return best;
}

SocialChoice ChooseSocialStep(const SocialWalker& self, std::span<const Neighbour> neighbours,
                              double max_turn_rad, const SocialConfig& config,
                              FunctionRef<bool(const Vec2&)> is_clear) {
  const Vec2& position = self.position;
  const Vec2& preferred = self.preferred;
  SocialChoice choice;
  choice.heading = preferred;
  choice.least_tau_s = kInfinity;
  const double range2 = config.neighbour_range_m * config.neighbour_range_m;
  bool any = false;
  for (const Neighbour& n : neighbours) {
    any = any || (n.present && (n.position - position).squaredNorm() <= range2);
  }
  if (!any) return choice;
  if (self.stream >= config.dense_crowding) {
    return ChooseCrowdStep(self, neighbours, max_turn_rad, config, is_clear);
  }

  // How crowded it is around: what the walker accepts near others shrinks with it.
  const double crowding = self.stream;
  const double accepted = 1.0 - crowding;
  const double contact_margin = config.contact_margin_m * accepted;
  const double personal_space = config.personal_space_m * accepted;
  // Setting off from standing, it waits for those who may turn its way, unless packed in among
  // them, where everyone's way is the crowd's.
  const bool waits_to_set_off = self.setting_off && crowding < 0.5;

  const double yaw = DirectionToYaw(preferred);
  // The cost of a candidate velocity, the least time-to-collision it meets, and whether it is safe.
  // Past `give_up_above` the candidate cannot be chosen (the cost only grows, term by term, as the
  // neighbours are added), and the scoring stops there: it then returns a cost above that and
  // leaves least_tau and safe partial. Once unsafe, a candidate's other neighbours are weighed for
  // its cost only.
  const auto score = [&](const Vec2& direction, double fraction, double* least_tau, bool* safe,
                         double give_up_above) {
    const double turn = 1.0 - direction.dot(preferred);
    const double slow = 1.0 - fraction;
    const double base = config.turn_weight * turn + config.slow_weight * slow * slow;
    *least_tau = kInfinity;
    *safe = true;
    if (base >= give_up_above) return base;
    const double speed = fraction * self.speed;
    const Vec2 velocity = speed * direction;
    const double stands_s = self.stands_after_m / speed;
    const double own_leaves_s = self.leaves_after_m / speed + self.step_time_s;  // closing step
    // Until the walker could stand: this step, then the closing step (taken as the time it would
    // need to cover the stopping distance at this velocity), then a reaction time.
    // The closing step carries the pelvis over the half step its leading foot lands ahead, and
    // slower steps are shorter (body.h): so is that half step.
    // Packed in among others, people step on with no more room than the step takes (the room
    // ahead, below, sets its pace): the stop after it and the reaction go as the crowding grows.
    const double step_s = body::StepTimeAtPace(self.step_time_s, fraction);
    const double horizon = step_s + accepted * (0.5 * step_s + config.reaction_s);
    // The pelvis turns through the step on an arc: it covers the step along the arc's chord,
    // halfway between the way it faces and the new heading, and walks on along the heading after.
    // The safety check follows that path; near others, the chord is where the bodies meet.
    const Vec2 bisector = self.facing + direction;
    const Vec2 chord = bisector.squaredNorm() > 1e-12 ? Vec2(bisector.normalized()) : direction;
    const std::array<Leg, 2> own_path = {Leg{speed * chord, std::min(step_s, stands_s)},
                                         Leg{velocity, stands_s}};
    double energy = 0.0;
    for (const Neighbour& n : neighbours) {
      const Vec2 p = n.position - position;
      const double distance2 = p.squaredNorm();
      if (!n.present || distance2 > range2) continue;
      const Vec2 closing = velocity - n.velocity;
      const double contact = self.radius + n.radius + contact_margin;
      const double personal = std::max(self.radius + n.radius + personal_space, contact);
      // Inside the other's personal space already, the energy goes by the time until the bodies
      // touch, so that the way out still costs less than the way in.
      const double tau =
          TimeToCollisionStopping(p, velocity, stands_s, n.velocity, n.stands_in_s,
                                  distance2 > personal * personal ? personal : contact);
      *least_tau = std::min(*least_tau, tau);
      if (tau < config.max_tau_s) energy += InteractionEnergy(tau, config);
      if (base + energy >= give_up_above) return base + energy;
      if (!*safe) continue;
      // One behind, whichever way this walker steps, is the one to keep clear: it has this walker
      // ahead of it, as a follower does the one it follows.
      if (p.dot(direction) <= 0.0 && p.dot(chord) <= 0.0 && distance2 > contact * contact) continue;
      // Touching already, only moving apart is safe. Otherwise the step must be safe if the other
      // walks on as it goes; and, for a walking neighbour on this walker's right, whom it gives
      // way to, also if that one slows as much as this walker would: two walkers who both slow to
      // let the other go first would meet where they both dawdle, so one of them (the one with the
      // other on its right, as on the road) takes care of it.
      const bool walking = n.velocity.squaredNorm() > kWalkingSpeed * kWalkingSpeed;
      const bool on_right = LeftOf(self.facing).dot(p) < 0.0;
      const bool gives_way = walking && on_right;
      // Whether they would touch, the other going `other`'s way, before this walker could stand
      // (or before either has reached its goal and left).
      const double until = std::min(horizon, std::min(own_leaves_s, n.leaves_in_s));
      const auto meets = [&](std::span<const Leg> other) {
        return TimeToContact(p, own_path, other, contact) < until;
      };
      // One standing on its right about to set off as it does may take its first step any way:
      // this walker keeps that step's length further off.
      const auto meets_setting_off = [&] {
        const double first_step = n.heading_on[0].velocity.norm() * self.step_time_s;
        const Leg standing{};
        return first_step > 0.0 &&
               TimeToContact(p, own_path, std::span(&standing, 1), contact + first_step) < until;
      };
      const auto meets_walking_on = [&](const Vec2& other_velocity) {
        const Leg other_path{other_velocity, n.stands_in_s};
        return meets(std::span(&other_path, 1));
      };
      // Nor may it run into the other should that one stop as soon as it can; and setting off,
      // it waits for any that may turn its way.
      // Two standing, each waiting for the other to go first, would wait for ever: of those
      // standing, it waits only for the one with less of its way to go (an order both agree on).
      const bool goes_first =
          walking || n.to_go_m < self.to_go_m ||
          (n.to_go_m == self.to_go_m && (p.x() < 0.0 || (p.x() == 0.0 && p.y() < 0.0)));
      const bool unsafe =
          distance2 <= contact * contact
              ? p.dot(closing) > 0.0
              : meets_walking_on(n.velocity) || meets(n.stopping) ||
                    (waits_to_set_off && goes_first && meets(n.heading_on)) ||
                    (waits_to_set_off && !walking && on_right && goes_first &&
                     meets_setting_off()) ||
                    (gives_way && fraction < 1.0 && meets_walking_on(fraction * n.velocity));
      *safe = !unsafe;
    }
    return base + energy;
  };

  struct Candidate {
    Vec2 heading;
    double fraction = 1.0;
    double least_tau = kInfinity;
    double cost = kInfinity;
  };
  // The preferred walk itself, at full speed: when it meets no one and is safe, no one is in
  // play and it is taken as it is.
  {
    double least_tau = kInfinity;
    bool safe = true;
    const bool room = FreeDistanceAhead(position, preferred, self.radius + contact_margin,
                                        neighbours) >= config.time_gap_s * self.speed;
    if (room && score(preferred, 1.0, &least_tau, &safe, kInfinity) == 0.0 && safe) return choice;
  }
  // Otherwise it is the first candidate (no turn, at the fastest pace open to this step).
  Candidate cheapest{preferred};
  Candidate cheapest_safe{preferred};
  for (const double turn_deg : kTurnsDeg) {
    const double turn = DegToRad(turn_deg);
    if (std::abs(turn) > max_turn_rad + 1e-9) continue;
    // No turn is the preferred heading itself, exactly (not through its yaw).
    const Vec2 direction = turn_deg == 0.0 ? preferred : YawToDirection(yaw + turn);
    if (turn_deg != 0.0 && !is_clear(direction)) continue;
    // Following: no faster than the room ahead that way allows; with too little, no step.
    const double room =
        FreeDistanceAhead(position, direction, self.radius + contact_margin, neighbours) /
        (config.time_gap_s * self.speed);
    const double top = std::min(self.fastest_fraction, room);
    const bool room_to_step = top >= config.slowest_following_fraction;
    double last_fraction = -1.0;
    for (const double step : kSpeedSteps) {
      const double slowest = std::min(config.min_speed_fraction, self.fastest_fraction);
      Candidate c{direction, std::max(std::min(step > 0.0 ? std::max(step, slowest) : slowest, top),
                                      config.slowest_following_fraction)};
      if (c.fraction == last_fraction) continue;  // Capped to the same pace as the last.
      last_fraction = c.fraction;
      bool safe = room_to_step;
      // Once a safe candidate is in hand, one that costs more cannot be chosen (the cheapest
      // unsafe one matters only when none is safe).
      const double give_up_above =
          std::isfinite(cheapest_safe.cost) ? cheapest_safe.cost - 1e-12 : kInfinity;
      c.cost = score(direction, c.fraction, &c.least_tau, &safe, give_up_above);
      safe = safe && room_to_step;
      if (c.cost < cheapest.cost - 1e-12) cheapest = c;
      if (safe && c.cost < cheapest_safe.cost - 1e-12) cheapest_safe = c;
    }
  }
  const bool any_safe = std::isfinite(cheapest_safe.cost);
  const Candidate& chosen = any_safe ? cheapest_safe : cheapest;
  choice.heading = chosen.heading;
  choice.speed_fraction = chosen.fraction;
  choice.least_tau_s = chosen.least_tau;
  choice.adjusted = chosen.fraction != 1.0 || chosen.heading != preferred;
  choice.stop = !any_safe;
  return choice;
}

}  // namespace tauwalk::steering
