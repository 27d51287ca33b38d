#include "io/report_parts.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>

namespace tauwalk::io::report {
namespace {

// Actor colours, cycled by actor index: distinct hues that read on white and on the obstacle
// colours.
constexpr const char* kActorColours[] = {"#1f5fbf", "#c0392b", "#1e8449", "#8e44ad",
                                         "#d35400", "#117a8b", "#7d6608", "#b03a7a"};

// The ticks of an axis: indices i with i * step within [lo, hi] (integers, so that no sum of
// steps drifts). At most kMaxTicks, whatever the step.
constexpr int kMaxTicks = 200;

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

bool Finite(const Vec2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

std::size_t CodePoints(std::string_view text) {
  return static_cast<std::size_t>(std::count_if(text.begin(), text.end(), [](char c) {
    return (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  }));
}

std::string ObstacleName(const world::World& world, ObstacleId id) {
  if (!id.valid() || id.index() >= world.obstacles().size()) return "?";
  return world.obstacle(id).name;
}

const char* ActorColour(std::size_t index) {
  return kActorColours[index % std::size(kActorColours)];
}

std::size_t DetailedActors(const sim::RunRecord& run, const ReportOptions& options) {
  return std::min(run.actors.size(),
                  static_cast<std::size_t>(std::max(0, options.detailed_actors)));
}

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

namespace {

// The tick indices of `step` within [lo, hi]; empty when the range or step is unusable.
std::pair<long long, long long> TickRange(double lo, double hi, double step) {
  if (!(step > 0.0) || !std::isfinite(lo) || !std::isfinite(hi) || hi < lo) return {1, 0};
  const long long first = static_cast<long long>(std::ceil(lo / step - 1e-9));
  const long long last = static_cast<long long>(std::floor(hi / step + 1e-9));
  return {first, std::min(last, first + kMaxTicks)};
}

}  // namespace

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
  out +=
      fmt::format("<text class=\"axis-title\" x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n",
                  Px(c.left + 0.5 * c.width), Px(c.bottom() + 30.0), Escape(title));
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

// Every rule starts with the section's svg class: the map's own rules (.fl, .fr, ...) apply to the
// whole page, and these win over them by being more specific.
const char* const kDetailStyle =
    ".detail{display:flex;flex-wrap:wrap;align-items:flex-start;gap:1em;margin:.6em 0}\n"
    ".detail table{font-size:13px}.caption{color:#444;max-width:1100px}\n"
    ".sideview,.timeline{background:#fff;border:1px solid #ccc}\n"
    ".sideview text,.timeline text{font:11px sans-serif;fill:#222}\n"
    ".sideview .axis,.timeline .axis{stroke:#555;stroke-width:1;fill:none}\n"
    ".sideview .tick,.timeline .tick{fill:#555}\n"
    ".sideview .heading,.timeline .heading{font-weight:bold}\n"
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

}  // namespace tauwalk::io::report
