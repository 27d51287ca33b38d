// The chart drawing of report.html (its time lines and side views), for other SVG drawn in the
// same style, such as `tauwalk bench --growth`'s plot: a plot area mapping data to pixels, round
// ticks, axes, legends, line colours and the CSS that styles them. Functions append SVG text to a
// string the caller owns. Numbers are written with fixed decimals (no locale, no shortest
// round-trip printing), so the same chart is the same bytes.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace tauwalk::report::chart {

// Text metrics of the charts' 11 px sans-serif font, for laying out labels. [px]
inline constexpr double kLinePx = 15.0;  // A line of text.
inline constexpr double kCharPx = 6.2;   // A character, on average.

// `text` with & < > " ' replaced by entities.
std::string Escape(std::string_view text);
// A number for people: fixed decimals, "-" when not finite, never "-0.00".
std::string Fixed(double x, int decimals);
// A chart coordinate in screen pixels, to 0.1 px.
inline std::string Px(double px) { return Fixed(px, 1); }
// Code points in UTF-8 `text`: a label's width in characters (τ is one character of two bytes).
std::size_t CodePoints(std::string_view text);
// Line colours, cycled by index: distinct hues that read on white (report.html's actor colours).
const char* LineColour(std::size_t index);

// A plot area in screen pixels: data x in [x0, x1] drawn from `left` over `width` to the right,
// data y in [y0, y1] drawn from the bottom (`top` + `height`) up. A logarithmic axis is drawn by
// giving it log10 of the data (AppendLogXAxis).
struct Chart {
  double left = 0.0, top = 0.0, width = 1.0, height = 1.0;  // [px]
  double x0 = 0.0, x1 = 1.0, y0 = 0.0, y1 = 1.0;            // [data units]
  double X(double x) const { return left + (x - x0) / (x1 - x0) * width; }
  double Y(double y) const { return top + height - (y - y0) / (y1 - y0) * height; }
  double bottom() const { return top + height; }
  double right() const { return left + width; }
};

// A round tick spacing (1, 2 or 5 times a power of ten) giving about `ticks` ticks over `span`.
double NiceStep(double span, int ticks);
// The decimals that write every multiple of `step` exactly (0.5 -> 1, 0.25 -> 2, 2 -> 0).
int TickDecimals(double step);

// Tick marks and labels every `step` along the chart's bottom edge (x) or left edge (y), the
// labels with `decimals` decimals, and the axis title `title` (plain text, escaped here) centred
// below (x) or written up the left side (y). Class "axis" for the lines, "tick" for the numbers.
void AppendXAxis(std::string& out, const Chart& c, double step, int decimals,
                 std::string_view title);
void AppendYAxis(std::string& out, const Chart& c, double step, int decimals,
                 std::string_view title);
// The bottom edge of a chart whose x0 and x1 are log10 of the data: a labelled tick at 1, 2 and 5
// times each power of ten in range (at 1 and 3, or at the powers of ten only, when the labels
// would touch; at every whole multiple when that labels fewer than two and they fit), a short
// unlabelled one at the other whole multiples, and `title` as AppendXAxis. Labels of 1000 and more
// are shortened: 5k, 100k, 2M.
void AppendLogXAxis(std::string& out, const Chart& c, std::string_view title);

// Legend entries (a swatch kSwatchPx wide, then the name) laid out left to right from `left`,
// wrapping at `width`: where each goes, and the rows used.
struct Legend {
  static constexpr double kSwatchPx = 24.0;
  struct Entry {
    double x = 0.0;  // [px]
    int row = 0;
  };
  std::vector<Entry> at;
  int rows = 1;
};
Legend LayOutLegend(const std::vector<std::string>& names, double left, double width);

// Plots side by side under one heading and caption, each with its legend above it.
struct PanelSizes {
  double plot_width = 0.0;   // [px]
  double plot_height = 0.0;  // [px]
  double left = 0.0;         // Left of a plot: tick labels and the axis title. [px]
  double right = 0.0;        // [px]
  double bottom = 0.0;       // Under a plot: tick labels and the axis title. [px]
  double margin = 0.0;       // Around the whole. [px]
  double legend_gap = 0.0;   // Between a panel's title line and its legend. [px]
};
// Where everything of such a figure goes.
struct PanelLayout {
  std::vector<Legend> legends;  // Per panel, from x = 0 (add the panel's left).
  double title_y = 0.0;         // The panels' titles' baseline. [px]
  double legend_y = 0.0;        // The first legend row's. [px]
  double plot_top = 0.0;        // [px]
  double panel_width = 0.0;     // One panel with its left and right. [px]
  double width = 0.0;           // The whole figure. [px]
  double height = 0.0;          // [px]
  // The left edge of panel i's plot. [px]
  double PlotLeft(std::size_t i, const PanelSizes& sizes) const {
    return sizes.margin + panel_width * static_cast<double>(i) + sizes.left;
  }
};
// Lays out panels whose legends name `legend_names` (one list per panel) under a heading and
// `caption_lines` lines of caption: the legends wrap at the plot's width, and every panel's plot
// starts below the tallest legend.
PanelLayout LayOutPanels(const PanelSizes& sizes,
                         const std::vector<std::vector<std::string>>& legend_names,
                         std::size_t caption_lines);

// CSS for the charts drawn in an <svg class="NAME"> for each of `svg_classes`: white ground, a
// thin grey frame, the 11 px font, the "axis", "tick" and "heading" classes. Every rule starts with
// the svg's class, so that a page's other rules do not reach them.
std::string ChartStyle(std::span<const std::string_view> svg_classes);

// The start of a standalone chart SVG `width` x `height` px: the <svg> element of class
// `svg_class` and its <title> (`heading`), ChartStyle and `extra_css`, a white ground, then
// `heading` in bold and `caption` a line each below it, `margin_px` from the top left corner. The
// caller appends the charts and closes the </svg>.
std::string SvgStart(std::string_view svg_class, double width, double height,
                     std::string_view heading, const std::vector<std::string>& caption,
                     std::string_view extra_css, double margin_px);

}  // namespace tauwalk::report::chart
