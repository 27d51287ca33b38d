#include "tauwalk/navigation/route_follower.h"

#include <algorithm>

namespace tauwalk::navigation {
namespace {

// A route corner the walker is past, on the way to the next, counts as passed within this. [m]
constexpr double kCornerPassedWithinM = 2.0;

}  // namespace

PlannedRoute RouteFollower::Plan(const Vec2& start, std::span<const Vec2> waypoints,
                                 const Vec2& goal, const NavMesh* navmesh) {
  navmesh_ = navmesh;
  PlannedRoute planned;
  // Leg by leg through the waypoints; a leg that cannot be completed ends the route where the
  // planner got closest, and the actor goes there.
  std::vector<Vec2> corners = {start};
  std::vector<bool> scene_waypoint = {false};
  std::vector<Vec2> stops(waypoints.begin(), waypoints.end());
  stops.push_back(goal);
  for (const Vec2& stop : stops) {
    if (navmesh_ == nullptr) {
      corners.push_back(stop);
      scene_waypoint.push_back(true);
      continue;
    }
    const Result<Route> route = navmesh_->FindRoute(corners.back(), stop);
    if (!route.ok()) {
      planned.unreachable = true;
      planned.unreachable_reason = route.errors().front().message;
      break;
    }
    for (std::size_t i = 1; i < route.value().corners.size(); ++i) {
      corners.push_back(route.value().corners[i]);
      scene_waypoint.push_back(i + 1 == route.value().corners.size() && route.value().reaches_goal);
    }
    if (!route.value().reaches_goal) {
      planned.unreachable = true;
      planned.unreachable_reason = route.value().reason;
      break;
    }
  }
  unreachable_ = planned.unreachable;
  planned.corners = corners;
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
  return planned;
}

Vec2 RouteFollower::Target(const Vec2& position) const {
  // Pursuit of a point kRouteLookAheadM along the route from where the walker is, so that it keeps
  // to the route's lines (which keep clear of the planned obstacles) and rounds its corners.
  if (on_last_leg()) return destination_;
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

Vec2 RouteFollower::WayOn(const Vec2& from) const {
  WayOnCache& c = way_on_cache_;
  if (!(c.valid && c.from == from && c.waypoint == next_waypoint_ &&
        c.route_version == route_version_)) {
    c = {true, from, next_waypoint_, route_version_, Target(from) - from};
  }
  return c.way_on;
}

Vec2 RouteFollower::FurthestVisible(const Vec2& position, double within_m,
                                    FunctionRef<bool(const Vec2&)> visible) const {
  // The corners headed for, in order: waypoints_[next_waypoint_..] up to the first scene
  // waypoint, else the destination after them.
  std::size_t last = next_waypoint_;
  while (last < waypoints_.size() && !is_scene_waypoint_[last]) ++last;
  const bool to_destination = last >= waypoints_.size();
  const std::size_t count = (to_destination ? waypoints_.size() : last + 1) - next_waypoint_ +
                            (to_destination ? 1 : 0);
  for (std::size_t i = count; i-- > 0;) {
    const std::size_t index = next_waypoint_ + i;
    const Vec2& corner = index < waypoints_.size() ? waypoints_[index] : destination_;
    if ((corner - position).norm() > within_m) continue;
    if (visible(corner)) return corner;
  }
  return Target(position);
}

void RouteFollower::PassCorners(const Vec2& position, double waypoint_radius_m) {
  PassCornersSeeing(position, waypoint_radius_m, nullptr);
}

void RouteFollower::PassCorners(const Vec2& position, double waypoint_radius_m,
                                FunctionRef<bool(const Vec2&)> sees) {
  PassCornersSeeing(position, waypoint_radius_m, &sees);
}

void RouteFollower::PassCornersSeeing(const Vec2& position, double waypoint_radius_m,
                                      const FunctionRef<bool(const Vec2&)>* sees) {
  const auto passed = [&](std::size_t i) {
    const Vec2& corner = waypoints_[i];
    const Vec2 from_corner = position - corner;
    const Vec2 next = i + 1 < waypoints_.size() ? waypoints_[i + 1] : destination_;
    if (from_corner.norm() <= waypoint_radius_m &&
        (is_scene_waypoint_[i] || sees == nullptr || (*sees)(next))) {
      return true;
    }
    if (is_scene_waypoint_[i] || from_corner.norm() > kCornerPassedWithinM) return false;
    return from_corner.dot(next - corner) > 0.0;
  };
  const std::size_t before = next_waypoint_;
  while (!on_last_leg() && passed(next_waypoint_)) ++next_waypoint_;
  if (next_waypoint_ != before) MeasureTail();
}

void RouteFollower::MeasureTail() {
  tail_m_ = 0.0;
  for (std::size_t i = next_waypoint_; i < waypoints_.size(); ++i) {
    const Vec2& next = i + 1 < waypoints_.size() ? waypoints_[i + 1] : destination_;
    tail_m_ += (next - waypoints_[i]).norm();
  }
}

void RouteFollower::Follow(std::vector<Vec2>& corners, const std::vector<bool>& scene_waypoint) {
  route_.swap(corners);
  const std::size_t end = route_.size() > 1 ? route_.size() - 1 : 1;
  waypoints_.assign(route_.begin() + 1, route_.begin() + static_cast<std::ptrdiff_t>(end));
  is_scene_waypoint_.assign(scene_waypoint.begin() + 1,
                            scene_waypoint.begin() + static_cast<std::ptrdiff_t>(end));
  next_waypoint_ = 0;
  MeasureTail();
  ++route_version_;
}

void RouteFollower::ReplanFrom(const Vec2& from) {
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

}  // namespace tauwalk::navigation
