#include "sim/crowd_grid.h"

#include <algorithm>
#include <cmath>

namespace tauwalk::sim {
namespace {

constexpr double kMostCells = 1.0e6;

}  // namespace

void CrowdGrid::Build(std::span<const steering::Neighbour> crowd, double cell_m) {
  Vec2 lo(0.0, 0.0);
  Vec2 hi(0.0, 0.0);
  for (std::size_t i = 0; i < crowd.size(); ++i) {
    const Vec2& p = crowd[i].position;
    lo = i == 0 ? p : Vec2(lo.cwiseMin(p));
    hi = i == 0 ? p : Vec2(hi.cwiseMax(p));
  }
  if (covers_) {
    lo = crowd.empty() ? cover_lo_ : Vec2(lo.cwiseMin(cover_lo_));
    hi = crowd.empty() ? cover_hi_ : Vec2(hi.cwiseMax(cover_hi_));
  }
  cell_ = cell_m;
  const Vec2 extent = hi - lo;
  while ((std::floor(extent.x() / cell_) + 1.0) * (std::floor(extent.y() / cell_) + 1.0) >
         kMostCells) {
    cell_ *= 2.0;
  }
  origin_ = lo;
  columns_ = static_cast<int>(std::floor(extent.x() / cell_)) + 1;
  rows_ = static_cast<int>(std::floor(extent.y() / cell_)) + 1;
  const std::size_t cells = static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_);

  // A counting sort by cell, stable, so that each cell lists its actors in ascending order.
  cell_start_.assign(cells + 1, 0);
  cell_of_.resize(crowd.size());
  for (std::size_t i = 0; i < crowd.size(); ++i) {
    const Vec2 d = (crowd[i].position - origin_) / cell_;
    const int cx = std::clamp(static_cast<int>(d.x()), 0, columns_ - 1);
    const int cz = std::clamp(static_cast<int>(d.y()), 0, rows_ - 1);
    cell_of_[i] = static_cast<std::uint32_t>(cz * columns_ + cx);
    ++cell_start_[cell_of_[i] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  items_.resize(crowd.size());
  item_positions_.resize(crowd.size());
  // cell_of_ is walked in index order; the running fill of each cell starts at its start.
  std::vector<std::uint32_t>& fill = cell_fill_;
  fill.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < crowd.size(); ++i) {
    const std::uint32_t at = fill[cell_of_[i]]++;
    items_[at] = static_cast<std::uint32_t>(i);
    item_positions_[at] = crowd[i].position;
  }
}

void CrowdGrid::Within(const Vec2& center, double range_m, std::vector<std::uint32_t>& out) const {
  out.clear();
  if (columns_ == 0) return;
  const double range2 = range_m * range_m;
  const auto column = [&](double x) {
    return std::clamp(static_cast<int>(std::floor((x - origin_.x()) / cell_)), 0, columns_ - 1);
  };
  const auto row = [&](double z) {
    return std::clamp(static_cast<int>(std::floor((z - origin_.y()) / cell_)), 0, rows_ - 1);
  };
  const int x0 = column(center.x() - range_m);
  const int x1 = column(center.x() + range_m);
  const int z0 = row(center.y() - range_m);
  const int z1 = row(center.y() + range_m);
  for (int z = z0; z <= z1; ++z) {
    const std::size_t first = static_cast<std::size_t>(z) * static_cast<std::size_t>(columns_);
    const std::uint32_t begin = cell_start_[first + static_cast<std::size_t>(x0)];
    const std::uint32_t end = cell_start_[first + static_cast<std::size_t>(x1) + 1];
    for (std::uint32_t k = begin; k < end; ++k) {
      if ((item_positions_[k] - center).squaredNorm() <= range2) out.push_back(items_[k]);
    }
  }
}

}  // namespace tauwalk::sim
