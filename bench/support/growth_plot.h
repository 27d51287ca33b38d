// `tauwalk bench --growth`'s plot: panels of time per actor-step against one quantity of the scene
// (actors, boxes, density), a line per system and scene family, drawn as one standalone SVG in
// report.html's chart style (tauwalk/report/chart.h).
#pragma once

#include <string>
#include <vector>

namespace tauwalk::bench {

struct GrowthPoint {
  double x = 0.0;     // The panel's quantity, as the scene has it (not as asked for).
  double ns = 0.0;    // Median time per actor-step. [ns]
  std::string scene;  // The scene's name, for the point's tooltip.
};

struct GrowthSeries {
  std::string name;  // "tauwalk, 0 boxes"
  int colour = 0;    // Index of chart::LineColour: one per system.
  bool dashed = false;
  std::vector<GrowthPoint> points;  // In the order drawn.
};

struct GrowthPanel {
  std::string title;    // "Actors (0.25 per m²)"
  std::string x_title;  // "actors"
  bool log_x = false;   // Used only when every x is positive.
  std::vector<GrowthSeries> series;
};

// The plot as SVG bytes: `heading` in bold, then `caption` (a line each), then the panels side by
// side, all with one time axis, in µs per actor-step from 0. Series with no points still get
// their legend entry; a panel with no points gets empty axes. Same input, same bytes.
std::string GrowthPlotSvg(const std::string& heading, const std::vector<std::string>& caption,
                          const std::vector<GrowthPanel>& panels);

}  // namespace tauwalk::bench
