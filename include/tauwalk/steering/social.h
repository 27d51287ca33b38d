// Other walkers: avoidance by time-to-collision, chosen once per footstep. Each candidate heading
// and speed for the coming step is scored by how far it leaves the preferred walk and by the
// interaction energy with every neighbour, E(tau) = k / tau^2 * exp(-tau / tau0) (the power law
// that Karamouzas, Skinner & Guy 2014 measured in human crowds, tau0 ~ 3 s), where tau is the time
// until the two bodies would touch at their present velocities. The lowest score wins, so the
// avoidance shows in the feet: a turned step, a shorter one, or both.
#pragma once

#include <array>
#include <limits>
#include <span>

#include "tauwalk/core/function_ref.h"
#include "tauwalk/core/vec.h"

namespace tauwalk::steering {

struct SocialConfig {
  double tau0_s = 3.0;     // Interaction horizon of the power law. [s] (0, 20]
  double energy_k = 3.0;   // Scale of the interaction energy. [>= 0]
  double max_tau_s = 8.0;  // Neighbours further off in time than this are ignored. [s] (0, 60]
  double neighbour_range_m = 10.0;  // Neighbours further than this are ignored. [m] (0, 100]
  // Personal space added to each body's radius when predicting contact. [m] [>= 0]
  double personal_space_m = 0.20;
  // Cost of turning away from the preferred heading, per (1 - cos angle). [>= 0]
  double turn_weight = 2.0;
  // Cost of walking slower than preferred, per (1 - speed fraction)^2. [>= 0]
  double slow_weight = 1.5;
  // Slowest step considered, as a fraction of the preferred speed. [fraction] (0, 1]
  double min_speed_fraction = 0.35;
  // A step is safe when the bodies (shoulder discs, the sum of their radii grown by
  // contact_margin_m) would not touch, at the velocities chosen and seen, before the walker could
  // stand still: the step itself, the closing step that would stop it after that, and reaction_s
  // more. The cheapest safe step is taken; when no step is safe the walker stops (feet together)
  // and waits until one is.
  double reaction_s = 0.2;         // [s] [0, 5]
  double contact_margin_m = 0.10;  // [m] [0, 1]
  // Following: a step's speed is at most the free distance ahead along its heading (to where the
  // body would touch the nearest one in front, as they stand now) over this time gap, as in the
  // collision-free speed model of Tordeux, Chraibi & Seyfried 2016 (who fit T ~ 1 s); with a
  // body's depth it gives about the 1.3 s headway within a lane of Hoogendoorn & Daamen 2005.
  // [s] (0, 5]
  double time_gap_s = 0.5;
  // What people accept near others shrinks with the density around them: from crowd_density_low
  // to crowd_density_high the personal space, the contact margin and the reaction time shrink
  // linearly to nothing (lanes ~45 cm apart in a bottleneck, closer than a body is wide:
  // Hoogendoorn & Daamen 2005). [1/m^2] [0, 10], low < high
  double crowd_density_low = 0.5;
  double crowd_density_high = 2.5;
  // Slowest step a walker takes to follow the one ahead in a crowd, as a fraction of its preferred
  // speed; with less room ahead than that it stops. [fraction] (0, 1]
  double slowest_following_fraction = 0.1;
  // From this crowding on, a walker is packed in: in a stream (SocialWalker::stream) it steps as
  // people packed in a crowd do (ChooseCrowdStep). [fraction] [0, 1]
  double dense_crowding = 0.5;
};

// A stretch of a predicted walk: the velocity held until `until_s` from now. [m/s] [s]
struct Leg {
  Vec2 velocity = Vec2::Zero();
  double until_s = std::numeric_limits<double>::infinity();
};

// What a walker shows the others: where its body is and how it moves. [m] [m/s] [world]
struct Neighbour {
  Vec2 position = Vec2::Zero();
  // Over the rest of the step it has begun (the step is committed). [m/s]
  Vec2 velocity = Vec2::Zero();
  double radius = 0.0;  // Half the shoulder width. [m]
  Vec2 facing{1.0, 0.0};  // The way it faces. [unit]
  // How far its route goes on to its goal: in a queue, the one with less to go goes first. [m]
  double to_go_m = std::numeric_limits<double>::infinity();
  // When, from now, it will stand still at its goal; infinity while it is not heading there. [s]
  double stands_in_s = std::numeric_limits<double>::infinity();
  // When, from now, it will have reached its goal and left the scene, as arrived walkers do;
  // infinity while it is not heading there (or heads for the nearest it can reach). [s]
  double leaves_in_s = std::numeric_limits<double>::infinity();
  bool present = true;  // False before it starts and after it has arrived: not in the way.
  // Its way should it stop as soon as it can: the rest of its step, then the closing step that
  // brings its feet together; standing after. (A walker already stopping, or standing, has only
  // the first, or none.)
  std::array<Leg, 2> stopping{};
  // Its way should it head, once this step is done, straight where it is going, as fast as it
  // may then. (A walker standing has none.)
  std::array<Leg, 2> heading_on{};
};

// Time until discs at `p` (relative position of the other) approaching with relative velocity `v`
// (own minus other's) come within `radius` (sum of both radii): the smaller root of
// |p - v tau| = radius. 0 when already within it; infinity when they never meet. [s]
double TimeToCollision(const Vec2& p, const Vec2& v, double radius);

// Time until two walkers, each predicted as legs one after the other (`until_s` rising, the last
// held for ever or, ending, standing after it), first come within `radius` of each other; `p` is
// the other's position relative to this walker. Infinity when they never do. [s]
double TimeToContact(const Vec2& p, std::span<const Leg> own, std::span<const Leg> other,
                     double radius);

// The same for two walkers that each stand still from a time on (they reach their goals): the
// walker moves at `own` until `own_stop_s`, the other at `other` until `other_stop_s`; infinity
// for one that walks on. [s]
double TimeToCollisionStopping(const Vec2& p, const Vec2& own, double own_stop_s, const Vec2& other,
                               double other_stop_s, double radius);

// Others within this of a walker count toward the density it feels around it. [m]
inline constexpr double kDensityRadiusM = 1.0;

// People per square metre within kDensityRadiusM of `position` (the present neighbours there, and
// the walker itself). [1/m^2]
double LocalDensity(const Vec2& position, std::span<const Neighbour> neighbours);

// How crowded it is for a walker at `density`: 0 at and below crowd_density_low, 1 at and above
// crowd_density_high, linear between. [fraction]
double CrowdingAt(double density, const SocialConfig& config);
// Those going the same way as one facing `facing` (within kSameWayCosine of it) make a stream;
// people per square metre of it within kDensityRadiusM of `position`, the walker included. (Those
// crossing or coming the other way are met one by one, as in the open.) [1/m^2]
inline constexpr double kSameWayCosine = 0.5;
double StreamDensity(const Vec2& position, const Vec2& facing,
                     std::span<const Neighbour> neighbours);

// How crowded it is for a walker at `position` facing `facing` among `neighbours`: CrowdingAt its
// StreamDensity.
double Crowding(const Vec2& position, const Vec2& facing, std::span<const Neighbour> neighbours,
                const SocialConfig& config);

// How far a walker at `position` can walk along the unit `direction` before a disc of `radius`
// round it would touch one of the (present) neighbours, each a disc of its own radius where it
// stands now; infinity when none is in the way. [m]
double FreeDistanceAhead(const Vec2& position, const Vec2& direction, double radius,
                         std::span<const Neighbour> neighbours);

// The interaction energy of the power law for a time-to-collision. [>= 0]
double InteractionEnergy(double tau_s, const SocialConfig& config);

struct SocialChoice {
  Vec2 heading{1.0, 0.0};       // Unit direction for the coming step.
  double speed_fraction = 1.0;  // Of the preferred speed. [fraction]
  bool adjusted = false;        // Whether any neighbour changed the preferred walk.
  double least_tau_s = 0.0;     // Smallest time-to-collision of the choice. [s]
  bool stop = false;            // No step is safe (SocialConfig::reaction_s): wait.
};

// The walker choosing its step.
struct SocialWalker {
  Vec2 position = Vec2::Zero();  // [m] [world]
  Vec2 preferred{1.0, 0.0};      // Unit heading it would take alone.
  // Unit heading it faces now: the others on its right it gives way to.
  Vec2 facing{1.0, 0.0};
  double speed = 1.35;   // Preferred speed. [m/s] [> 0]
  double radius = 0.23;  // Half the shoulder width. [m] [> 0]
  // Normal step time: a step at a fraction f of the speed is shorter at the walk ratio and takes
  // step_time_s / sqrt(f) (body.h). [s] [> 0]
  double step_time_s = 0.53;
  // How far the pelvis still travels in the closing step that brings it to a stand. [m] [>= 0]
  double stop_distance_m = 0.35;
  // The fastest pace this step may take, as a fraction of `speed`: people gather speed over a
  // few steps, and a neighbour that does is one the others can foresee. [fraction] (0, 1]
  double fastest_fraction = 1.0;
  // It is setting off from standing: it waits for those walking by, whichever way they turn next
  // toward where they are going. (They, seeing it stand, cannot foresee it.)
  bool setting_off = false;
  // How crowded it is around it, by everyone (CrowdingAt its LocalDensity): packed in, it does
  // not look for a way out but waits, and presses in. [fraction] [0, 1]
  double crowding = 0.0;
  // How crowded it is by those going its way (Crowding): packed in a stream (from
  // SocialConfig::dense_crowding on) it steps as ChooseCrowdStep does, and what it accepts near
  // others shrinks with it; others crossing or coming the other way it meets as in the open.
  // [fraction] [0, 1]
  double stream = 0.0;
  double to_go_m = 0.0;  // As Neighbour::to_go_m. [m]
  // Packed in and kept waiting, people press in: the bodies' reach is taken as this fraction of
  // their half widths. [fraction] (0, 1]
  double press = 1.0;
  // How far ahead it will stand still anyway: its goal, on the last leg. [m] [> 0]
  double stands_after_m = std::numeric_limits<double>::infinity();
  // How far ahead it will have reached its goal and left the scene (none for a goal it cannot
  // reach). [m] [> 0]
  double leaves_after_m = std::numeric_limits<double>::infinity();
};

// The step of a walker packed in among others: for each heading (as ChooseSocialStep turns them),
// the fastest pace whose step, and the closing step that could follow, fit in the room ahead
// (to the others where they stand and where their committed steps take them; not to where one
// coming up behind would stop) and keep SocialConfig::time_gap_s to the one ahead in its lane (the
// collision-free speed model of Tordeux, Chraibi & Seyfried 2016; lanes half a body apart,
// Hoogendoorn & Daamen 2005); the heading and pace of least cost (turning, slowing) win. `stop` when no
// heading leaves room for the slowest pace.
SocialChoice ChooseCrowdStep(const SocialWalker& self, std::span<const Neighbour> neighbours,
                             double max_turn_rad, const SocialConfig& config,
                             FunctionRef<bool(const Vec2&)> is_clear);

// Picks the step's heading and speed. Candidates turn from `self.preferred` by up to
// `max_turn_rad` and slow down to min_speed_fraction. `is_clear(direction)` tells whether a
// direction keeps clear of the static obstacles; directions that are not are never chosen (the
// preferred one is kept when nothing else is clear). Among the safe candidates the cheapest wins;
// when none is safe, `stop` is set and the heading is the cheapest candidate's. With no neighbour
// within range the preferred walk is returned unchanged.
SocialChoice ChooseSocialStep(const SocialWalker& self, std::span<const Neighbour> neighbours,
                              double max_turn_rad, const SocialConfig& config,
                              FunctionRef<bool(const Vec2&)> is_clear);

}  // namespace tauwalk::steering
