#include "experiment_plot.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string_view>

#include "tauwalk/report/chart.h"

namespace tauwalk::cli {
namespace {

namespace chart = report::chart;

constexpr double kPlotWidthPx = 340.0, kPlotHeightPx = 240.0;
constexpr double kLeftPx = 60.0, kRightPx = 26.0, kMarginPx = 8.0, kBottomPx = 44.0;
constexpr chart::PanelSizes kSizes{.plot_width = kPlotWidthPx,
                                   .plot_height = kPlotHeightPx,
                                   .left = kLeftPx,
                                   .right = kRightPx,
                                   .bottom = kBottomPx,
                                   .margin = kMarginPx,
                                   .legend_gap = 6.0};
constexpr double kPointPx = 3.0;
constexpr double kTopShare = 1.08;  // Axes reach this far above the largest value.
constexpr std::string_view kStyleClass = "experiments";
constexpr const char* kStyle =
    ".experiments .grid{stroke:#e6e6e6;stroke-width:1}\n"
    ".experiments .series{fill:none;stroke-width:2}\n"
    ".experiments .point{stroke-width:1.5}\n";

// From 0 to a round value above the largest finite `pick` of the panel's points.
template <typename Pick>
std::pair<double, double> Axis(const PlotPanel& panel, Pick pick) {
  double top = 0.0;
  for (const PlotSeries& s : panel.series) {
    for (const PlotPoint& p : s.data) {
      if (std::isfinite(pick(p))) top = std::max(top, pick(p));
    }
  }
  top = top > 0.0 ? kTopShare * top : 1.0;
  const double step = chart::NiceStep(top, 5);
  return {std::ceil(top / step - 1e-9) * step, step};
}

void AppendPanel(std::string& out, const PlotPanel& panel, const chart::Chart& c, double title_y,
                 double legend_y, const chart::Legend& legend, double x_step, double y_step) {
  out += fmt::format("<text class=\"heading\" x=\"{}\" y=\"{}\">{}</text>\n", chart::Px(c.left),
                     chart::Px(title_y), chart::Escape(panel.title));
  for (std::size_t i = 0; i < panel.series.size(); ++i) {
    const PlotSeries& s = panel.series[i];
    const double x = c.left + legend.at[i].x, y = legend_y + chart::kLinePx * legend.at[i].row;
    const char* colour = chart::LineColour(static_cast<std::size_t>(s.colour));
    out += s.line ? fmt::format("<path class=\"series\" d=\"M{} {}h{}\" style=\"stroke:{}\"/>",
                                chart::Px(x), chart::Px(y - 4.0),
                                chart::Fixed(chart::Legend::kSwatchPx, 0), colour)
                  : fmt::format("<circle class=\"point\" cx=\"{}\" cy=\"{}\" r=\"{}\" "
                                "style=\"stroke:{};fill:{}\"/>",
                                chart::Px(x + 12.0), chart::Px(y - 4.0),
                                chart::Fixed(kPointPx, 0), colour, s.hollow ? "#fff" : colour);
    out += fmt::format("<text x=\"{}\" y=\"{}\">{}</text>\n",
                       chart::Px(x + chart::Legend::kSwatchPx + 6.0), chart::Px(y),
                       chart::Escape(s.name));
  }
  std::string grid;
  for (int i = 1; i * y_step <= c.y1 + 1e-9 * y_step; ++i) {
    grid += fmt::format("M{} {}H{}", chart::Px(c.left), chart::Px(c.Y(i * y_step)),
                        chart::Px(c.right()));
  }
  if (!grid.empty()) out += fmt::format("<path class=\"grid\" d=\"{}\"/>\n", grid);
  chart::AppendXAxis(out, c, x_step, chart::TickDecimals(x_step), panel.x_title);
  chart::AppendYAxis(out, c, y_step, chart::TickDecimals(y_step), panel.y_title);
  for (const PlotSeries& s : panel.series) {
    const char* colour = chart::LineColour(static_cast<std::size_t>(s.colour));
    std::string d, dots;
    for (const PlotPoint& p : s.data) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
      const double x = c.X(p.x), y = c.Y(p.y);
      d += fmt::format("{}{} {}", d.empty() ? "M" : "L", chart::Px(x), chart::Px(y));
      if (!s.points) continue;
      dots += fmt::format(
          "<circle class=\"point\" cx=\"{}\" cy=\"{}\" r=\"{}\" style=\"stroke:{};fill:{}\">"
          "<title>{}: {}</title></circle>\n",
          chart::Px(x), chart::Px(y), chart::Fixed(kPointPx, 0), colour,
          s.hollow ? "#fff" : colour, chart::Escape(s.name), chart::Escape(p.label));
    }
    if (s.line && !d.empty()) {
      out += fmt::format("<path class=\"series\" style=\"stroke:{}\" d=\"{}\"><title>{}</title>"
                         "</path>\n",
                         colour, d, chart::Escape(s.name));
    }
    out += dots;
  }
}

}  // namespace

std::string ExperimentPlotSvg(const std::string& heading, const std::vector<std::string>& caption,
                              const std::vector<PlotPanel>& panels) {
  std::vector<std::vector<std::string>> legend_names;
  for (const PlotPanel& panel : panels) {
    std::vector<std::string>& names = legend_names.emplace_back();
    for (const PlotSeries& s : panel.series) names.push_back(s.name);
  }
  const chart::PanelLayout layout = chart::LayOutPanels(kSizes, legend_names, caption.size());
  std::string out = report::chart::SvgStart(kStyleClass, layout.width, layout.height, heading,
                                             caption, kStyle, kMarginPx);
  for (std::size_t i = 0; i < panels.size(); ++i) {
    chart::Chart c;
    c.left = layout.PlotLeft(i, kSizes);
    c.top = layout.plot_top;
    c.width = kPlotWidthPx;
    c.height = kPlotHeightPx;
    const auto [x1, x_step] = Axis(panels[i], [](const PlotPoint& p) { return p.x; });
    const auto [y1, y_step] = Axis(panels[i], [](const PlotPoint& p) { return p.y; });
    c.x0 = 0.0;
    c.x1 = x1;
    c.y0 = 0.0;
    c.y1 = y1;
    out += "<g class=\"panel\">\n";
    AppendPanel(out, panels[i], c, layout.title_y, layout.legend_y + 4.0, layout.legends[i],
                x_step, y_step);
    out += "</g>\n";
  }
  out += "</svg>\n";
  return out;
}

}  // namespace tauwalk::cli
