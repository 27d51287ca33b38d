// report.html's time lines: per actor, τ of the obstacles ahead, the footfalls and the decisions
// against time.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "report/report_parts.h"

namespace tauwalk::report::parts {
namespace {

// τ is sampled this often: a walk's τ changes slope only at the root keys (one per step, 0.5 s
// apart), and 10 points a second keep a line of 15 s under 2 kB. [s]
constexpr double kSampleS = 0.1;
// At most this many samples per line, whatever the run's length.
constexpr long long kMaxSamples = 20000;
// The τ axis ends at the largest τ drawn, rounded up, but not above kMaxTauS (an obstacle seen
// 20 m ahead has a τ of 15 s; decisions come at 1 to 3 s, which must stay readable) nor below
// kMinTauS. Lines are cut at its top. [s]
constexpr double kMaxTauS = 10.0;
constexpr double kMinTauS = 2.0;
// The plot: kPxPerS wide, within [kMinPlotPx, kMaxPlotPx]; kPlotHeightPx high. [px]
constexpr double kPxPerS = 60.0;
constexpr double kMinPlotPx = 520.0, kMaxPlotPx = 1100.0;
constexpr double kPlotHeightPx = 220.0;
constexpr double kLeftPx = 56.0, kRightPx = 16.0;
constexpr double kStripPx = 30.0;  // The footfall rows under the plot: left, then right.

// The obstacles an actor met: those it decided about, then those it crossed (recorded or
// measured), each once, in that order.
std::vector<ObstacleId> ObstaclesMet(const world::World& world, const record::ActorRecord& actor,
                                     const eval::ActorMetrics* metrics) {
  std::vector<ObstacleId> met;
  auto add = [&](ObstacleId id) {
    if (!id.valid() || id.index() >= world.obstacles().size()) return;
    if (std::find(met.begin(), met.end(), id) == met.end()) met.push_back(id);
  };
  for (const record::Decision& d : actor.decisions) add(d.obstacle);
  for (const record::Crossing& c : actor.crossings) add(c.obstacle);
  if (metrics != nullptr) {
    for (const eval::CrossingFigures& c : metrics->crossings) add(c.obstacle);
  }
  return met;
}

// Distance along `dir` from `position` to the obstacle's near edge, as the actor's perception
// takes it (perception.h): where the corridor the feet walk enters the footprint, or, for an
// obstacle beside that corridor, its nearest point. [m]
double NearEdgeAhead(const world::Obstacle& o, const Vec2& position, const Vec2& dir,
                     double half_width) {
  if (const std::optional<world::Interval> strip =
          world::StripInterval(o, position, dir, half_width)) {
    return strip->lo;
  }
  return (world::ClosestPoint(o, position) - position).dot(dir);
}

// τ of one obstacle against time: pieces of (t, τ), broken where the obstacle is out of view or
// the actor stands; the last ends where τ reaches 0 (the obstacle reached or passed).
using Piece = std::vector<Vec2>;

std::vector<Piece> TraceTau(const world::Obstacle& o, const record::ActorRecord& actor, double t0,
                            double t1, double view_range_m) {
  std::vector<Piece> pieces;
  if (actor.root.empty()) return pieces;
  // The feet's reach either side of the walking line: half the step width plus half a foot.
  const double half_width = 0.5 * actor.body.step_width + 0.5 * actor.body.foot_width;
  const long long n =
      std::min(kMaxSamples, static_cast<long long>(std::ceil((t1 - t0) / kSampleS)));
  bool seen = false, open = false;
  for (long long i = 0; i <= n; ++i) {
    const double t = std::min(t0 + static_cast<double>(i) * kSampleS, t1);
    const record::RootKey root = record::RootAt(actor, t);
    if (!IsFinite(root.position) || !std::isfinite(root.yaw)) continue;
    const double d = NearEdgeAhead(o, root.position, YawToDirection(root.yaw), half_width);
    const bool moving = std::isfinite(root.speed) && root.speed > 1e-6;
    if (seen && d <= 0.0) {
      // Reached or fallen behind: the line ends where τ crosses zero between the two samples.
      if (open && moving) {
        const Vec2 last = pieces.back().back();
        const double tau = d / root.speed;
        pieces.back().emplace_back(last.x() + (t - last.x()) * last.y() / (last.y() - tau), 0.0);
      }
      break;
    }
    const bool in_view = world::DistanceTo(o, root.position) <= view_range_m && d > 0.0;
    if (!in_view || !moving) {
      open = false;
      continue;
    }
    if (!open) pieces.emplace_back();
    open = seen = true;
    pieces.back().emplace_back(t, d / root.speed);
  }
  return pieces;
}

// The parts of `piece` with τ at most `top`, the crossings of `top` interpolated.
std::vector<Piece> CutAbove(const Piece& piece, double top) {
  std::vector<Piece> out;
  for (std::size_t i = 0; i < piece.size(); ++i) {
    const Vec2& p = piece[i];
    const bool below = p.y() <= top;
    if (i > 0 && (piece[i - 1].y() <= top) != below) {
      const Vec2& q = piece[i - 1];
      const Vec2 at(q.x() + (p.x() - q.x()) * (top - q.y()) / (p.y() - q.y()), top);
      if (below) out.emplace_back();
      out.back().push_back(at);
    } else if (below && (i == 0 || out.empty())) {
      out.emplace_back();
    }
    if (below) out.back().push_back(p);
  }
  return out;
}

struct TauLine {
  ObstacleId obstacle;
  std::vector<Piece> pieces;
};

// The time line's horizontal extent: the root's, the footsteps' and the decisions'.
std::pair<double, double> TimeRange(const record::ActorRecord& actor) {
  double t0 = actor.root.empty() ? actor.start_time_s : actor.root.front().t;
  double t1 = std::max(t0, actor.time_s);
  for (const record::Footstep& s : actor.footsteps) {
    if (std::isfinite(s.lift_s)) t0 = std::min(t0, s.lift_s);
    if (std::isfinite(s.land_s)) t1 = std::max(t1, s.land_s);
  }
  for (const record::Decision& d : actor.decisions) {
    if (std::isfinite(d.t_s)) t1 = std::max(t1, d.t_s);
  }
  if (!std::isfinite(t0)) t0 = 0.0;
  if (!std::isfinite(t1) || t1 <= t0) t1 = t0 + 1.0;
  return {t0, t1};
}

// A decision's label in the rows above the plot: the box it takes in its row, and its marker's x,
// whose line runs from the label's row down through the rows below it to the plot. [px]
struct Slot {
  double x = 0.0;
  double x0 = 0.0, x1 = 0.0;
  int row = 0;
};

// Gap kept between labels, and between a label and a marker line. [px]
constexpr double kLabelGapPx = 6.0;

bool Covers(const Slot& s, double x) { return x > s.x0 - kLabelGapPx && x < s.x1 + kLabelGapPx; }

// Whether `s` can go in its row: it overlaps no placed label of that row, no placed marker line
// that comes down from a higher row runs through it, and its own line runs through no placed label
// of a lower row.
bool Fits(const Slot& s, const std::vector<Slot>& placed) {
  return std::none_of(placed.begin(), placed.end(), [&](const Slot& p) {
    if (p.row == s.row) return s.x0 < p.x1 + kLabelGapPx && p.x0 < s.x1 + kLabelGapPx;
    return p.row > s.row ? Covers(s, p.x) : Covers(p, s.x);
  });
}

// Rows for the labels, from the last decision back: a label starts at its marker, so that an
// earlier marker's line, left of it, does not run through it when the earlier label goes higher.
// The lowest row that fits, else (a crowd of labels) the lowest free of overlaps with its row.
void PlaceLabels(std::vector<Slot>& slots) {
  std::vector<Slot> placed;
  for (std::size_t k = slots.size(); k-- > 0;) {
    Slot& s = slots[k];
    const int rows = static_cast<int>(slots.size());
    int chosen = -1;
    for (int row = 0; row < rows && chosen < 0; ++row) {
      s.row = row;
      if (Fits(s, placed)) chosen = row;
    }
    for (int row = 0; chosen < 0; ++row) {
      s.row = row;
      const bool free = std::none_of(placed.begin(), placed.end(), [&](const Slot& p) {
        return p.row == row && s.x0 < p.x1 + kLabelGapPx && p.x0 < s.x1 + kLabelGapPx;
      });
      if (free) chosen = row;
    }
    s.row = chosen;
    placed.push_back(s);
  }
}

// A decision's label: its action and perceived τ. The obstacle is told by the label's colour, that
// of its τ line (and by the tooltip): with its name, the labels of decisions a few steps apart
// would need a row each.
std::string DecisionText(const record::Decision& d) {
  return fmt::format("{}, τ {} s", record::ActionName(d.action), Fixed(d.tau_s, 2));
}

std::string PathData(const std::vector<Piece>& pieces, const Chart& c) {
  std::string d;
  for (const Piece& piece : pieces) {
    for (std::size_t i = 0; i < piece.size(); ++i) {
      d += fmt::format("{}{} {}", i == 0 ? "M" : "L", Px(c.X(piece[i].x())), Px(c.Y(piece[i].y())));
    }
  }
  return d;
}

void AppendFootfalls(std::string& out, const record::ActorRecord& actor, const Chart& c) {
  const double left_row = c.bottom() + 5.0, right_row = c.bottom() + 18.0;
  out += fmt::format(
      "<text class=\"tick\" x=\"{}\" y=\"{}\" text-anchor=\"end\">left</text><text class=\"tick\" "
      "x=\"{}\" y=\"{}\" text-anchor=\"end\">right</text>\n",
      Px(c.left - 6.0), Px(left_row + 8.0), Px(c.left - 6.0), Px(right_row + 8.0));
  for (const record::Footstep& s : actor.footsteps) {
    if (!std::isfinite(s.land_s)) continue;
    const bool left = s.foot == record::Foot::kLeft;
    out +=
        fmt::format("<rect class=\"footfall {}\" x=\"{}\" y=\"{}\" width=\"3\" height=\"9\"/>\n",
                    left ? "fl" : "fr", Px(c.X(s.land_s) - 1.5), Px(left ? left_row : right_row));
  }
}

// Where everything of one time line goes: the plot, the legend rows and the decision label rows
// above it, and the svg's size.
struct Layout {
  Chart c;
  Legend legend;
  std::vector<Slot> slots;  // Per decision, in the record's order.
  double width = 0.0, height = 0.0;
};

Layout LayOut(const record::ActorRecord& actor, const std::vector<std::string>& names, double t0,
              double t1, double tau_top) {
  Layout l;
  const double plot_w = std::clamp((t1 - t0) * kPxPerS, kMinPlotPx, kMaxPlotPx);
  l.legend = LayOutLegend(names, kLeftPx, plot_w);
  // Decision labels go in rows above the plot, each starting at its marker (or ending there, when
  // it would run past the right edge).
  for (const record::Decision& d : actor.decisions) {
    const double x = kLeftPx + (d.t_s - t0) / (t1 - t0) * plot_w;
    const double w = static_cast<double>(CodePoints(DecisionText(d))) * kCharPx;
    const bool flip = x + 3.0 + w > kLeftPx + plot_w + kRightPx;
    l.slots.push_back({x, flip ? x - 3.0 - w : x + 3.0, flip ? x - 3.0 : x + 3.0 + w, 0});
  }
  PlaceLabels(l.slots);
  int label_rows = 0;
  for (const Slot& s : l.slots) label_rows = std::max(label_rows, s.row + 1);
  l.c.x0 = t0;
  l.c.x1 = t1;
  l.c.y0 = 0.0;
  l.c.y1 = tau_top;
  l.c.left = kLeftPx;
  l.c.width = plot_w;
  l.c.top = kLinePx * (1 + l.legend.rows + label_rows) + 10.0;
  l.c.height = kPlotHeightPx;
  l.width = l.c.right() + kRightPx;
  l.height = l.c.bottom() + kStripPx + 40.0;
  return l;
}

void AppendLegend(std::string& out, const std::vector<std::string>& names,
                  const std::vector<TauLine>& lines, const Legend& legend) {
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const double y = kLinePx * (1.0 + legend.at[i].row);
    out += fmt::format(
        "<path d=\"M{} {}h{}\" style=\"stroke:{};stroke-width:2\"/><text x=\"{}\" y=\"{}\">{}{}"
        "</text>\n",
        Px(legend.at[i].x), Px(y + 10.0), Fixed(Legend::kSwatchPx, 0), ActorColour(i),
        Px(legend.at[i].x + Legend::kSwatchPx + 6.0), Px(y + 14.0), Escape(names[i]),
        lines[i].pieces.empty() ? " (not ahead in view)" : "");
  }
}

// The axes, the baseline τ = 0, and τ = 2 t_s: the paper's look-ahead (a step is adjusted when an
// obstacle's τ is within two normal step times of the coming footfall's).
void AppendAxes(std::string& out, const record::ActorRecord& actor, const Chart& c) {
  const double look_ahead = 2.0 * actor.body.step_time;
  if (std::isfinite(look_ahead) && look_ahead > 0.0 && look_ahead < c.y1) {
    out += fmt::format(
        "<path class=\"look-ahead\" d=\"M{} {}H{}\"/><text class=\"tick\" x=\"{}\" y=\"{}\" "
        "text-anchor=\"end\">2 step times</text>\n",
        Px(c.left), Px(c.Y(look_ahead)), Px(c.right()), Px(c.right() - 4.0),
        Px(c.Y(look_ahead) - 4.0));
  }
  const double tau_step = NiceStep(c.y1 - c.y0, 5);
  AppendYAxis(out, c, tau_step, TickDecimals(tau_step), "τ [s]");
  Chart below = c;  // The time axis under the footfall rows.
  below.height += kStripPx;
  const double t_step = NiceStep(c.x1 - c.x0, static_cast<int>(c.width / 60.0));
  AppendXAxis(out, below, t_step, TickDecimals(t_step), "time [s]");
  out += fmt::format("<line class=\"axis baseline\" x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\"/>\n",
                     Px(c.left), Px(c.Y(0.0)), Px(c.right()), Px(c.Y(0.0)));
}

void AppendTauLines(std::string& out, const std::vector<std::string>& names,
                    const std::vector<TauLine>& lines, const Chart& c) {
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::vector<Piece> drawn;
    for (const Piece& piece : lines[i].pieces) {
      for (Piece& part : CutAbove(piece, c.y1)) drawn.push_back(std::move(part));
    }
    if (drawn.empty()) continue;
    out += fmt::format(
        "<path class=\"tau\" style=\"stroke:{}\" d=\"{}\"><title>τ of {}</title></path>\n",
        ActorColour(i), PathData(drawn, c), Escape(names[i]));
  }
}

// A marker per decision: a dashed vertical from its label down through the plot, a dot at the τ
// the actor perceived, label and dot in the colour of the obstacle's line.
void AppendDecisionMarks(std::string& out, const world::World& world, const record::ActorRecord& actor,
                         const std::vector<TauLine>& lines, const Layout& l) {
  const Chart& c = l.c;
  for (std::size_t k = 0; k < actor.decisions.size(); ++k) {
    const record::Decision& d = actor.decisions[k];
    const Slot& s = l.slots[k];
    const double baseline = c.top - 6.0 - kLinePx * static_cast<double>(s.row);
    const auto line = std::find_if(lines.begin(), lines.end(),
                                   [&](const TauLine& t) { return t.obstacle == d.obstacle; });
    const char* colour =
        line != lines.end() ? ActorColour(static_cast<std::size_t>(line - lines.begin())) : "#222";
    std::string dot;
    if (std::isfinite(d.tau_s) && d.tau_s <= c.y1 && line != lines.end()) {
      dot = fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"3.5\" style=\"fill:{}\"/>", Px(s.x),
                        Px(c.Y(d.tau_s)), colour);
    }
    const std::string text = Escape(DecisionText(d));
    out += fmt::format(
        "<g class=\"decision-mark\"><title>{}: {}</title><line x1=\"{}\" y1=\"{}\" x2=\"{}\" "
        "y2=\"{}\"/>{}<text x=\"{}\" y=\"{}\" style=\"fill:{}\">{}</text></g>\n",
        Escape(ObstacleName(world, d.obstacle)), text, Px(s.x), Px(baseline + 3.0), Px(s.x),
        Px(c.bottom()), dot, Px(s.x0), Px(baseline), colour, text);
  }
}

void AppendTimeline(std::string& out, const world::World& world, const record::ActorRecord& actor,
                    const eval::ActorMetrics* metrics, const ReportOptions& options) {
  const auto [t0, t1] = TimeRange(actor);
  std::vector<TauLine> lines;
  std::vector<std::string> names;
  double tau_max = kMinTauS;
  for (const ObstacleId id : ObstaclesMet(world, actor, metrics)) {
    lines.push_back({id, TraceTau(world.obstacle(id), actor, t0, t1, options.view_range_m)});
    names.push_back(ObstacleName(world, id));
    for (const Piece& piece : lines.back().pieces) {
      for (const Vec2& p : piece) tau_max = std::max(tau_max, p.y());
    }
  }
  for (const record::Decision& d : actor.decisions) {
    if (std::isfinite(d.tau_s)) tau_max = std::max(tau_max, d.tau_s);
  }
  const Layout l = LayOut(actor, names, t0, t1, std::min(kMaxTauS, std::ceil(tau_max)));

  out += fmt::format(
      "<svg class=\"timeline\" width=\"{}\" height=\"{}\" viewBox=\"0 0 {} {}\" role=\"img\">"
      "<title>{}: τ of the obstacles ahead, footfalls and decisions</title>\n",
      Fixed(l.width, 0), Fixed(l.height, 0), Fixed(l.width, 0), Fixed(l.height, 0),
      Escape(actor.name));
  out += fmt::format("<text class=\"heading\" x=\"8\" y=\"{}\">{}</text>\n", Px(kLinePx),
                     Escape(actor.name));
  AppendLegend(out, names, lines, l.legend);
  AppendAxes(out, actor, l.c);
  AppendTauLines(out, names, lines, l.c);
  AppendFootfalls(out, actor, l.c);
  AppendDecisionMarks(out, world, actor, lines, l);
  out += "</svg>\n";
}

}  // namespace

void AppendTimelines(std::string& out, const world::World& world, const record::RunRecord& run,
                     const eval::RunMetrics& metrics, const ReportOptions& options) {
  const std::size_t detailed = DetailedActors(run, options);
  out += "<h2>Time lines: τ of the obstacles ahead, footfalls, decisions</h2>\n";
  out += fmt::format(
      "<p class=\"caption\">One line per obstacle the actor decided about or crossed: its τ "
      "(time to contact) computed from the record, as the distance along the walking direction "
      "(the root's heading) from the root to the obstacle's near edge (where the feet's corridor, "
      "half a step width and half a foot either side, enters it; for an obstacle beside the "
      "corridor, its nearest point) over the root's speed, both from the root keys of trace.json. "
      "Sampled every {} s from when the obstacle comes within {} m ahead until it is reached or "
      "falls behind (τ = 0); cut above {} s. Ticks under the plot: each footfall (heel strike), "
      "left feet filled, right feet outlined. Dashed verticals: the decisions, with the action and "
      "the τ the actor perceived from the growth of the obstacle's image (the paper, section 2.1); "
      "its dot sits on the line when perception and geometry agree. Dotted: τ of two normal step "
      "times, the paper's look-ahead for adjusting steps. A line bends where the root's speed "
      "changes from one step to the next (the first steps, from standing, are slower).</p>\n",
      Fixed(kSampleS, 1), Fixed(options.view_range_m, 0), Fixed(kMaxTauS, 0));
  if (detailed < run.actors.size()) {
    out += fmt::format("<p>Time lines for the first {} of {} actors.</p>\n", detailed,
                       run.actors.size());
  }
  for (std::size_t a = 0; a < detailed; ++a) {
    out += "<div class=\"detail\">\n";
    AppendTimeline(out, world, run.actors[a],
                   eval::FindActorMetrics(metrics, a, run.actors[a].name), options);
    out += "</div>\n";
  }
}

}  // namespace tauwalk::report::parts
