// Route planning on a navigation mesh (Recast/Detour behind a typed interface).
//
// The mesh is the flat ground around the world's *planned* obstacles (DESIGN.md: the plan knows
// the big things; small ones are met reactively by steering), shrunk by the agent's radius, so a
// route is a set of straight lines an agent's centre can walk. It is built once from a World and is
// immutable afterwards; every query is const, thread-safe and deterministic (the same mesh and
// points give the same route, bit for bit, whatever the thread count used to build it).
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "tauwalk/core/result.h"
#include "tauwalk/core/vec.h"
#include "tauwalk/navigation/route.h"
#include "tauwalk/world/world.h"


namespace tauwalk::navigation {

struct NavMeshState;  // Detour's mesh and queries, private to src/navigation.

// How Detour lays the tiles out (its dtNavMeshParams), as plain numbers.
struct DetourTiling {
  Vec3 origin;                   // The corner of tile (0, 0). [m] [world, y up]
  double tile_width_m = 0.0;     // Along x. [m] [> 0]
  double tile_height_m = 0.0;    // Along z (Detour's name). [m] [> 0]
  int max_tiles = 0;             // [> 0]
  int max_polys_per_tile = 0;    // [> 0]
};

// A mesh as Detour stores it: each tile's data as dtNavMesh::addTile takes it (the format of
// Detour's own saved meshes), in the order the tiles were added.
struct DetourTiles {
  DetourTiling tiling;
  std::vector<std::span<const std::byte>> tiles;  // Opaque bytes; valid while the NavMesh lives.
};

struct NavMeshConfig {
  // Radius of the walker's body: the mesh keeps this far from every planned obstacle, rounded up
  // to whole cells. [m] [0.01, 5] and at most 64 cells
  double agent_radius = 0.3;
  // Side of a rasterization cell. Footprint edges are resolved to half a cell, and routes keep
  // at least agent_radius - cell_size from planned obstacles; build time and memory grow as
  // 1 / cell_size^2. A whole fraction of agent_radius (/ 2, / 3) makes the erosion exact.
  // [m] [0.01, 1]
  double cell_size = 0.15;
  // Side of a square mesh tile. Tiles are built independently (and in parallel, see
  // build_threads); a tile that lies wholly inside obstacles is skipped. Recast's cost per cell
  // grows with the tile's area, so small tiles build faster, down to where their borders (the
  // erosion radius plus 3 cells on each side) dominate: 16 m suits 0.1-0.15 m cells.
  // [m] [1, 1000] and 16 to 4096 cells
  double tile_size = 16.0;
  // Free ground added around the bounds of all obstacles (planned or not) and points of interest,
  // so that a walker can go round the outermost obstacles. (The walkable mesh stops agent_radius
  // short of the bounds, like any other edge.) [m] [0, 1000]
  double margin = 2.0;
  // A start or goal up to this far off the walkable mesh (beside a wall, inside the radius band
  // the mesh keeps clear) is taken to the nearest walkable point and counts as on the mesh. [m]
  // [0, 100]
  double snap_distance = 0.5;
  // Threads building tiles; 0: one per hardware thread. The mesh is the same for any count.
  // [0, 256]
  int build_threads = 1;
};

// Checks the ranges above; errors name the field ("agent_radius", ...).
Status ValidateConfig(const NavMeshConfig& config);

// An axis-aligned rectangle on the ground. [m] [world, (x, z)]
struct Bounds {
  Vec2 lo = Vec2::Zero();
  Vec2 hi = Vec2::Zero();
};

// Size figures of a built mesh, for reports and benchmarks.
struct NavMeshStats {
  int cells_x = 0;            // Rasterization grid over the bounds. [cells]
  int cells_z = 0;            // [cells]
  int tiles_x = 0;            // Tile grid over the bounds. [tiles]
  int tiles_z = 0;            // [tiles]
  int tiles_built = 0;        // Tiles holding walkable ground (the others lie inside obstacles).
  int polygons = 0;           // Convex polygons of the mesh, all tiles.
  int planned_obstacles = 0;  // Obstacles rasterized into the mesh.
};

class NavMesh {
 public:
  // Builds the mesh over the world's obstacles and `points_of_interest` (starts, goals,
  // waypoints: the bounds are grown to cover them). Only obstacles with `planned` set block it.
  // Errors: a config out of range, a non-finite point, nothing to cover (no obstacle and no
  // point), bounds too large for the cell size, or a failure inside Recast/Detour (memory).
  static Result<NavMesh> Build(const world::World& world, std::span<const Vec2> points_of_interest,
                               const NavMeshConfig& config = {});

  NavMesh(NavMesh&& other) noexcept;
  NavMesh& operator=(NavMesh&& other) noexcept;
  NavMesh(const NavMesh&) = delete;
  NavMesh& operator=(const NavMesh&) = delete;
  ~NavMesh();

  // A route from `from` to `to`: A* over the mesh polygons, then the polygon corridor pulled
  // taut (short, though not always the very shortest: A* costs polygons by their edge
  // midpoints). An unreachable goal still gives a route (to the closest point the search
  // reached, with reaches_goal false and a reason). Errors: a non-finite point, or a start
  // farther than snap_distance from the mesh or inside a planned obstacle (outside the bounds, in
  // a gap narrower than the agent).
  Result<Route> FindRoute(const Vec2& from, const Vec2& to) const;
  // The same into `route`, whose corners' room is reused: a caller that searches again and again
  // (an actor planning its way anew as it walks) allocates nothing once that room has grown (nor
  // does the search, whose buffers stay with the mesh). On an error `route` is unspecified.
  Status FindRoute(const Vec2& from, const Vec2& to, Route& route) const;

  // Whether an agent centred at `p` stands on the walkable mesh (false for non-finite points).
  bool IsOnMesh(const Vec2& p) const;
  // The walkable point nearest to `p`, when one lies within `max_distance` ([m] [>= 0]) of it.
  std::optional<Vec2> NearestPoint(const Vec2& p, double max_distance) const;

  // The area the mesh covers: obstacles and points of interest plus the margin, rounded out to
  // whole cells.
  const Bounds& bounds() const;
  const NavMeshConfig& config() const;
  const NavMeshStats& stats() const;

  // Every polygon of the mesh as its outline (counter-clockwise seen from above, y up), tile by
  // tile in a fixed order: for debug drawing and reports. [m] [world, (x, z)]
  std::vector<std::vector<Vec2>> Polygons() const;

  // The mesh as Detour's own tile data, for a program that loads the very mesh tauwalk routes on
  // into Detour itself (`tauwalk bench` runs DetourCrowd on it). Nothing else should need it:
  // routes come from FindRoute. The bytes stay valid while the NavMesh lives.
  DetourTiles detour_tiles() const;

 private:
  explicit NavMesh(std::unique_ptr<NavMeshState> state);
  std::unique_ptr<NavMeshState> state_;
};

}  // namespace tauwalk::navigation
