#include "tauwalk/world/world.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

#include "tauwalk/core/assert.h"

namespace tauwalk::world {
namespace {

// Small obstacles (posts, cans, boxes) land in one to four cells, and a query disc of a few metres,
// what an actor looks at ahead, touches a handful.
constexpr double kCellSize = 4.0;  // [m]
// Bounds the grid's memory for scenes spread over many kilometres; cells grow instead.
constexpr double kMaxCells = 1e6;
// Bounding boxes are grown by this (relative to the coordinates' size) so that a footprint point
// computed elsewhere, with a different rounding of the same rotation, still falls inside its box.
constexpr double kBoundsSlack = 1e-9;

// The grid column (or row) holding `coordinate`, clamped to the grid. Clamped while still a double:
// converting an out-of-range double to int is undefined.
int CellIndex(double coordinate, double origin, double cell, int count) {
  const double f = std::floor((coordinate - origin) / cell);
  return int(std::clamp(f, 0.0, double(count - 1)));
}

}  // namespace

World::World(const scene::SceneDesc& scene) {
  const std::size_t n = scene.obstacles.size();
  TAUWALK_ASSERT(n < ObstacleId::kInvalidIndex);
  obstacles_.reserve(n);
  bounds_.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Obstacle& o =
        obstacles_.emplace_back(MakeObstacle(scene.obstacles[i], ObstacleId(std::uint32_t(i))));
    Vec2 half = Vec2::Constant(o.radius);
    if (o.shape == scene::Shape::kBox) {
      const double c = std::abs(std::cos(o.yaw)), s = std::abs(std::sin(o.yaw));
      half = {o.half_extents.x() * c + o.half_extents.y() * s,
              o.half_extents.x() * s + o.half_extents.y() * c};
    }
    const Vec2 slack =
        Vec2::Constant(kBoundsSlack * (1.0 + o.center.cwiseAbs().maxCoeff() + half.maxCoeff()));
    bounds_.push_back({o.center - half - slack, o.center + half + slack});
    const double extent = (bounds_.back().hi - bounds_.back().lo).norm();
    largest_extent_ = std::max(largest_extent_, extent);
    if (!o.planned) largest_unplanned_extent_ = std::max(largest_unplanned_extent_, extent);
  }

  by_name_.reserve(n);
  for (const Obstacle& o : obstacles_) by_name_.push_back(o.id);
  std::sort(by_name_.begin(), by_name_.end(), [this](ObstacleId a, ObstacleId b) {
    const std::string& na = obstacles_[a.index()].name;
    const std::string& nb = obstacles_[b.index()].name;
    return na != nb ? na < nb : a < b;
  });

  if (n == 0) return;

  Vec2 lo = bounds_[0].lo, hi = bounds_[0].hi;
  for (const Bounds& b : bounds_) {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
  const Vec2 extent = hi - lo;
  // Cells per axis for a cell size, in doubles so a huge world cannot overflow an int.
  const auto columns = [&](double cell, double length) {
    return std::max(1.0, std::ceil(length / cell));
  };
  double cell = kCellSize;
  if (columns(cell, extent.x()) * columns(cell, extent.y()) > kMaxCells) {
    cell = std::max({cell, std::sqrt(extent.x() * extent.y() / kMaxCells), extent.x() / kMaxCells,
                     extent.y() / kMaxCells});
    // ceil() can still push the count just past the cap; a few small steps settle it.
    while (columns(cell, extent.x()) * columns(cell, extent.y()) > kMaxCells) cell *= 1.01;
  }
  cell_size_ = cell;
  grid_origin_ = lo;
  grid_w_ = int(columns(cell, extent.x()));
  grid_h_ = int(columns(cell, extent.y()));

  FillCells(false, cells_, cell_items_);
  FillCells(true, unplanned_cells_, unplanned_items_);
}

void World::FillCells(bool unplanned_only, std::vector<Cell>& cells,
                      std::vector<ObstacleId>& items) const {
  const std::size_t n = obstacles_.size();
  // Compressed rows: count the items per cell, turn counts into offsets, then fill in id order,
  // which leaves every cell's items sorted by id.
  const auto cell_range = [this](const Bounds& b, int& x0, int& x1, int& z0, int& z1) {
    x0 = CellIndex(b.lo.x(), grid_origin_.x(), cell_size_, grid_w_);
    x1 = CellIndex(b.hi.x(), grid_origin_.x(), cell_size_, grid_w_);
    z0 = CellIndex(b.lo.y(), grid_origin_.y(), cell_size_, grid_h_);
    z1 = CellIndex(b.hi.y(), grid_origin_.y(), cell_size_, grid_h_);
  };
  cells.assign(std::size_t(grid_w_) * std::size_t(grid_h_), Cell{});
  std::size_t total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (unplanned_only && obstacles_[i].planned) continue;
    int x0, x1, z0, z1;
    cell_range(bounds_[i], x0, x1, z0, z1);
    for (int z = z0; z <= z1; ++z) {
      for (int x = x0; x <= x1; ++x) ++cells[std::size_t(z) * grid_w_ + x].count;
    }
    total += std::size_t(x1 - x0 + 1) * std::size_t(z1 - z0 + 1);
  }
  TAUWALK_ASSERT(total <= std::numeric_limits<std::uint32_t>::max());
  std::uint32_t offset = 0;
  for (Cell& c : cells) {
    c.first = offset;
    offset += c.count;
    c.count = 0;
  }
  items.resize(total);
  for (std::size_t i = 0; i < n; ++i) {
    if (unplanned_only && obstacles_[i].planned) continue;
    int x0, x1, z0, z1;
    cell_range(bounds_[i], x0, x1, z0, z1);
    for (int z = z0; z <= z1; ++z) {
      for (int x = x0; x <= x1; ++x) {
        Cell& c = cells[std::size_t(z) * grid_w_ + x];
        items[c.first + c.count++] = obstacles_[i].id;
      }
    }
  }
}

const Obstacle& World::obstacle(ObstacleId id) const {
  TAUWALK_ASSERT(id.valid() && id.index() < obstacles_.size());
  return obstacles_[id.index()];
}

ObstacleId World::Find(std::string_view name) const {
  const auto it = std::lower_bound(
      by_name_.begin(), by_name_.end(), name,
      [this](ObstacleId id, std::string_view key) { return obstacles_[id.index()].name < key; });
  if (it == by_name_.end() || obstacles_[it->index()].name != name) return ObstacleId();
  return *it;
}

void World::QueryDisc(const Vec2& center, double radius, std::vector<ObstacleId>& out,
                      ObstacleSet set) const {
  TAUWALK_ASSERT(IsFinite(center));
  TAUWALK_ASSERT(radius >= 0.0);
  out.clear();
  const std::vector<Cell>& cells = set == ObstacleSet::kAll ? cells_ : unplanned_cells_;
  const std::vector<ObstacleId>& cell_items =
      set == ObstacleSet::kAll ? cell_items_ : unplanned_items_;
  if (cell_items.empty()) return;
  const Vec2 q_lo = center - Vec2::Constant(radius);
  const Vec2 q_hi = center + Vec2::Constant(radius);
  const int x0 = CellIndex(q_lo.x(), grid_origin_.x(), cell_size_, grid_w_);
  const int x1 = CellIndex(q_hi.x(), grid_origin_.x(), cell_size_, grid_w_);
  const int z0 = CellIndex(q_lo.y(), grid_origin_.y(), cell_size_, grid_h_);
  const int z1 = CellIndex(q_hi.y(), grid_origin_.y(), cell_size_, grid_h_);
  for (int z = z0; z <= z1; ++z) {
    for (int x = x0; x <= x1; ++x) {
      const Cell& c = cells[std::size_t(z) * grid_w_ + x];
      for (std::uint32_t k = c.first; k < c.first + c.count; ++k) {
        const ObstacleId id = cell_items[k];
        const Bounds& b = bounds_[id.index()];
        if (b.lo.x() <= q_hi.x() && b.hi.x() >= q_lo.x() && b.lo.y() <= q_hi.y() &&
            b.hi.y() >= q_lo.y()) {
          out.push_back(id);
        }
      }
    }
  }
  // An obstacle spanning several cells is met once per cell. Sorting the caller's buffer in place
  // dedupes it without any shared scratch state, so concurrent queries cannot interfere.
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

}  // namespace tauwalk::world
