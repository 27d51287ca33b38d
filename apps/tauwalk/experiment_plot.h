// The plots of `tauwalk experiments`: measured points over the published data, one standalone SVG
// of side-by-side panels in report.html's chart style (tauwalk/report/chart.h).
#pragma once

#include <string>
#include <vector>

namespace tauwalk::cli {

struct PlotPoint {
  double x = 0.0, y = 0.0;
  std::string label;  // The point's tooltip.
};

struct PlotSeries {
  std::string name;
  int colour = 0;      // Index of chart::LineColour.
  bool line = false;   // Joined by a line (a curve or a sweep), else points only.
  bool points = true;  // Dots at the points.
  bool hollow = false;  // Open dots (reference data), else filled.
  std::vector<PlotPoint> data;
};

struct PlotPanel {
  std::string title, x_title, y_title;
  std::vector<PlotSeries> series;
};

// The plot as SVG bytes: `heading` in bold, `caption` a line each, then the panels, each with axes
// from 0 to a round value above its largest point. Same input, same bytes.
std::string ExperimentPlotSvg(const std::string& heading, const std::vector<std::string>& caption,
                              const std::vector<PlotPanel>& panels);

}  // namespace tauwalk::cli
