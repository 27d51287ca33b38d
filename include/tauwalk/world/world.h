// The runtime world: immutable obstacles built once from a SceneDesc, with a uniform-grid index for
// neighbourhood queries.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "tauwalk/scene/scene_desc.h"
#include "tauwalk/world/obstacle.h"

namespace tauwalk::world {

enum class ObstacleSet : std::uint8_t { kAll, kUnplanned };

class World {
 public:
  // `scene` must have passed scene::ValidateScene. Obstacle ids are indices in scene order.
  explicit World(const scene::SceneDesc& scene);

  std::span<const Obstacle> obstacles() const { return obstacles_; }
  // Asserts that `id` is valid and belongs to this world.
  const Obstacle& obstacle(ObstacleId id) const;
  // The obstacle with the scene id `name`, or an invalid id. (The lowest id if names repeat.)
  ObstacleId Find(std::string_view name) const;

  // Appends to `out` (caller-owned, cleared first) every obstacle whose footprint may lie within
  // `radius` of `center` (a superset: test the geometry after). Deterministic order: by id, each id
  // once. Allocates only to grow `out`; safe to call from many threads at once.
  // `center` finite, `radius` [m] [>= 0]. With ObstacleSet::kUnplanned, only the obstacles a route
  // planner does not know (Obstacle::planned false).
  void QueryDisc(const Vec2& center, double radius, std::vector<ObstacleId>& out,
                 ObstacleSet set = ObstacleSet::kAll) const;

  // The largest footprint of `set`: the longest diagonal of an obstacle's bounding box. [m]
  double LargestExtent(ObstacleSet set) const {
    return set == ObstacleSet::kAll ? largest_extent_ : largest_unplanned_extent_;
  }

 private:
  struct Cell {
    std::uint32_t first = 0;  // into cell_items_
    std::uint32_t count = 0;
  };
  // Axis-aligned bounding box of a footprint. [m] [world]
  struct Bounds {
    Vec2 lo = Vec2::Zero();
    Vec2 hi = Vec2::Zero();
  };
  // The grid's cells as compressed rows: every obstacle, or the unplanned ones alone (what a
  // walker following a planned route still has to perceive).
  void FillCells(bool unplanned_only, std::vector<Cell>& cells,
                 std::vector<ObstacleId>& items) const;

  std::vector<Obstacle> obstacles_;
  std::vector<Bounds> bounds_;       // per obstacle, by id
  std::vector<ObstacleId> by_name_;  // ids sorted by (name, id), for Find
  Vec2 grid_origin_ = Vec2::Zero();
  double cell_size_ = 4.0;
  int grid_w_ = 0;
  int grid_h_ = 0;
  std::vector<Cell> cells_;
  std::vector<ObstacleId> cell_items_;
  double largest_extent_ = 0.0;
  double largest_unplanned_extent_ = 0.0;
  std::vector<Cell> unplanned_cells_;  // The same grid, with the unplanned obstacles only.
  std::vector<ObstacleId> unplanned_items_;
};

}  // namespace tauwalk::world
