#include "tauwalk/report/chart.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <utility>

namespace tauwalk::report::chart {
namespace {

// Line colours, cycled by index: distinct hues that read on white and on report.html's obstacle
// colours.
constexpr const char* kLineColours[] = {"#1f5fbf", "#c0392b", "#1e8449", "#8e44ad",
                                        "#d35400", "#117a8b", "#7d6608", "#b03a7a"};

// The ticks of an axis: indices i with i * step within [lo, hi] (integers, so that no sum of
// steps drifts). At most kMaxTicks, whatever the step.
constexpr int kMaxTicks = 200;

// The tick indices of `step` within [lo, hi]; empty when the range or step is unusable.
std::pair<long long, long long> TickRange(double lo, double hi, double step) {
  if (!(step > 0.0) || !std::isfinite(lo) || !std::isfinite(hi) || hi < lo) return {1, 0};
  const long long first = static_cast<long long>(std::ceil(lo / step - 1e-9));
  const long long last = static_cast<long long>(std::floor(hi / step + 1e-9));
  return {first, std::min(last, first + kMaxTicks)};
}

// The axis title under a chart's bottom edge, where AppendXAxis puts it.
void AppendXTitle(std::string& out, const Chart& c, std::string_view title) {
  out +=
      fmt::format("<text class=\"axis-title\" x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n",
                  Px(c.left + 0.5 * c.width), Px(c.bottom() + 30.0), Escape(title));
}

// A log axis's tick label (a whole multiple of a power of ten): with the decimals it needs (0.05,
// 0.5, 5), thousands and millions shortened (5k, 100k, 2M) so that a decade's labels fit.
std::string LogLabel(double value) {
  if (value >= 1e6) return Fixed(value / 1e6, 0) + "M";
  if (value >= 1e3) return Fixed(value / 1e3, 0) + "k";
  return Fixed(value, std::max(0, static_cast<int>(std::ceil(-std::log10(value) - 1e-9))));
}

}  // namespace

std::string Escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string Fixed(double x, int decimals) {
  if (!std::isfinite(x)) return "-";
  std::string text = fmt::format("{:.{}f}", x, decimals);
  if (text.front() == '-' && text.find_first_not_of("-0.") == std::string::npos) text.erase(0, 1);
  return text;
}

std::size_t CodePoints(std::string_view text) {
  return static_cast<std::size_t>(std::count_if(text.begin(), text.end(), [](char c) {
    return (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  }));
}

const char* LineColour(std::size_t index) { return kLineColours[index % std::size(kLineColours)]; }

double NiceStep(double span, int ticks) {
  if (!std::isfinite(span) || span <= 0.0 || ticks < 1) return 1.0;
  const double raw = span / ticks;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0}) {
    if (m * power >= raw) return m * power;
  }
  return 10.0 * power;
}

int TickDecimals(double step) {
  for (int decimals = 0; decimals < 6; ++decimals) {
    const double scaled = step * std::pow(10.0, decimals);
    if (std::abs(scaled - std::round(scaled)) < 1e-6 * std::max(1.0, scaled)) return decimals;
  }
  return 6;
}

void AppendXAxis(std::string& out, const Chart& c, double step, int decimals,
                 std::string_view title) {
  std::string d = fmt::format("M{} {}H{}", Px(c.left), Px(c.bottom()), Px(c.right()));
  std::string labels;
  const auto [first, last] = TickRange(c.x0, c.x1, step);
  for (long long i = first; i <= last; ++i) {
    const double value = static_cast<double>(i) * step;
    const double x = c.X(value);
    d += fmt::format("M{} {}v4", Px(x), Px(c.bottom()));
    labels += fmt::format("<text class=\"tick\" x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>",
                          Px(x), Px(c.bottom() + 15.0), Fixed(value, decimals));
  }
  out += fmt::format("<path class=\"axis\" d=\"{}\"/>\n{}\n", d, labels);
  AppendXTitle(out, c, title);
}

void AppendYAxis(std::string& out, const Chart& c, double step, int decimals,
                 std::string_view title) {
  std::string d = fmt::format("M{} {}V{}", Px(c.left), Px(c.top), Px(c.bottom()));
  std::string labels;
  const auto [first, last] = TickRange(c.y0, c.y1, step);
  for (long long i = first; i <= last; ++i) {
    const double value = static_cast<double>(i) * step;
    const double y = c.Y(value);
    d += fmt::format("M{} {}h-4", Px(c.left), Px(y));
    labels += fmt::format("<text class=\"tick\" x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text>",
                          Px(c.left - 6.0), Px(y + 4.0), Fixed(value, decimals));
  }
  out += fmt::format("<path class=\"axis\" d=\"{}\"/>\n{}\n", d, labels);
  const double x = c.left - 38.0, y = c.top + 0.5 * c.height;
  out += fmt::format(
      "<text class=\"axis-title\" x=\"{}\" y=\"{}\" text-anchor=\"middle\" "
      "transform=\"rotate(-90 {} {})\">{}</text>\n",
      Px(x), Px(y), Px(x), Px(y), Escape(title));
}

void AppendLogXAxis(std::string& out, const Chart& c, std::string_view title) {
  std::string d = fmt::format("M{} {}H{}", Px(c.left), Px(c.bottom()), Px(c.right()));
  if (!std::isfinite(c.x0) || !std::isfinite(c.x1) || c.x1 <= c.x0) {
    out += fmt::format("<path class=\"axis\" d=\"{}\"/>\n", d);
    AppendXTitle(out, c, title);
    return;
  }
  const int first = static_cast<int>(std::floor(c.x0 + 1e-9));
  const int last = static_cast<int>(std::ceil(c.x1 - 1e-9));
  // Every whole multiple of each power of ten within the range, and which of them are labelled:
  // the first set whose labels keep a character's width apart.
  struct Tick {
    double x = 0.0;  // [px]
    double value = 0.0;
    int multiple = 1;
  };
  std::vector<Tick> ticks;
  for (int power = first; power <= last && ticks.size() < static_cast<std::size_t>(kMaxTicks);
       ++power) {
    for (int m = 1; m <= 9; ++m) {
      const double value = m * std::pow(10.0, power);
      const double at = std::log10(value);
      if (at < c.x0 - 1e-9 || at > c.x1 + 1e-9) continue;
      ticks.push_back({c.X(at), value, m});
    }
  }
  // A range of less than a decade may hold one 1, 2 or 5 or none: every multiple is labelled then,
  // if they fit.
  const std::vector<std::vector<int>> sets = {{1, 2, 3, 4, 5, 6, 7, 8, 9}, {1, 2, 5}, {1, 3}, {1}};
  const auto fits = [&](const std::vector<int>& set, int& count) {
    double right_end = -1e9;
    bool apart = true;
    count = 0;
    for (const Tick& t : ticks) {
      if (std::find(set.begin(), set.end(), t.multiple) == set.end()) continue;
      const double half = 0.5 * static_cast<double>(LogLabel(t.value).size()) * kCharPx;
      apart = apart && t.x - half >= right_end + kCharPx;
      right_end = t.x + half;
      ++count;
    }
    return apart;
  };
  int count = 0;
  const std::vector<int>* labelled = &sets.back();
  if (!(fits(sets[1], count) && count >= 2) && fits(sets[0], count)) {
    labelled = &sets[0];
  } else {
    for (std::size_t k = 1; k < sets.size(); ++k) {
      if (fits(sets[k], count)) {
        labelled = &sets[k];
        break;
      }
    }
  }
  std::string labels;
  for (const Tick& t : ticks) {
    const bool label = std::find(labelled->begin(), labelled->end(), t.multiple) != labelled->end();
    d += fmt::format("M{} {}v{}", Px(t.x), Px(c.bottom()), label ? 4 : 2);
    if (!label) continue;
    labels += fmt::format("<text class=\"tick\" x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>",
                          Px(t.x), Px(c.bottom() + 15.0), LogLabel(t.value));
  }
  out += fmt::format("<path class=\"axis\" d=\"{}\"/>\n{}\n", d, labels);
  AppendXTitle(out, c, title);
}

Legend LayOutLegend(const std::vector<std::string>& names, double left, double width) {
  Legend legend;
  double x = left;
  for (const std::string& name : names) {
    const double w =
        Legend::kSwatchPx + 6.0 + static_cast<double>(CodePoints(name)) * kCharPx + 14.0;
    if (x > left && x + w > left + width) {
      x = left;
      ++legend.rows;
    }
    legend.at.push_back({x, legend.rows - 1});
    x += w;
  }
  return legend;
}

PanelLayout LayOutPanels(const PanelSizes& sizes,
                         const std::vector<std::vector<std::string>>& legend_names,
                         std::size_t caption_lines) {
  PanelLayout layout;
  int legend_rows = 1;
  for (const std::vector<std::string>& names : legend_names) {
    layout.legends.push_back(LayOutLegend(names, 0.0, sizes.plot_width));
    legend_rows = std::max(legend_rows, layout.legends.back().rows);
  }
  layout.title_y = sizes.margin + kLinePx * (2.0 + static_cast<double>(caption_lines));
  layout.legend_y = layout.title_y + kLinePx + sizes.legend_gap;
  layout.plot_top = layout.legend_y + kLinePx * (legend_rows - 1) + 14.0;
  layout.panel_width = sizes.left + sizes.plot_width + sizes.right;
  layout.width = 2.0 * sizes.margin +
                 layout.panel_width *
                     static_cast<double>(std::max<std::size_t>(legend_names.size(), 1));
  layout.height = layout.plot_top + sizes.plot_height + sizes.bottom + sizes.margin;
  return layout;
}

std::string ChartStyle(std::span<const std::string_view> svg_classes) {
  // One rule per selector suffix, over every class: ".a x,.b x{...}".
  const auto rule = [&](std::string_view suffix, std::string_view declarations) {
    std::string selectors;
    for (const std::string_view name : svg_classes) {
      if (!selectors.empty()) selectors += ',';
      selectors += fmt::format(".{}{}", name, suffix);
    }
    return fmt::format("{}{{{}}}\n", selectors, declarations);
  };
  return rule("", "background:#fff;border:1px solid #ccc") +
         rule(" text", "font:11px sans-serif;fill:#222") +
         rule(" .axis", "stroke:#555;stroke-width:1;fill:none") + rule(" .tick", "fill:#555") +
         rule(" .heading", "font-weight:bold");
}

std::string SvgStart(std::string_view svg_class, double width, double height,
                     std::string_view heading, const std::vector<std::string>& caption,
                     std::string_view extra_css, double margin_px) {
  std::string out = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"{}\" width=\"{}\" height=\"{}\" "
      "viewBox=\"0 0 {} {}\" role=\"img\">\n<title>{}</title>\n",
      svg_class, Fixed(width, 0), Fixed(height, 0), Fixed(width, 0), Fixed(height, 0),
      Escape(heading));
  const std::string_view classes[] = {svg_class};
  out += fmt::format("<style>\n{}{}</style>\n", ChartStyle(classes), extra_css);
  out += fmt::format("<rect width=\"{}\" height=\"{}\" fill=\"#fff\"/>\n", Fixed(width, 0),
                     Fixed(height, 0));
  out += fmt::format("<text class=\"heading\" x=\"{}\" y=\"{}\">{}</text>\n", Px(margin_px),
                     Px(margin_px + kLinePx - 3.0), Escape(heading));
  for (std::size_t i = 0; i < caption.size(); ++i) {
    out += fmt::format("<text class=\"tick\" x=\"{}\" y=\"{}\">{}</text>\n", Px(margin_px),
                       Px(margin_px + kLinePx * (2.0 + static_cast<double>(i)) - 3.0),
                       Escape(caption[i]));
  }
  return out;
}

}  // namespace tauwalk::report::chart
