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

class World {
 public:
  // `scene` must have passed scene::ValidateScene.
  explicit World(const scene::SceneDesc& scene);

  std::span<const Obstacle> obstacles() const { return obstacles_; }
  const Obstacle& obstacle(ObstacleId id) const;
  // The obstacle with the scene id `name`, or an invalid id.
  ObstacleId Find(std::string_view name) const;

  // Appends to `out` (caller-owned, cleared first) every obstacle whose footprint may lie within
  // `radius` of `center` (a superset: test the geometry after). Deterministic order: by id.
  void QueryDisc(const Vec2& center, double radius, std::vector<ObstacleId>& out) const;

 private:
  struct Cell {
    std::uint32_t first = 0;  // into cell_items_
    std::uint32_t count = 0;
  };
  std::vector<Obstacle> obstacles_;
  Vec2 grid_origin_ = Vec2::Zero();
  double cell_size_ = 4.0;
  int grid_w_ = 0;
  int grid_h_ = 0;
  std::vector<Cell> cells_;
  std::vector<ObstacleId> cell_items_;
};

}  // namespace tauwalk::world
