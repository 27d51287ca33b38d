#include "bench/support/growth_sweep.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

namespace tauwalk::bench {
namespace {

std::string GridName(int actors, int boxes, double side_m) {
  return fmt::format("grid-{}-{}{}", actors, boxes,
                     side_m == kDefaultSideM ? "" : fmt::format("-w{}", side_m));
}

// "1 box per 40 m²" for boxes per default square.
std::string BoxShare(int boxes) {
  if (boxes <= 0) return "no boxes";
  const double area = kDefaultSideM * kDefaultSideM / boxes;
  return fmt::format("1 box per {:.{}f} m²", area, area >= 10.0 ? 0 : 2);
}

}  // namespace

std::vector<std::string> DefaultBenchScenes() {
  return {"grid-1000-0",    "grid-1000-100",   "grid-10000-0",
          "grid-10000-100", "grid-10000-1000", "grid-10000-1000-500"};
}

Sweep MakeSweep(const SweepOptions& g, bool detour) {
  Sweep sweep;
  const double crowd_density = g.crowd / (kDefaultSideM * kDefaultSideM);
  const auto add_panel = [&](std::string title, std::string x_title, bool log_x,
                             const std::vector<std::string>& families) {
    GrowthPanel panel{std::move(title), std::move(x_title), log_x, {}};
    // Per system, a line per family: the first solid, the others dashed.
    for (const auto& [system, colour] :
         {std::pair{"tauwalk", kTauwalkColour}, std::pair{"DetourCrowd", kDetourColour}}) {
      if (colour == kDetourColour && !detour) continue;
      for (std::size_t f = 0; f < families.size(); ++f) {
        panel.series.push_back({system + families[f], colour, f > 0, {}});
      }
    }
    sweep.panels.push_back(std::move(panel));
    sweep.families.push_back(families.size());
  };

  // Actors at the reference crowd's density: the square grows with them (to whole metres).
  std::vector<std::string> families;
  for (const int boxes : g.actor_boxes) families.push_back(", " + BoxShare(boxes));
  add_panel(fmt::format("Actors, {:.3g} per m²", crowd_density), "actors (log)", true, families);
  for (std::size_t f = 0; f < g.actor_boxes.size(); ++f) {
    for (const int actors : g.actors) {
      const double side =
          std::clamp(std::round(kDefaultSideM * std::sqrt(actors / (1.0 * g.crowd))),
                     scene::kCrowdGridMinSide, scene::kCrowdGridMaxSide);
      const int boxes = static_cast<int>(
          std::lround(g.actor_boxes[f] * side * side / (kDefaultSideM * kDefaultSideM)));
      sweep.points.push_back({0, f, GridName(actors, boxes, side)});
    }
  }
  add_panel(
      fmt::format("Boxes, {} actors on {:g} m × {:g} m", g.crowd, kDefaultSideM, kDefaultSideM),
      "boxes (1 m × 1 m × 2 m)", false, {""});
  for (const int boxes : g.boxes)
    sweep.points.push_back({1, 0, GridName(g.crowd, boxes, kDefaultSideM)});
  add_panel(fmt::format("Density, {} actors, no boxes", g.crowd), "actors per m² (log)", true,
            {""});
  for (const double side : g.sides) sweep.points.push_back({2, 0, GridName(g.crowd, 0, side)});
  return sweep;
}

double PanelX(std::size_t panel, const scene::SceneDesc& s) {
  const double actors = static_cast<double>(s.actors.size());
  if (panel == 0) return actors;
  if (panel == 1) {
    return static_cast<double>(
        std::count_if(s.obstacles.begin(), s.obstacles.end(),
                      [](const auto& o) { return o.id.starts_with("box_"); }));
  }
  const std::optional<scene::CrowdGridSpec> spec = scene::ParseCrowdGridName(s.name);
  const double side = spec ? spec->size_m : kDefaultSideM;
  return actors / (side * side);
}


}  // namespace tauwalk::bench
