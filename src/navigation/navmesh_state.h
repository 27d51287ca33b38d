// What a NavMesh holds behind its public interface: the Detour mesh, a pool of query objects
// (dtNavMeshQuery keeps per-search state, so each concurrent search borrows its own), and the
// planned footprints for telling a goal inside an obstacle from one merely off the mesh.
#pragma once

#include <cstddef>
#include <mutex>
#include <string>
#include <vector>

#include "navigation/cell_grid.h"
#include "navigation/footprint.h"
#include "navigation/recast_handles.h"
#include "tauwalk/core/result.h"
#include "tauwalk/navigation/navmesh.h"

namespace tauwalk::navigation {

// Search nodes per query: enough to flood a whole map of tens of thousands of polygons when a
// goal is unreachable (each node is about 32 bytes). Detour's node indices are 16-bit.
inline constexpr int kMaxSearchNodes = 65534;

class QueryPool;

// A query and the buffers a route search fills, kept together in the pool: once they have grown,
// a search allocates nothing.
struct Searcher {
  RecastPtr<dtNavMeshQuery> query;
  std::vector<dtPolyRef> polys;  // The polygon corridor.
  std::vector<float> points;     // Its string-pulled points, x y z each.
};

// A query borrowed from the pool; returned when it goes out of scope.
class QueryLease {
 public:
  QueryLease(QueryPool& pool, Searcher searcher) : pool_(&pool), searcher_(std::move(searcher)) {}
  QueryLease(QueryLease&&) = default;
  QueryLease& operator=(QueryLease&&) = delete;
  ~QueryLease();
  const dtNavMeshQuery& get() const { return *searcher_.query; }
  Searcher& searcher() { return searcher_; }

 private:
  QueryPool* pool_;
  Searcher searcher_;
};

class QueryPool {
 public:
  // Queries search `mesh`; set once, before the first Acquire.
  void Bind(const dtNavMesh* mesh) { mesh_ = mesh; }
  // A free query, or a new one; an error only when Detour cannot allocate one.
  Result<QueryLease> Acquire();
  void Release(Searcher searcher);

 private:
  const dtNavMesh* mesh_ = nullptr;
  std::mutex mutex_;
  std::vector<Searcher> free_;
};

// A planned obstacle, kept for naming the one a goal lies in.
struct PlannedObstacle {
  world::Obstacle obstacle;
  Footprint footprint;  // for its bounds
};

struct NavMeshState {
  NavMeshConfig config;
  Bounds bounds;
  CellGrid grid;
  NavMeshStats stats;
  std::vector<PlannedObstacle> planned;
  RecastPtr<dtNavMesh> mesh;
  QueryPool queries;
  dtQueryFilter filter;  // every walkable polygon, unit cost

  // The planned obstacle whose footprint holds `p`, or null (the lowest id when several do).
  const PlannedObstacle* ObstacleAt(const Vec2& p) const;
};

// A point on the mesh: the polygon and the point of it nearest to the point asked about.
struct MeshPoint {
  dtPolyRef poly = 0;
  Vec2 point = Vec2::Zero();  // [m] [world]
  bool found() const { return poly != 0; }
};

// Distance from `p` to the rectangle `b` (0 inside). [m]
double DistanceToBounds(const Bounds& b, const Vec2& p);

// The mesh point nearest to `p` within `radius` ([m] [>= 0]); not found when there is none.
MeshPoint NearestOnMesh(const NavMeshState& mesh, const dtNavMeshQuery& query, const Vec2& p,
                        double radius);

// The route search of NavMesh::FindRoute, with a borrowed query and its buffers, into `route`.
Status SearchRoute(const NavMeshState& mesh, Searcher& searcher, const Vec2& from, const Vec2& to,
                   Route& route);

}  // namespace tauwalk::navigation
