#include <cmath>
#include <string>
#include <vector>

#include "tauwalk/core/number_text.h"
#include "tauwalk/core/range_check.h"
#include "tauwalk/navigation/navmesh.h"

namespace tauwalk::navigation {
namespace {

// The erosion radius Recast accepts is below 255 cells; this keeps the border small as well.
constexpr double kMaxRadiusCells = 64.0;
constexpr double kMinTileCells = 16.0;
// Polygon vertices are 16-bit cell coordinates within a tile, and a tile's cells are allocated at
// once: 4096^2 cells is 16 M.
constexpr double kMaxTileCells = 4096.0;

// The limits that tie two fields together, once each is in range.
void CheckCellCounts(const NavMeshConfig& c, std::vector<Error>& errors) {
  const double radius_cells = std::ceil(c.agent_radius / c.cell_size);
  if (radius_cells > kMaxRadiusCells) {
    errors.push_back(Error{ErrorCode::kInvalidValue, "", "agent_radius",
                           "expected at most " + FormatNumber(kMaxRadiusCells) +
                               " cells of cell_size " + FormatNumber(c.cell_size) + " m, got " +
                               FormatNumber(c.agent_radius) + " m (" + FormatNumber(radius_cells) +
                               " cells)"});
  }
  const double tile_cells = std::round(c.tile_size / c.cell_size);
  if (tile_cells < kMinTileCells || tile_cells > kMaxTileCells) {
    errors.push_back(Error{ErrorCode::kInvalidValue, "", "tile_size",
                           "expected " + FormatNumber(kMinTileCells) + " to " +
                               FormatNumber(kMaxTileCells) + " cells of cell_size " +
                               FormatNumber(c.cell_size) + " m, got " + FormatNumber(c.tile_size) +
                               " m (" + FormatNumber(tile_cells) + " cells)"});
  }
}

}  // namespace

Status ValidateConfig(const NavMeshConfig& c) {
  const RangeCheck checks[] = {
      {"agent_radius", c.agent_radius, 0.01, 5.0, false, " m"},
      {"cell_size", c.cell_size, 0.01, 1.0, false, " m"},
      {"tile_size", c.tile_size, 1.0, 1000.0, false, " m"},
      {"margin", c.margin, 0.0, 1000.0, false, " m"},
      {"snap_distance", c.snap_distance, 0.0, 100.0, false, " m"},
      {"build_threads", double(c.build_threads), 0.0, 256.0, false, ""},
  };
  std::vector<Error> errors;
  CheckRanges(checks, RangeText::kShortest, errors);
  if (errors.empty()) CheckCellCounts(c, errors);
  return errors;
}

const char* ToString(RouteEnd end) {
  switch (end) {
    case RouteEnd::kGoal:
      return "goal";
    case RouteEnd::kGoalEnclosed:
      return "goal enclosed";
    case RouteEnd::kGoalInObstacle:
      return "goal in obstacle";
    case RouteEnd::kGoalOffMesh:
      return "goal off mesh";
    case RouteEnd::kSearchExhausted:
      return "search exhausted";
  }
  return "unknown";
}

}  // namespace tauwalk::navigation
