#include "tauwalk/navigation/navmesh.h"

#include <DetourNavMesh.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <string>
#include <system_error>
#include <thread>
#include <utility>

#include "navigation/navmesh_state.h"
#include "navigation/tile_builder.h"
#include "tauwalk/core/assert.h"
#include "tauwalk/core/number_text.h"

namespace tauwalk::navigation {
namespace {

// Bound the per-tile bookkeeping (a list of footprints per tile) and keep cell indices well
// inside int, for absurdly large areas.
constexpr double kMaxTiles = double(1 << 20);
constexpr double kMaxCellsPerSide = double(1 << 24);
// Detour's 32-bit polygon references hold a tile index, a polygon index and a salt of at least
// 10 bits: tile bits + polygon bits <= 22.
constexpr int kMaxTileAndPolyBits = 22;

// ---- Bounds and grid -------------------------------------------------------------------------

Status CheckPoints(std::span<const Vec2> points) {
  std::vector<Error> errors;
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (!IsFinite(points[k])) {
      errors.push_back(Error{ErrorCode::kInvalidValue, "",
                             "points_of_interest/" + std::to_string(k),
                             "expected a finite point, got " + FormatPoint(points[k])});
    }
  }
  return errors;
}

// The rectangle holding every obstacle footprint and point; nothing when there is neither.
std::optional<Bounds> CoveredArea(const world::World& world, std::span<const Vec2> points) {
  Vec2 lo = Vec2::Constant(HUGE_VAL), hi = Vec2::Constant(-HUGE_VAL);
  for (const world::Obstacle& o : world.obstacles()) {
    const Footprint f = MakeFootprint(o);
    lo = lo.cwiseMin(f.lo);
    hi = hi.cwiseMax(f.hi);
  }
  for (const Vec2& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  if (lo.x() > hi.x()) return std::nullopt;
  return Bounds{lo, hi};
}

int WalkableRadiusCells(const NavMeshConfig& c) {
  return int(std::ceil(c.agent_radius / c.cell_size));
}

// The cell and tile grid over `area` grown by the margin. Recast needs a border of the erosion
// radius plus a few cells so that tiles agree along their shared edges.
Result<CellGrid> MakeGrid(const Bounds& area, const NavMeshConfig& c) {
  const Vec2 lo = area.lo - Vec2::Constant(c.margin);
  const Vec2 size = area.hi - area.lo + Vec2::Constant(2.0 * c.margin);
  const double tile_cells = std::round(c.tile_size / c.cell_size);
  const double cells_x = std::max(1.0, std::ceil(size.x() / c.cell_size));
  const double cells_z = std::max(1.0, std::ceil(size.y() / c.cell_size));
  const double tiles = std::ceil(cells_x / tile_cells) * std::ceil(cells_z / tile_cells);
  if (!(tiles <= kMaxTiles) || !(std::max(cells_x, cells_z) <= kMaxCellsPerSide)) {
    return Error{ErrorCode::kInvalidValue, "", "",
                 "the area to cover, " + FormatMetres(size.x()) + " x " + FormatMetres(size.y()) +
                     ", needs " + FormatNumber(tiles) + " tiles of " + FormatMetres(c.tile_size) +
                     " (limit " + FormatNumber(kMaxTiles) + ", and " +
                     FormatNumber(kMaxCellsPerSide) +
                     " cells a side): use a larger tile_size or cell_size, or keep obstacles and "
                     "points closer together"};
  }
  CellGrid g;
  g.origin = lo;
  g.cell = c.cell_size;
  g.cells_x = int(cells_x);
  g.cells_z = int(cells_z);
  g.tile_cells = int(tile_cells);
  g.tiles_x = int(std::ceil(cells_x / tile_cells));
  g.tiles_z = int(std::ceil(cells_z / tile_cells));
  g.border = WalkableRadiusCells(c) + 3;
  return g;
}

// ---- Footprints into tiles -------------------------------------------------------------------

std::vector<PlannedObstacle> CollectPlanned(const world::World& world) {
  std::vector<PlannedObstacle> planned;
  for (const world::Obstacle& o : world.obstacles()) {
    if (o.planned) planned.push_back({o, MakeFootprint(o)});
  }
  return planned;
}

int FloorDiv(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

// Per tile (row-major, z then x), the footprints touching its cells with the border, in id order.
std::vector<std::vector<std::uint32_t>> BinFootprints(const CellGrid& g,
                                                      std::span<const Footprint> footprints) {
  std::vector<std::vector<std::uint32_t>> bins(std::size_t(g.tiles_x) * std::size_t(g.tiles_z));
  for (std::size_t k = 0; k < footprints.size(); ++k) {
    const Footprint& f = footprints[k];
    int i_lo = 0, i_hi = -1, j_lo = 0, j_hi = -1;
    CentersWithin(f.lo.x(), f.hi.x(), g.origin.x(), g.cell, -g.border, g.cells_x + g.border, i_lo,
                  i_hi);
    CentersWithin(f.lo.y(), f.hi.y(), g.origin.y(), g.cell, -g.border, g.cells_z + g.border, j_lo,
                  j_hi);
    if (i_lo > i_hi || j_lo > j_hi) continue;
    // Tile t holds cells [t * T - B, (t + 1) * T + B).
    const int tx0 = std::max(0, FloorDiv(i_lo - g.border, g.tile_cells));
    const int tx1 = std::min(g.tiles_x - 1, FloorDiv(i_hi + g.border, g.tile_cells));
    const int tz0 = std::max(0, FloorDiv(j_lo - g.border, g.tile_cells));
    const int tz1 = std::min(g.tiles_z - 1, FloorDiv(j_hi + g.border, g.tile_cells));
    for (int tz = tz0; tz <= tz1; ++tz) {
      for (int tx = tx0; tx <= tx1; ++tx) {
        bins[std::size_t(tz) * std::size_t(g.tiles_x) + std::size_t(tx)].push_back(
            std::uint32_t(k));
      }
    }
  }
  return bins;
}

// ---- Tiles -----------------------------------------------------------------------------------

struct TileOutcome {
  TileData tile;
  std::vector<Error> errors;
};

void BuildOneTile(const TileSettings& s, std::span<const Footprint> footprints,
                  const std::vector<std::uint32_t>& ids, int index, BuildContext& context,
                  TileOutcome& out) {
  Result<TileData> r =
      BuildTile(s, index % s.grid.tiles_x, index / s.grid.tiles_x, footprints, ids, context);
  if (r.ok()) {
    out.tile = std::move(r).value();
  } else {
    out.errors = r.errors();
  }
}

int ThreadCount(const NavMeshConfig& c, std::size_t tiles) {
  std::size_t n = c.build_threads > 0 ? std::size_t(c.build_threads)
                                      : std::max(1u, std::thread::hardware_concurrency());
  return int(std::min(n, std::max<std::size_t>(tiles, 1)));
}

// Every tile, on `threads` threads. Each tile depends only on its own inputs and is stored in its
// own slot, so the result does not depend on the thread count or on scheduling.
std::vector<TileOutcome> BuildTiles(const TileSettings& s, std::span<const Footprint> footprints,
                                    const std::vector<std::vector<std::uint32_t>>& bins,
                                    int threads) {
  std::vector<TileOutcome> outcomes(bins.size());
  std::atomic<std::size_t> next{0};
  auto work = [&]() {
    BuildContext context;
    for (std::size_t k = next++; k < bins.size(); k = next++) {
      BuildOneTile(s, footprints, bins[k], int(k), context, outcomes[k]);
    }
  };
  if (threads <= 1) {
    work();
    return outcomes;
  }
  std::vector<std::thread> pool;
  pool.reserve(std::size_t(threads));
  for (int t = 0; t < threads; ++t) {
    try {
      pool.emplace_back(work);
    } catch (const std::system_error&) {
      break;  // the system refuses more threads: the ones running (or this one) do the rest
    }
  }
  if (pool.empty()) work();
  for (std::thread& t : pool) t.join();
  return outcomes;
}

int BitsFor(int count) {
  int bits = 0;
  while ((1 << bits) < count) ++bits;
  return bits;
}

// The Detour mesh holding every built tile, added in tile order (so polygon references are the
// same on every run).
Result<RecastPtr<dtNavMesh>> AssembleMesh(const CellGrid& g, std::vector<TileOutcome>& outcomes,
                                          NavMeshStats& stats) {
  int built = 0, max_polys = 0;
  for (const TileOutcome& o : outcomes) {
    if (!o.tile.data) continue;
    ++built;
    max_polys = std::max(max_polys, o.tile.polygons);
    stats.polygons += o.tile.polygons;
  }
  stats.tiles_built = built;
  if (BitsFor(std::max(built, 1)) + BitsFor(std::max(max_polys, 1)) > kMaxTileAndPolyBits) {
    return Error{ErrorCode::kUnsupported, "", "",
                 "the mesh has " + std::to_string(built) + " tiles of up to " +
                     std::to_string(max_polys) +
                     " polygons, more than Detour's 32-bit polygon references can number: use a "
                     "larger cell_size or a smaller area"};
  }
  RecastPtr<dtNavMesh> mesh(dtAllocNavMesh());
  dtNavMeshParams params{};
  params.orig[0] = float(g.origin.x());
  params.orig[1] = 0.0f;
  params.orig[2] = float(g.origin.y());
  params.tileWidth = params.tileHeight = float(g.tile_cells * g.cell);
  params.maxTiles = std::max(built, 1);
  params.maxPolys = std::max(max_polys, 1);
  if (!mesh || dtStatusFailed(mesh->init(&params))) {
    return Error{ErrorCode::kUnsupported, "", "", "dtNavMesh::init failed (out of memory?)"};
  }
  for (std::size_t k = 0; k < outcomes.size(); ++k) {
    TileData& tile = outcomes[k].tile;
    if (!tile.data) continue;
    if (dtStatusFailed(mesh->addTile(tile.data.get(), tile.size, DT_TILE_FREE_DATA, 0, nullptr))) {
      return Error{ErrorCode::kUnsupported, "", "",
                   "dtNavMesh::addTile failed on tile " + std::to_string(k)};
    }
    static_cast<void>(tile.data.release());  // the mesh owns it now
  }
  return mesh;
}

Status FirstTileErrors(const std::vector<TileOutcome>& outcomes) {
  for (const TileOutcome& o : outcomes) {
    if (!o.errors.empty()) return o.errors;
  }
  return {};
}

}  // namespace

// ---- State ------------------------------------------------------------------------------------

QueryLease::~QueryLease() {
  if (searcher_.query) pool_->Release(std::move(searcher_));
}

Result<QueryLease> QueryPool::Acquire() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!free_.empty()) {
      Searcher searcher = std::move(free_.back());
      free_.pop_back();
      return QueryLease(*this, std::move(searcher));
    }
  }
  Searcher searcher;
  searcher.query.reset(dtAllocNavMeshQuery());
  if (!searcher.query || dtStatusFailed(searcher.query->init(mesh_, kMaxSearchNodes))) {
    return Error{ErrorCode::kUnsupported, "", "", "dtNavMeshQuery::init failed (out of memory?)"};
  }
  return QueryLease(*this, std::move(searcher));
}

void QueryPool::Release(Searcher searcher) {
  const std::lock_guard<std::mutex> lock(mutex_);
  free_.push_back(std::move(searcher));
}

const PlannedObstacle* NavMeshState::ObstacleAt(const Vec2& p) const {
  for (const PlannedObstacle& o : planned) {
    const Footprint& f = o.footprint;
    if (p.x() < f.lo.x() || p.x() > f.hi.x() || p.y() < f.lo.y() || p.y() > f.hi.y()) continue;
    if (world::Contains(o.obstacle, p)) return &o;
  }
  return nullptr;
}

double DistanceToBounds(const Bounds& b, const Vec2& p) {
  return (p - p.cwiseMax(b.lo).cwiseMin(b.hi)).norm();
}

MeshPoint NearestOnMesh(const NavMeshState& m, const dtNavMeshQuery& query, const Vec2& p,
                        double radius) {
  // Detour turns positions into tile indices through float and int: keep far points away from it.
  if (DistanceToBounds(m.bounds, p) > radius) return {};
  const std::array<float, 3> center = ToDetour(p);
  // The mesh lies at y = 0; any vertical extent finds it.
  const float half_extents[3] = {float(radius), 1.0f, float(radius)};
  dtPolyRef ref = 0;
  float nearest[3] = {0.0f, 0.0f, 0.0f};
  if (dtStatusFailed(
          query.findNearestPoly(center.data(), half_extents, &m.filter, &ref, nearest)) ||
      ref == 0) {
    return {};
  }
  const Vec2 point = FromDetour(nearest);
  // The search box is a square; keep the disc. Float rounding of the points is tolerated.
  if ((point - p).norm() > radius + 1e-4 * (1.0 + p.cwiseAbs().maxCoeff())) return {};
  return {ref, point};
}

// ---- NavMesh ---------------------------------------------------------------------------------

NavMesh::NavMesh(std::unique_ptr<NavMeshState> state) : state_(std::move(state)) {}
NavMesh::NavMesh(NavMesh&& other) noexcept = default;
NavMesh& NavMesh::operator=(NavMesh&& other) noexcept = default;
NavMesh::~NavMesh() = default;

Result<NavMesh> NavMesh::Build(const world::World& world, std::span<const Vec2> points_of_interest,
                               const NavMeshConfig& config) {
  if (Status s = ValidateConfig(config); !s.ok()) return s.errors();
  if (Status s = CheckPoints(points_of_interest); !s.ok()) return s.errors();
  const std::optional<Bounds> area = CoveredArea(world, points_of_interest);
  if (!area) {
    return Error{ErrorCode::kInvalidValue, "", "points_of_interest",
                 "nothing to build a mesh over: the world has no obstacle and no point was given"};
  }
  Result<CellGrid> grid = MakeGrid(*area, config);
  if (!grid.ok()) return grid.errors();

  auto state = std::make_unique<NavMeshState>();
  state->config = config;
  state->grid = grid.value();
  const CellGrid& g = state->grid;
  state->bounds = {g.origin, g.origin + Vec2(g.cells_x * g.cell, g.cells_z * g.cell)};
  state->planned = CollectPlanned(world);

  std::vector<Footprint> footprints;
  footprints.reserve(state->planned.size());
  for (const PlannedObstacle& o : state->planned) footprints.push_back(o.footprint);
  const TileSettings settings{g, WalkableRadiusCells(config), config.agent_radius};
  const std::vector<std::vector<std::uint32_t>> bins = BinFootprints(g, footprints);
  std::vector<TileOutcome> tiles =
      BuildTiles(settings, footprints, bins, ThreadCount(config, bins.size()));
  if (Status s = FirstTileErrors(tiles); !s.ok()) return s.errors();

  state->stats = {g.cells_x, g.cells_z, g.tiles_x, g.tiles_z, 0, 0, int(state->planned.size())};
  Result<RecastPtr<dtNavMesh>> mesh = AssembleMesh(g, tiles, state->stats);
  if (!mesh.ok()) return mesh.errors();
  state->mesh = std::move(mesh).value();
  state->queries.Bind(state->mesh.get());
  state->filter.setIncludeFlags(kWalkablePolyFlag);
  return NavMesh(std::move(state));
}

Result<Route> NavMesh::FindRoute(const Vec2& from, const Vec2& to) const {
  Route route;
  if (Status s = FindRoute(from, to, route); !s.ok()) return s.errors();
  return route;
}

Status NavMesh::FindRoute(const Vec2& from, const Vec2& to, Route& route) const {
  TAUWALK_ASSERT(state_);
  Result<QueryLease> lease = state_->queries.Acquire();
  if (!lease.ok()) return lease.errors();
  return SearchRoute(*state_, lease->searcher(), from, to, route);
}

bool NavMesh::IsOnMesh(const Vec2& p) const {
  TAUWALK_ASSERT(state_);
  if (!IsFinite(p) || DistanceToBounds(state_->bounds, p) > 0.0) return false;
  Result<QueryLease> lease = state_->queries.Acquire();
  if (!lease.ok()) return false;
  const std::array<float, 3> center = ToDetour(p);
  const float cell = float(state_->grid.cell);
  const float half_extents[3] = {cell, 1.0f, cell};
  dtPolyRef ref = 0;
  float nearest[3] = {0.0f, 0.0f, 0.0f};
  bool over = false;
  return dtStatusSucceed(lease->get().findNearestPoly(center.data(), half_extents, &state_->filter,
                                                      &ref, nearest, &over)) &&
         ref != 0 && over;
}

std::optional<Vec2> NavMesh::NearestPoint(const Vec2& p, double max_distance) const {
  TAUWALK_ASSERT(state_);
  if (!IsFinite(p) || !(max_distance >= 0.0) || !std::isfinite(max_distance)) return std::nullopt;
  Result<QueryLease> lease = state_->queries.Acquire();
  if (!lease.ok()) return std::nullopt;
  const MeshPoint m = NearestOnMesh(*state_, lease->get(), p, max_distance);
  if (!m.found()) return std::nullopt;
  return m.point;
}

const Bounds& NavMesh::bounds() const {
  TAUWALK_ASSERT(state_);
  return state_->bounds;
}

const NavMeshConfig& NavMesh::config() const {
  TAUWALK_ASSERT(state_);
  return state_->config;
}

DetourTiles NavMesh::detour_tiles() const {
  TAUWALK_ASSERT(state_);
  const dtNavMesh& mesh = *state_->mesh;
  const dtNavMeshParams& params = *mesh.getParams();
  DetourTiles out;
  out.tiling.origin = Vec3(params.orig[0], params.orig[1], params.orig[2]);
  out.tiling.tile_width_m = params.tileWidth;
  out.tiling.tile_height_m = params.tileHeight;
  out.tiling.max_tiles = params.maxTiles;
  out.tiling.max_polys_per_tile = params.maxPolys;
  // Tiles are handed out from the front of Detour's free list: index order is the order added.
  for (int i = 0; i < mesh.getMaxTiles(); ++i) {
    const dtMeshTile* tile = mesh.getTile(i);
    if (tile == nullptr || tile->header == nullptr || tile->data == nullptr) continue;
    out.tiles.emplace_back(reinterpret_cast<const std::byte*>(tile->data),
                           static_cast<std::size_t>(tile->dataSize));
  }
  return out;
}

const NavMeshStats& NavMesh::stats() const {
  TAUWALK_ASSERT(state_);
  return state_->stats;
}

std::vector<std::vector<Vec2>> NavMesh::Polygons() const {
  TAUWALK_ASSERT(state_);
  std::vector<std::vector<Vec2>> out;
  const dtNavMesh& mesh = *state_->mesh;
  for (int t = 0; t < mesh.getMaxTiles(); ++t) {
    const dtMeshTile* tile = mesh.getTile(t);
    if (tile == nullptr || tile->header == nullptr) continue;
    for (int k = 0; k < tile->header->polyCount; ++k) {
      const dtPoly& poly = tile->polys[k];
      if (poly.getType() != DT_POLYTYPE_GROUND) continue;
      std::vector<Vec2>& outline = out.emplace_back();
      for (int v = 0; v < poly.vertCount; ++v) {
        outline.push_back(FromDetour(&tile->verts[std::size_t(poly.verts[v]) * 3]));
      }
    }
  }
  return out;
}

}  // namespace tauwalk::navigation
