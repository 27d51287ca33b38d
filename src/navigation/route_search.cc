// NavMesh::FindRoute: snap the start onto the mesh, work out where the goal stands (on the mesh,
// inside a planned obstacle, off the mesh), search the polygon graph with A* (Detour's findPath)
// and pull the polygon corridor taut (findStraightPath) into the corners of the route.
#include <DetourNavMeshQuery.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "navigation/navmesh_state.h"
#include "tauwalk/core/number_text.h"

namespace tauwalk::navigation {
namespace {

// Polygons a corridor may hold. A route across a 500 m map crosses a few hundred at 0.1 m cells.
constexpr int kMaxPathPolys = 8192;
// Detour works in floats: a point it gives back within this of the one we gave it is that point,
// relative to the coordinates' size (float has 24 bits, about 6e-8).
constexpr double kFloatSlack = 1e-6;

bool SamePoint(const Vec2& a, const Vec2& b) {
  return (a - b).norm() <= kFloatSlack * (1.0 + std::max(a.cwiseAbs().maxCoeff(), 1.0));
}

Error NotFinite(const char* which, const Vec2& p) {
  return Error{ErrorCode::kInvalidValue, "", which,
               "expected a finite point, got " + FormatPoint(p)};
}

bool InsideBounds(const Bounds& b, const Vec2& p) {
  return p.x() >= b.lo.x() && p.x() <= b.hi.x() && p.y() >= b.lo.y() && p.y() <= b.hi.y();
}

// Why a point has no walkable ground within the snap distance, for a message.
std::string WhyOffMesh(const NavMeshState& m, const Vec2& p) {
  if (const PlannedObstacle* o = m.ObstacleAt(p)) {
    return "inside obstacle '" + o->obstacle.name + "'";
  }
  if (!InsideBounds(m.bounds, p)) return "outside the mesh bounds";
  return "no walkable point within " + FormatMetres(m.config.snap_distance) +
         ": a space too narrow for the agent";
}

Result<MeshPoint> SnapStart(const NavMeshState& m, const dtNavMeshQuery& q, const Vec2& from) {
  MeshPoint start = NearestOnMesh(m, q, from, m.config.snap_distance);
  if (!start.found() || m.ObstacleAt(from) != nullptr) {
    return Error{ErrorCode::kInvalidValue, "", "from",
                 "the start " + FormatPoint(from) + " is off the navigation mesh (" +
                     WhyOffMesh(m, from) + ")"};
  }
  if (SamePoint(start.point, from)) start.point = from;
  return start;
}

// The goal as the search will aim at it.
struct GoalTarget {
  Vec2 aim = Vec2::Zero();         // the goal moved into the bounds: what Detour is given
  MeshPoint target;                // the walkable point to head for (none: the mesh is empty)
  RouteEnd end = RouteEnd::kGoal;  // kGoal when the goal is on the mesh
  std::string reason;              // why not, when end != kGoal
};

// The walkable point nearest to `p` (a point of the bounds), searching ever wider, out to the
// whole mesh.
MeshPoint NearestAnywhere(const NavMeshState& m, const dtNavMeshQuery& q, const Vec2& p) {
  const double reach = (m.bounds.hi - m.bounds.lo).norm();
  for (double radius = std::max(m.config.snap_distance, 4.0 * m.grid.cell);; radius *= 4.0) {
    const MeshPoint found = NearestOnMesh(m, q, p, std::min(radius, reach));
    if (found.found() || radius >= reach) return found;
  }
}

GoalTarget ResolveGoal(const NavMeshState& m, const dtNavMeshQuery& q, const Vec2& to) {
  GoalTarget goal;
  goal.aim = to.cwiseMax(m.bounds.lo).cwiseMin(m.bounds.hi);
  if (const PlannedObstacle* o = m.ObstacleAt(to)) {
    goal.end = RouteEnd::kGoalInObstacle;
    goal.reason = "goal is off the mesh (inside obstacle '" + o->obstacle.name + "')";
  } else {
    goal.target = NearestOnMesh(m, q, to, m.config.snap_distance);
    if (goal.target.found()) {
      if (SamePoint(goal.target.point, to)) goal.target.point = to;
      return goal;
    }
    goal.end = RouteEnd::kGoalOffMesh;
    goal.reason = "goal is off the mesh (" + WhyOffMesh(m, to) + ")";
  }
  goal.target = NearestAnywhere(m, q, goal.aim);
  return goal;
}

// The polygon corridor from the start toward the target (in the searcher's `polys`), and where
// along it the route ends.
struct Corridor {
  Vec2 end = Vec2::Zero();  // [m] [world]
  bool reached = false;     // the corridor ends in the target's polygon
  bool exhausted = false;   // the search ran out of nodes or corridor length
};

// `aim`: the goal, inside the bounds.
Result<Corridor> SearchCorridor(const NavMeshState& m, Searcher& s, const MeshPoint& start,
                                const MeshPoint& target, const Vec2& aim) {
  const dtNavMeshQuery& q = *s.query;
  Corridor c;
  s.polys.resize(kMaxPathPolys);
  const std::array<float, 3> from3 = ToDetour(start.point);
  const std::array<float, 3> target3 = ToDetour(target.point);
  int count = 0;
  const dtStatus status = q.findPath(start.poly, target.poly, from3.data(), target3.data(),
                                     &m.filter, s.polys.data(), &count, kMaxPathPolys);
  if (dtStatusFailed(status) || count <= 0) {
    return Error{ErrorCode::kUnsupported, "", "",
                 "Detour's findPath failed from " + FormatPoint(start.point) + " to " +
                     FormatPoint(target.point)};
  }
  s.polys.resize(std::size_t(count));
  c.reached = s.polys.back() == target.poly;
  c.exhausted =
      dtStatusDetail(status, DT_OUT_OF_NODES) || dtStatusDetail(status, DT_BUFFER_TOO_SMALL);
  if (c.reached) {
    c.end = target.point;
    return c;
  }
  // The search stopped in the polygon it found nearest to the goal: end at its point nearest
  // to the goal itself.
  const std::array<float, 3> aim3 = ToDetour(aim);
  float closest[3] = {0.0f, 0.0f, 0.0f};
  if (dtStatusFailed(q.closestPointOnPoly(s.polys.back(), aim3.data(), closest, nullptr))) {
    return Error{ErrorCode::kUnsupported, "", "", "Detour's closestPointOnPoly failed"};
  }
  c.end = FromDetour(closest);
  return c;
}

// The corridor pulled taut into `corners`: its start, the corners it turns at and its end.
Status StringPull(Searcher& s, const Vec2& start, const Corridor& c, std::vector<Vec2>& corners) {
  const int max_points = int(s.polys.size()) + 2;
  s.points.resize(std::size_t(max_points) * 3);
  int count = 0;
  const std::array<float, 3> from3 = ToDetour(start);
  const std::array<float, 3> end3 = ToDetour(c.end);
  const dtStatus status =
      s.query->findStraightPath(from3.data(), end3.data(), s.polys.data(), int(s.polys.size()),
                                s.points.data(), nullptr, nullptr, &count, max_points);
  if (dtStatusFailed(status) || count <= 0) {
    return Error{ErrorCode::kUnsupported, "", "", "Detour's findStraightPath failed"};
  }
  corners.clear();
  for (int k = 0; k < count; ++k) corners.push_back(FromDetour(&s.points[std::size_t(k) * 3]));
  // Detour's first and last points are ours rounded to float: give back the exact ones.
  if (SamePoint(corners.front(), start)) corners.front() = start;
  if (SamePoint(corners.back(), c.end)) corners.back() = c.end;
  corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
  return {};
}

double PathLength(const std::vector<Vec2>& corners) {
  double length = 0.0;
  for (std::size_t k = 1; k < corners.size(); ++k) length += (corners[k] - corners[k - 1]).norm();
  return length;
}

// How the route ends, once the search is done.
void DescribeEnd(const GoalTarget& goal, const Corridor& c, Route& route) {
  route.end = goal.end;
  route.reason = goal.reason;
  if (goal.end == RouteEnd::kGoal && !c.reached) {
    route.end = c.exhausted ? RouteEnd::kSearchExhausted : RouteEnd::kGoalEnclosed;
    route.reason = c.exhausted ? "the search ran out of room before reaching the goal"
                               : "goal is enclosed: no walkable way leads to it from the start";
  }
  route.reaches_goal = route.end == RouteEnd::kGoal;
  if (!route.reaches_goal) {
    route.reason += "; the route ends at the closest point reached, " +
                    FormatMetres(route.goal_gap_m) + " from the goal";
  }
}

}  // namespace

Status SearchRoute(const NavMeshState& m, Searcher& s, const Vec2& from, const Vec2& to,
                   Route& route) {
  if (!IsFinite(from)) return NotFinite("from", from);
  if (!IsFinite(to)) return NotFinite("to", to);
  const dtNavMeshQuery& q = *s.query;
  Result<MeshPoint> start = SnapStart(m, q, from);
  if (!start.ok()) return start.errors();

  const GoalTarget goal = ResolveGoal(m, q, to);
  // The start is on the mesh, so a search over the whole of it finds a target.
  if (!goal.target.found()) {
    return Error{ErrorCode::kUnsupported, "", "to", "no walkable point found toward the goal"};
  }
  Result<Corridor> corridor = SearchCorridor(m, s, start.value(), goal.target, goal.aim);
  if (!corridor.ok()) return corridor.errors();
  if (Status pulled = StringPull(s, start->point, corridor.value(), route.corners); !pulled.ok()) {
    return pulled;
  }
  route.length_m = PathLength(route.corners);
  route.goal_gap_m = (route.corners.back() - to).norm();
  DescribeEnd(goal, corridor.value(), route);
  return {};
}

}  // namespace tauwalk::navigation
