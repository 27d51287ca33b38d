// The navigation stage of the locomotion layer: one actor's route and how it follows it. The route
// runs from the start through the scene's waypoints to the goal, around the planned obstacles (on
// the navigation mesh; straight lines between the waypoints without one); the walker heads for a
// point a little ahead along it (pure pursuit), passes its corners in order, and plans the rest of
// it again from where it is when others have pushed it off.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "tauwalk/core/function_ref.h"
#include "tauwalk/core/vec.h"
#include "tauwalk/navigation/navmesh.h"
#include "tauwalk/navigation/route.h"

namespace tauwalk::navigation {

// What planning a route found, for the record.
struct PlannedRoute {
  // Its corners, from the start to the goal (or to the closest reachable point). [m] [world]
  std::vector<Vec2> corners;
  bool unreachable = false;        // A leg could not be completed; the route ends where it got.
  std::string unreachable_reason;  // Why, in words, when unreachable.
};

class RouteFollower {
 public:
  // Plans from `start` through `waypoints` to `goal` leg by leg on `navmesh` (null: straight lines
  // between them) and starts following it. Room is kept for the routes planned anew on the way,
  // so that ReplanFrom allocates nothing. `navmesh` must outlive the follower.
  PlannedRoute Plan(const Vec2& start, std::span<const Vec2> waypoints, const Vec2& goal,
                    const NavMesh* navmesh);

  // Where to head for from `position`: the point kRouteLookAheadM along the route from it, never
  // past a scene waypoint (which must be visited) or the destination; the destination itself on
  // the last leg. [m] [world]
  Vec2 Target(const Vec2& position) const;
  // The furthest of the route's corners still to come, up to the next scene waypoint or the
  // destination and within `within_m` of `position`, that `visible` says can be walked to
  // straight; Target(position) when none can. People packed in a crowd head straight for where
  // they see their way go on, spread across the gaps on it rather than all round one corner. [m]
  Vec2 FurthestVisible(const Vec2& position, double within_m,
                       FunctionRef<bool(const Vec2&)> visible) const;
  // Target(from) - from, kept from one call to the next while neither `from` nor the route
  // changes: the crowd asks every step, and the route's corners lie far off in memory. [m]
  Vec2 WayOn(const Vec2& from) const;

  // Moves on past the corners the walker at `position` has passed: a corner within
  // `waypoint_radius_m`, or a route corner (where the turn can be too sharp to come that close)
  // once it is past it on the way to the next and near it. Scene waypoints must be visited.
  void PassCorners(const Vec2& position, double waypoint_radius_m);
  // The same for a walker packed in a crowd, pushed near a route corner from any side (a door's
  // corner from in front of the wall beside it): a route corner within the radius is passed only
  // once the corner after it is in view, `sees` saying whether the walker can walk straight to a
  // point.
  void PassCorners(const Vec2& position, double waypoint_radius_m,
                   FunctionRef<bool(const Vec2&)> sees);

  // Plans the leg to the next scene waypoint (or the destination) again from `from`, once others
  // have pushed the walker off its route. The old route stands when no new one reaches.
  void ReplanFrom(const Vec2& from);

  // On the last leg: heading for the destination itself.
  bool on_last_leg() const { return next_waypoint_ >= waypoints_.size(); }
  // The corner headed for, or the destination on the last leg. [m] [world]
  const Vec2& next_corner() const {
    return on_last_leg() ? destination_ : waypoints_[next_waypoint_];
  }
  // How far the route goes on from `position`: to the corner headed for, then corner to corner to
  // the destination. [m]
  double LeftToGo(const Vec2& position) const { return (next_corner() - position).norm() + tail_m_; }
  // The goal, or the closest reachable point to it. [m] [world]
  const Vec2& destination() const { return destination_; }
  bool unreachable() const { return unreachable_; }
  // The route followed: its start, its corners, the destination. [m] [world]
  std::span<const Vec2> route() const { return route_; }

 private:
  // Follows `corners` (start first, destination last) from its first corner on; `corners` is
  // left holding the route followed before (its room, for the next).
  void Follow(std::vector<Vec2>& corners, const std::vector<bool>& scene_waypoint);

  const NavMesh* navmesh_ = nullptr;
  std::vector<Vec2> route_;              // The start, the corners, the destination.
  std::vector<Vec2> waypoints_;          // Route corners still to pass, in order.
  std::vector<bool> is_scene_waypoint_;  // Per entry of waypoints_: a scene waypoint, not a corner.
  Vec2 destination_ = Vec2::Zero();
  bool unreachable_ = false;
  std::size_t next_waypoint_ = 0;
  double tail_m_ = 0.0;  // From the corner headed for to the destination, along the route. [m]
  void MeasureTail();
  // PassCorners, with `sees` null for a walker in the open.
  void PassCornersSeeing(const Vec2& position, double waypoint_radius_m,
                         const FunctionRef<bool(const Vec2&)>* sees);
  std::uint32_t route_version_ = 0;  // Counts the routes followed (Follow).
  // What ReplanFrom works in, kept so that planning anew allocates nothing.
  struct ReplanRoom {
    Route found;
    std::vector<Vec2> corners;
    std::vector<bool> scene_waypoint;
  };
  ReplanRoom replan_;
  struct WayOnCache {
    bool valid = false;
    Vec2 from = Vec2::Zero();
    std::size_t waypoint = 0;
    std::uint32_t route_version = 0;
    Vec2 way_on = Vec2::Zero();
  };
  mutable WayOnCache way_on_cache_;  // Only this actor's own update and view touch it.
};

// How far along the route the walker heads for. [m]
inline constexpr double kRouteLookAheadM = 0.8;

}  // namespace tauwalk::navigation
