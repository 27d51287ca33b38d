#include "bench/support/growth_plot.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string_view>
#include <tuple>
#include <utility>

#include "tauwalk/report/chart.h"

namespace tauwalk::bench {
namespace {

using report::chart::Chart;
using report::chart::Escape;
using report::chart::Fixed;
using report::chart::kLinePx;
using report::chart::Legend;
using report::chart::Px;

// One panel: the plot, and its margins for the time axis (left) and the next panel (right). [px]
constexpr double kPlotWidthPx = 300.0, kPlotHeightPx = 220.0;
constexpr double kLeftPx = 60.0, kRightPx = 26.0;
constexpr double kMarginPx = 8.0;   // Around the whole.
constexpr double kBottomPx = 44.0;  // Tick labels and the axis title under a plot.
constexpr report::chart::PanelSizes kSizes{.plot_width = kPlotWidthPx,
                                           .plot_height = kPlotHeightPx,
                                           .left = kLeftPx,
                                           .right = kRightPx,
                                           .bottom = kBottomPx,
                                           .margin = kMarginPx,
                                           .legend_gap = 2.0};
constexpr double kPointPx = 3.0;    // A point's radius.
constexpr double kPadShare = 0.05;  // Of an x range, kept free either side of the points.
constexpr double kTopShare = 1.08;  // The time axis reaches this far above the slowest point.
constexpr double kPxPerXTick = 60.0;

constexpr std::string_view kStyleClass = "growth";
constexpr const char* kStyle =
    ".growth .grid{stroke:#e6e6e6;stroke-width:1}\n"
    ".growth .series{fill:none;stroke-width:2}\n"
    ".growth .dashed{stroke-dasharray:6 3}\n"
    ".growth .point{stroke-width:1.5}\n";

bool LogX(const GrowthPanel& panel) {
  if (!panel.log_x) return false;
  for (const GrowthSeries& s : panel.series) {
    for (const GrowthPoint& p : s.points) {
      if (!(p.x > 0.0)) return false;
    }
  }
  return true;
}

// The panel's x range in chart units (log10 of the data on a log axis), with room either side.
std::pair<double, double> XRange(const GrowthPanel& panel, bool log_x) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const GrowthSeries& s : panel.series) {
    for (const GrowthPoint& p : s.points) {
      const double x = log_x ? std::log10(p.x) : p.x;
      if (!std::isfinite(x)) continue;
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  }
  if (!(lo <= hi)) return {0.0, 1.0};
  if (hi - lo < 1e-9) {
    const double half = log_x ? 0.5 : std::max(0.5, 0.5 * std::abs(lo));
    return {lo - half, hi + half};
  }
  const double pad = kPadShare * (hi - lo);
  return {lo - pad, hi + pad};
}

std::string SeriesClass(const GrowthSeries& s) { return s.dashed ? "series dashed" : "series"; }

void AppendPanel(std::string& out, const GrowthPanel& panel, const Chart& c, double title_y,
                 double legend_y, const Legend& legend, double y_step) {
  const bool log_x = LogX(panel);
  out += fmt::format("<text class=\"heading\" x=\"{}\" y=\"{}\">{}</text>\n", Px(c.left),
                     Px(title_y), Escape(panel.title));
  for (std::size_t i = 0; i < panel.series.size(); ++i) {
    const GrowthSeries& s = panel.series[i];
    const double x = legend.at[i].x, y = legend_y + kLinePx * legend.at[i].row;
    out += fmt::format(
        "<path class=\"{}\" d=\"M{} {}h{}\" style=\"stroke:{}\"/><text x=\"{}\" y=\"{}\">{}"
        "</text>\n",
        SeriesClass(s), Px(x), Px(y - 4.0), Fixed(Legend::kSwatchPx, 0),
        report::chart::LineColour(static_cast<std::size_t>(s.colour)), Px(x + Legend::kSwatchPx + 6.0),
        Px(y), Escape(s.name));
  }
  // Grid lines at the time ticks, under everything else.
  std::string grid;
  // Each a whole number of steps, as the axis counts its ticks (no drift from adding steps up).
  for (int i = 1; i * y_step <= c.y1 + 1e-9 * y_step; ++i) {
    grid += fmt::format("M{} {}H{}", Px(c.left), Px(c.Y(i * y_step)), Px(c.right()));
  }
  if (!grid.empty()) out += fmt::format("<path class=\"grid\" d=\"{}\"/>\n", grid);
  if (log_x) {
    report::chart::AppendLogXAxis(out, c, panel.x_title);
  } else {
    const double step = report::chart::NiceStep(c.x1 - c.x0, static_cast<int>(c.width / kPxPerXTick));
    report::chart::AppendXAxis(out, c, step, report::chart::TickDecimals(step), panel.x_title);
  }
  report::chart::AppendYAxis(out, c, y_step, report::chart::TickDecimals(y_step), "µs per actor-step");
  for (const GrowthSeries& s : panel.series) {
    const char* colour = report::chart::LineColour(static_cast<std::size_t>(s.colour));
    std::string d, points;
    for (const GrowthPoint& p : s.points) {
      const double x = c.X(log_x ? std::log10(p.x) : p.x), y = c.Y(p.ns / 1000.0);
      if (!std::isfinite(x) || !std::isfinite(y)) continue;
      d += fmt::format("{}{} {}", d.empty() ? "M" : "L", Px(x), Px(y));
      points += fmt::format(
          "<circle class=\"point\" cx=\"{}\" cy=\"{}\" r=\"{}\" style=\"stroke:{};fill:{}\">"
          "<title>{}, {}: {} ns per actor-step</title></circle>\n",
          Px(x), Px(y), Fixed(kPointPx, 0), colour, s.dashed ? "#fff" : colour, Escape(s.name),
          Escape(p.scene), Fixed(p.ns, 0));
    }
    if (d.empty()) continue;
    out +=
        fmt::format("<path class=\"{}\" style=\"stroke:{}\" d=\"{}\"><title>{}</title></path>\n{}",
                    SeriesClass(s), colour, d, Escape(s.name), points);
  }
}

}  // namespace

std::string GrowthPlotSvg(const std::string& heading, const std::vector<std::string>& caption,
                          const std::vector<GrowthPanel>& panels) {
  // One time axis for every panel, from 0 to a round value above the slowest point.
  double slowest_us = 0.0;
  for (const GrowthPanel& panel : panels) {
    for (const GrowthSeries& s : panel.series) {
      for (const GrowthPoint& p : s.points) {
        if (std::isfinite(p.ns)) slowest_us = std::max(slowest_us, p.ns / 1000.0);
      }
    }
  }
  const double y_top = slowest_us > 0.0 ? kTopShare * slowest_us : 1.0;
  const double y_step = report::chart::NiceStep(y_top, 5);
  const double y1 = std::ceil(y_top / y_step - 1e-9) * y_step;

  std::vector<std::vector<std::string>> legend_names;
  for (const GrowthPanel& panel : panels) {
    std::vector<std::string>& names = legend_names.emplace_back();
    for (const GrowthSeries& s : panel.series) names.push_back(s.name);
  }
  const report::chart::PanelLayout layout =
      report::chart::LayOutPanels(kSizes, legend_names, caption.size());
  std::string out = report::chart::SvgStart(kStyleClass, layout.width, layout.height, heading,
                                             caption, kStyle, kMarginPx);
  for (std::size_t i = 0; i < panels.size(); ++i) {
    Chart c;
    c.left = layout.PlotLeft(i, kSizes);
    c.top = layout.plot_top;
    c.width = kPlotWidthPx;
    c.height = kPlotHeightPx;
    std::tie(c.x0, c.x1) = XRange(panels[i], LogX(panels[i]));
    c.y0 = 0.0;
    c.y1 = y1;
    Legend legend = layout.legends[i];
    for (Legend::Entry& e : legend.at) e.x += c.left;
    out += "<g class=\"panel\">\n";
    AppendPanel(out, panels[i], c, layout.title_y, layout.legend_y + 4.0, legend, y_step);
    out += "</g>\n";
  }
  out += "</svg>\n";
  return out;
}

}  // namespace tauwalk::bench
