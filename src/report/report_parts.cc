#include "report/report_parts.h"

#include <algorithm>
#include <cmath>
#include <string_view>

namespace tauwalk::report::parts {

std::string ObstacleName(const world::World& world, ObstacleId id) {
  if (!id.valid() || id.index() >= world.obstacles().size()) return "?";
  return world.obstacle(id).name;
}

std::size_t DetailedActors(const record::RunRecord& run, const ReportOptions& options) {
  return std::min(run.actors.size(),
                  static_cast<std::size_t>(std::max(0, options.detailed_actors)));
}

// Every rule starts with the section's svg class: the map's own rules (.fl, .fr, ...) apply to the
// whole page, and these win over them by being more specific.
std::string DetailStyle() {
  constexpr std::string_view kSections[] = {"sideview", "timeline"};
  return ".detail{display:flex;flex-wrap:wrap;align-items:flex-start;gap:1em;margin:.6em 0}\n"
         ".detail table{font-size:13px}.caption{color:#444;max-width:1100px}\n" +
         chart::ChartStyle(kSections) +
         ".sideview .sv-ground{stroke:#222;stroke-width:1.5}\n"
         ".sideview .sv-obstacle{fill:#f39c12;stroke:#a35f00;stroke-width:1}\n"
         ".sideview .sv-other{fill:#bdbdbd;stroke:#6b6b6b;stroke-width:1}\n"
         ".sideview .sv-other-name{fill:#555;font-size:10px}\n"
         ".sideview .sv-cut{fill:none;stroke:#a35f00;stroke-width:1;stroke-dasharray:3 2}\n"
         ".sideview .lead-path{fill:none;stroke:#1f5fbf;stroke-width:2}\n"
         ".sideview .trail-path{fill:none;stroke:#c0392b;stroke-width:2;stroke-dasharray:6 3}\n"
         ".sideview .sv-foot.lead{stroke:#1f5fbf;stroke-width:4;stroke-linecap:round}\n"
         ".sideview .sv-foot.trail{stroke:#c0392b;stroke-width:4;stroke-linecap:round;opacity:.7}\n"
         ".sideview .sv-fall.lead{fill:#1f5fbf}.sideview .sv-fall.trail{fill:#c0392b}\n"
         ".sideview .sv-key.lead{stroke:#1f5fbf}.sideview .sv-key.trail{stroke:#c0392b}\n"
         ".sideview .sv-key{stroke-width:2}.sideview .sv-key.trail{stroke-dasharray:6 3}\n"
         ".timeline .tau{fill:none;stroke-width:2}\n"
         ".timeline .look-ahead{stroke:#888;stroke-width:1;stroke-dasharray:2 3}\n"
         ".timeline .footfall.fl{fill:#222;stroke:none}\n"
         ".timeline .footfall.fr{fill:#fff;stroke:#222;stroke-width:1}\n"
         ".timeline .decision-mark line{stroke:#222;stroke-width:1;stroke-dasharray:4 3}\n"
         ".timeline .decision-mark circle{stroke:#222;stroke-width:1}\n"
         ".timeline .decision-mark text{paint-order:stroke;stroke:#fff;stroke-width:3;"
         "stroke-linejoin:round}\n";
}

}  // namespace tauwalk::report::parts
