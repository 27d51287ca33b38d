// Where every actor is, hashed on a uniform grid once per simulation step, so that an actor
// gathering the others within a range reads a few cells instead of the whole crowd. Private to
// the sim module.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "tauwalk/core/vec.h"
#include "tauwalk/steering/social.h"

namespace tauwalk::sim {

class CrowdGrid {
 public:
  // Hashes `crowd` (positions as they were at the step's start) into cells of `cell_m` [> 0],
  // grown when the crowd is so spread out that there would be more than a million cells. Reuses
  // its buffers: no allocation once they have grown to the crowd's size.
  void Build(std::span<const steering::Neighbour> crowd, double cell_m);

  // Covers at least [lo, hi] from the next Build on, whatever the crowd's own extent: with the
  // ground the actors walk on known in advance, the cells never grow (and allocate) as the crowd
  // spreads out.
  void Cover(const Vec2& lo, const Vec2& hi) {
    cover_lo_ = lo;
    cover_hi_ = hi;
    covers_ = true;
  }

  // Appends to `out` (cleared first) the index of every actor within `range_m` of `center`
  // (squared distances compared, as (position - center).squaredNorm() <= range_m²), row of cells
  // by row, ascending within each cell; read from the grid's own compact copy of the positions
  // rather than from the actors. Allocates only to grow `out`.
  void Within(const Vec2& center, double range_m, std::vector<std::uint32_t>& out) const;

 private:
  bool covers_ = false;
  Vec2 cover_lo_ = Vec2::Zero();
  Vec2 cover_hi_ = Vec2::Zero();
  Vec2 origin_ = Vec2::Zero();
  double cell_ = 1.0;
  int columns_ = 0;
  int rows_ = 0;
  std::vector<std::uint32_t> cell_start_;  // Per cell, into items_; one more at the end.
  std::vector<std::uint32_t> items_;       // Actor indices, cell by cell, ascending in each.
  std::vector<Vec2> item_positions_;       // Their positions, in the same order.
  std::vector<std::uint32_t> cell_of_;     // Per actor, its cell.
  std::vector<std::uint32_t> cell_fill_;   // Build's running end of each cell.
};

}  // namespace tauwalk::sim
