// report.html's side views: each crossing seen from the side, to scale.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "report/report_parts.h"
#include "tauwalk/gait/gait_config.h"
#include "tauwalk/gait/swing.h"

namespace tauwalk::report::parts {
namespace {

// The view is to scale, as many pixels per metre across as up, so that a foot path's steepness and
// the obstacle's proportions are what they were. A crossing's two swings span about 2 m: at most
// kMaxPxPerM, and the plot at most kMaxPlotPx wide.
constexpr double kMaxPxPerM = 400.0;
constexpr double kMaxPlotPx = 640.0;
// Room kept beyond the footfalls, the foot and the obstacle, and above the highest point. [m]
constexpr double kMarginM = 0.08;
// Points along each swing (evenly by distance), besides the ends of its hold and its crossing
// point, where the profile changes.
constexpr int kPathSamples = 48;
// Margins of the plot in the svg. [px]
constexpr double kLeftPx = 56.0, kRightPx = 16.0, kBottomPx = 42.0;
constexpr int kHeaderLines = 3;  // The heading, the lead swing, the trail swing.
// Another obstacle under the swings is drawn at most this far above the feet's highest point. [m]
constexpr double kOthersAboveM = 0.3;
// Where the trail swing's line cuts the footprint differently from the lead's by more than this,
// its cut is outlined too (a can's chord shrinks away from its centre line). [m]
constexpr double kCutDifferenceM = 0.005;

// One view: a crossing of the record, with the measured figures of the same crossing when the
// metrics have them, or a measured crossing the record does not have.
struct ViewFigures {
  ObstacleId obstacle;
  int lead_step = -1;
  int trail_step = -1;
  const record::Crossing* planned = nullptr;
  const eval::CrossingFigures* measured = nullptr;
};

// The record's crossings in order, each paired with the measured crossing of the same obstacle (the
// same lead swing if there is one), then the measured crossings left over.
std::vector<ViewFigures> PairCrossings(const record::ActorRecord& actor,
                                       const eval::ActorMetrics* metrics) {
  std::vector<ViewFigures> views;
  std::vector<bool> used(metrics != nullptr ? metrics->crossings.size() : 0, false);
  auto find = [&](const record::Crossing& c) -> std::optional<std::size_t> {
    std::optional<std::size_t> same_obstacle;
    for (std::size_t i = 0; i < used.size(); ++i) {
      const eval::CrossingFigures& m = metrics->crossings[i];
      if (used[i] || m.obstacle != c.obstacle) continue;
      if (m.lead_step == c.lead_step) return i;
      if (!same_obstacle) same_obstacle = i;
    }
    return same_obstacle;
  };
  for (const record::Crossing& c : actor.crossings) {
    ViewFigures v{c.obstacle, c.lead_step, c.trail_step, &c, nullptr};
    if (const std::optional<std::size_t> i = find(c)) {
      used[*i] = true;
      v.measured = &metrics->crossings[*i];
    }
    views.push_back(v);
  }
  for (std::size_t i = 0; i < used.size(); ++i) {
    if (used[i]) continue;
    const eval::CrossingFigures& m = metrics->crossings[i];
    views.push_back({m.obstacle, m.lead_step, m.trail_step, nullptr, &m});
  }
  return views;
}

const record::Footstep* StepAt(const record::ActorRecord& actor, int index) {
  if (index < 0 || static_cast<std::size_t>(index) >= actor.footsteps.size()) return nullptr;
  const record::Footstep& s = actor.footsteps[static_cast<std::size_t>(index)];
  return IsFinite(s.from) && IsFinite(s.to) && std::isfinite(s.apex_m) ? &s : nullptr;
}

// The walking direction of a swing: from->to, or its landing heading when it does not move.
Vec2 SwingDirection(const record::Footstep& s) {
  const Vec2 d = s.to - s.from;
  const double length = d.norm();
  return length > 1e-9 ? Vec2(d / length) : YawToDirection(s.to_yaw);
}

// The line the view looks across: the lead swing's, its x measured from the obstacle's near edge.
struct Axis {
  Vec2 origin = Vec2::Zero();
  Vec2 dir{1.0, 0.0};
  double zero = 0.0;  // Where the near edge lies along the line from `origin`. [m]
  double Along(const Vec2& p) const { return (p - origin).dot(dir) - zero; }
};

// Where the line through `from` along `dir` cuts the footprint, in the axis' x. Nothing when it
// misses.
std::optional<world::Interval> CutOnAxis(const world::Obstacle& o, const Vec2& from,
                                         const Vec2& dir, const Axis& axis) {
  const std::optional<world::Interval> chord = world::LineChord(o, from, dir);
  if (!chord) return std::nullopt;
  const double a = axis.Along(from + chord->lo * dir), b = axis.Along(from + chord->hi * dir);
  return world::Interval{std::min(a, b), std::max(a, b)};
}

// Where a swing's line cuts `o` between lift-off and landing, in the axis' x. Nothing when it does
// not.
std::optional<world::Interval> SwingCut(const world::Obstacle& o, const record::Footstep& s,
                                        const Axis& axis) {
  const Vec2 d = s.to - s.from;
  const double length = d.norm();
  if (length < 1e-9) return std::nullopt;
  const std::optional<world::Interval> chord = world::LineChord(o, s.from, d / length);
  if (!chord || chord->hi < 0.0 || chord->lo > length) return std::nullopt;
  const double a = axis.Along(s.from + std::max(chord->lo, 0.0) * d / length);
  const double b = axis.Along(s.from + std::min(chord->hi, length) * d / length);
  return world::Interval{std::min(a, b), std::max(a, b)};
}

// Another obstacle under one of the swings (the second of two cans close together), where the lead
// swing's line cuts it, else the trail's.
struct OtherCut {
  const world::Obstacle* obstacle = nullptr;
  world::Interval cut;
};

// Everything one view draws, in metres along the axis (x) and above the ground (y).
struct SideGeometry {
  Axis axis;
  world::Interval cut;                       // The obstacle as drawn.
  bool cut_by_swing = true;                  // false: the swing lines miss it; cut at its centre.
  std::optional<world::Interval> trail_cut;  // The trail line's cut, when it differs.
  std::vector<Vec2> lead_path, trail_path;   // (x, sole height)
  std::vector<OtherCut> others;              // By obstacle id.
};

std::vector<OtherCut> OthersUnderTheSwings(const world::World& world,
                                           const world::Obstacle& crossed,
                                           const record::Footstep& lead, const record::Footstep* trail,
                                           const Axis& axis) {
  std::vector<ObstacleId> ids, near;
  for (const record::Footstep* s : {&lead, trail}) {
    if (s == nullptr) continue;
    world.QueryDisc(0.5 * (s->from + s->to), 0.5 * (s->to - s->from).norm(), near);
    ids.insert(ids.end(), near.begin(), near.end());
  }
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  std::vector<OtherCut> others;
  for (const ObstacleId id : ids) {
    if (id == crossed.id) continue;
    const world::Obstacle& o = world.obstacle(id);
    std::optional<world::Interval> cut = SwingCut(o, lead, axis);
    if (!cut && trail != nullptr) cut = SwingCut(o, *trail, axis);
    if (cut) others.push_back({&o, *cut});
  }
  return others;
}

std::vector<Vec2> FootPath(const record::Footstep& s, const Axis& axis, double crossing) {
  std::vector<double> fractions;
  for (int i = 0; i <= kPathSamples; ++i)
    fractions.push_back(static_cast<double>(i) / kPathSamples);
  for (const double f : {s.hold_begin, s.hold_end, crossing}) {
    if (std::isfinite(f) && f > 0.0 && f < 1.0) fractions.push_back(f);
  }
  std::sort(fractions.begin(), fractions.end());
  fractions.erase(std::unique(fractions.begin(), fractions.end()), fractions.end());
  std::vector<Vec2> path;
  for (const double f : fractions) {
    // The same profile the planner shaped and the animation follows.
    path.emplace_back(axis.Along(s.from + f * (s.to - s.from)), gait::SoleHeightAt(s, f));
  }
  return path;
}

SideGeometry Geometry(const world::World& world, const world::Obstacle& o,
                      const record::Footstep& lead, const record::Footstep* trail, double lead_f,
                      double trail_f) {
  SideGeometry g;
  g.axis.origin = lead.from;
  g.axis.dir = SwingDirection(lead);
  std::optional<world::Interval> cut = CutOnAxis(o, lead.from, g.axis.dir, g.axis);
  std::optional<world::Interval> trail_cut;
  if (trail != nullptr) trail_cut = CutOnAxis(o, trail->from, SwingDirection(*trail), g.axis);
  if (!cut) cut = trail_cut;
  if (!cut) {
    // Neither swing line cuts the footprint (a record that does not fit the world): the obstacle
    // as the walking direction cuts it through its centre, where it stands along the walk.
    g.cut_by_swing = false;
    cut = CutOnAxis(o, o.center, g.axis.dir, g.axis);
    if (!cut) cut = world::Interval{g.axis.Along(o.center), g.axis.Along(o.center)};
  }
  g.axis.zero = cut->lo;
  g.cut = {0.0, cut->hi - cut->lo};
  if (trail_cut && (std::abs(trail_cut->lo - cut->lo) > kCutDifferenceM ||
                    std::abs(trail_cut->hi - cut->hi) > kCutDifferenceM)) {
    g.trail_cut = world::Interval{trail_cut->lo - cut->lo, trail_cut->hi - cut->lo};
  }
  g.lead_path = FootPath(lead, g.axis, lead_f);
  if (trail != nullptr) g.trail_path = FootPath(*trail, g.axis, trail_f);
  g.others = OthersUnderTheSwings(world, o, lead, trail, g.axis);
  return g;
}

// The chart around the geometry: to scale, room for the foot bars and above the highest point.
Chart MakeSideChart(const SideGeometry& g, const body::Body& body, double height) {
  double lo = std::min(g.cut.lo, 0.0), hi = g.cut.hi, top = height;
  for (const std::vector<Vec2>* path : {&g.lead_path, &g.trail_path}) {
    for (const Vec2& p : *path) {
      lo = std::min(lo, p.x() - body.heel_behind_centre);
      hi = std::max(hi, p.x() + body.toe_ahead_of_centre);
      top = std::max(top, p.y());
    }
  }
  if (g.trail_cut) {
    lo = std::min(lo, g.trail_cut->lo);
    hi = std::max(hi, g.trail_cut->hi);
  }
  // Others under the swings are drawn up to their height, but a tall one is cut off above the
  // feet: the view is about them.
  const double others_top = top + kOthersAboveM;
  for (const OtherCut& other : g.others)
    top = std::max(top, std::min(other.obstacle->height, others_top));
  Chart c;
  c.x0 = lo - kMarginM;
  c.x1 = hi + kMarginM;
  c.y0 = 0.0;
  c.y1 = std::max(top, 0.05) + kMarginM;
  const double px_per_m = std::min(kMaxPxPerM, kMaxPlotPx / (c.x1 - c.x0));
  c.left = kLeftPx;
  c.top = kLinePx * kHeaderLines + 12.0;
  c.width = (c.x1 - c.x0) * px_per_m;
  c.height = (c.y1 - c.y0) * px_per_m;
  return c;
}

std::string Points(const std::vector<Vec2>& path, const Chart& c) {
  std::string points;
  for (const Vec2& p : path) {
    if (!points.empty()) points += ' ';
    points += Px(c.X(p.x())) + "," + Px(c.Y(p.y()));
  }
  return points;
}

// A swing's foot path, its footfalls on the ground, and the foot (heel to toe, a bar) where it
// passes over the obstacle.
void AppendSwing(std::string& out, const record::Footstep& s, const std::vector<Vec2>& path,
                 double fraction, const Axis& axis, const body::Body& body, const Chart& c,
                 const char* role) {
  out += fmt::format("<polyline class=\"{}-path\" points=\"{}\"/>\n", role, Points(path, c));
  for (const Vec2& at : {s.from, s.to}) {
    out += fmt::format("<circle class=\"sv-fall {}\" cx=\"{}\" cy=\"{}\" r=\"3.5\"/>\n", role,
                       Px(c.X(axis.Along(at))), Px(c.Y(0.0)));
  }
  if (!std::isfinite(fraction) || fraction < 0.0 || fraction > 1.0) return;
  const double x = axis.Along(s.from + fraction * (s.to - s.from));
  const double y = c.Y(gait::SoleHeightAt(s, fraction));
  out += fmt::format("<line class=\"sv-foot {}\" x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\"/>\n", role,
                     Px(c.X(x - body.heel_behind_centre)), Px(y),
                     Px(c.X(x + body.toe_ahead_of_centre)), Px(y));
}

// A figure for a table cell: "-" when its source (the record or the metrics) has none.
std::string Cell(const std::optional<double>& value, int decimals) {
  return value ? Fixed(*value, decimals) : "-";
}

// Where one swing passed over the obstacle (a fraction of the swing) and how high above it (its
// clearance), from one source.
struct Passage {
  std::optional<double> fraction;
  std::optional<double> clearance_m;
};

void AppendFactsRow(std::string& out, const char* role, int step, const Passage& planned,
                    const Passage& measured, double aim_fraction, double aim_clearance_m) {
  out += fmt::format(
      "<tr><td>{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td>"
      "<td class=\"n\">{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td>"
      "</tr>\n",
      role, step, Cell(planned.fraction, 2), Cell(measured.fraction, 2), Fixed(aim_fraction, 2),
      Cell(planned.clearance_m, 3), Cell(measured.clearance_m, 3), Fixed(aim_clearance_m, 3));
}

// The figures beside the view: where each foot passed over the obstacle and how high above it, as
// the planner recorded them and as measured from the footsteps, and the human aims.
void AppendFacts(std::string& out, const ViewFigures& v, const record::Footstep* trail,
                 const body::Body& body) {
  // Lead 80 % / trail 35 % of the swing (Sparrow et al. 1996, via the paper, section 3); toe
  // clearance 0.18 L lead, 0.15 L trail (Kuo et al. 2022, Table 1): GaitConfig's defaults.
  const gait::GaitConfig aims;
  const record::Crossing* p = v.planned;
  const eval::CrossingFigures* m = v.measured;
  out +=
      "<div><table class=\"sv-facts\"><tr><th rowspan=\"2\">swing</th><th rowspan=\"2\">step</th>"
      "<th colspan=\"3\">over it at, of the swing</th><th colspan=\"3\">clearance [m]</th></tr>\n"
      "<tr><th>planned</th><th>measured</th><th>aim</th><th>planned</th><th>measured</th>"
      "<th>aim</th></tr>\n";
  AppendFactsRow(out, "lead", v.lead_step,
                 p ? Passage{p->lead_fraction, p->lead_clearance_m} : Passage{},
                 m ? Passage{m->lead_fraction, m->lead_clearance_m} : Passage{}, aims.lead_fraction,
                 aims.lead_clearance_over_leg * body.leg_length);
  if (trail != nullptr) {
    AppendFactsRow(
        out, "trail", v.trail_step,
        p ? Passage{p->trail_fraction, p->trail_clearance_m} : Passage{},
        m && m->trail_step >= 0 ? Passage{m->trail_fraction, m->trail_clearance_m} : Passage{},
        aims.trail_fraction, aims.trail_clearance_over_leg * body.leg_length);
  } else {
    out += "<tr><td>trail</td><td colspan=\"7\">no second swing passed over it</td></tr>\n";
  }
  out += "</table>\n";
  if (m != nullptr && !m->adjusted_steps_before.empty()) {
    std::string steps;
    for (const int n : m->adjusted_steps_before) {
      steps += (steps.empty() ? "" : ", ") + std::to_string(n);
    }
    out += fmt::format(
        "<p>Steps adjusted before the lead swing (0 = the one right before it): {}.</p>\n", steps);
  }
  if (p == nullptr) out += "<p>Measured only: the planner recorded no crossing here.</p>\n";
  out += "</div>\n";
}

// The swing's line in the heading: which foot, which step, where over the obstacle and how high.
std::string SwingLine(const char* role, const record::Footstep& s, int index, double fraction,
                      double clearance) {
  return fmt::format("{} ({} foot, step {}): over it at {} of its swing, clearance {} m", role,
                     record::FootName(s.foot), index, Fixed(fraction, 2), Fixed(clearance, 3));
}

// The svg's first lines: the obstacle, its height, H/L and depth and the lead foot; then a key
// line per swing with where it passed over the obstacle and how high above it.
void AppendHeading(std::string& out, const std::string& name, const world::Obstacle& o,
                   const SideGeometry& g, const record::ActorRecord& actor, const ViewFigures& v,
                   const record::Footstep& lead, const record::Footstep* trail) {
  // The figures written are the record's, else the measured ones.
  const double lead_f = v.planned ? v.planned->lead_fraction : v.measured->lead_fraction;
  const double trail_f = v.planned ? v.planned->trail_fraction : v.measured->trail_fraction;
  const double lead_c = v.planned ? v.planned->lead_clearance_m : v.measured->lead_clearance_m;
  const double trail_c = v.planned ? v.planned->trail_clearance_m : v.measured->trail_clearance_m;
  const double leg = actor.body.leg_length;
  const std::string depth = fmt::format("{} m deep along the walk{}", Fixed(g.cut.length(), 2),
                                        g.cut_by_swing ? "" : " (not on the swing line)");
  out += fmt::format(
      "<text class=\"heading\" x=\"8\" y=\"{}\">{} · H {} m · H/L {} · {} · lead: {} foot</text>\n",
      Px(kLinePx), name, Fixed(o.height, 2), leg > 0.0 ? Fixed(o.height / leg, 2) : "-", depth,
      record::FootName(lead.foot));
  out += fmt::format(
      "<path class=\"sv-key lead\" d=\"M8 {}h22\"/><text x=\"36\" y=\"{}\">{}</text>\n",
      Px(2 * kLinePx - 4), Px(2 * kLinePx), SwingLine("lead", lead, v.lead_step, lead_f, lead_c));
  if (trail != nullptr) {
    out += fmt::format(
        "<path class=\"sv-key trail\" d=\"M8 {}h22\"/><text x=\"36\" y=\"{}\">{}</text>\n",
        Px(3 * kLinePx - 4), Px(3 * kLinePx),
        SwingLine("trail", *trail, v.trail_step, trail_f, trail_c));
  }
}

// The obstacle crossed, as the lead line cuts it (and the trail line's cut when it differs), and
// the other obstacles under the swings, named.
void AppendObstacles(std::string& out, const std::string& name, const world::Obstacle& o,
                     const SideGeometry& g, const Chart& c) {
  auto rect = [&](const char* cls, const world::Interval& cut, double height) {
    return fmt::format("<rect class=\"{}\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"", cls,
                       Px(c.X(cut.lo)), Px(c.Y(height)),
                       Px(std::max(1.0, c.X(cut.hi) - c.X(cut.lo))), Px(c.Y(0.0) - c.Y(height)));
  };
  out += fmt::format("{}><title>{}: {} m high, {} m deep</title></rect>\n",
                     rect("sv-obstacle", g.cut, o.height), name, Fixed(o.height, 2),
                     Fixed(g.cut.length(), 3));
  if (g.trail_cut) out += rect("sv-cut", *g.trail_cut, o.height) + "/>\n";
  for (const OtherCut& other : g.others) {
    const double top = std::min(other.obstacle->height, c.y1);
    const std::string other_name = Escape(other.obstacle->name);
    out += fmt::format(
        "{}><title>{}: {} m high</title></rect><text class=\"sv-other-name\" x=\"{}\" y=\"{}\" "
        "text-anchor=\"middle\">{}</text>\n",
        rect("sv-other", other.cut, top), other_name, Fixed(other.obstacle->height, 2),
        Px(c.X(other.cut.mid())), Px(c.Y(top) - 4.0), other_name);
  }
}

void AppendSideView(std::string& out, const world::World& world, const record::ActorRecord& actor,
                    const ViewFigures& v) {
  const record::Footstep* lead = StepAt(actor, v.lead_step);
  const record::Footstep* trail = StepAt(actor, v.trail_step);
  const std::string name = Escape(ObstacleName(world, v.obstacle));
  if (lead == nullptr || !v.obstacle.valid() || v.obstacle.index() >= world.obstacles().size()) {
    out += fmt::format("<p>{}: no footstep recorded for its crossing.</p>\n", name);
    return;
  }
  const world::Obstacle& o = world.obstacle(v.obstacle);
  const double lead_f = v.planned ? v.planned->lead_fraction : v.measured->lead_fraction;
  const double trail_f = v.planned ? v.planned->trail_fraction : v.measured->trail_fraction;
  const SideGeometry g = Geometry(world, o, *lead, trail, lead_f, trail_f);
  const Chart c = MakeSideChart(g, actor.body, o.height);
  const double w = c.right() + kRightPx, h = c.bottom() + kBottomPx;

  out += "<div class=\"detail\">\n";
  out += fmt::format(
      "<svg class=\"sideview\" width=\"{}\" height=\"{}\" viewBox=\"0 0 {} {}\" role=\"img\">"
      "<title>{} over {}, seen from the side</title>\n",
      Fixed(w, 0), Fixed(h, 0), Fixed(w, 0), Fixed(h, 0), Escape(actor.name), name);
  AppendHeading(out, name, o, g, actor, v, *lead, trail);
  const double x_step = NiceStep(c.x1 - c.x0, static_cast<int>(c.width / 70.0) + 1);
  const double y_step = NiceStep(c.y1 - c.y0, 5);
  AppendXAxis(out, c, x_step, TickDecimals(x_step),
              "distance along the walk from the obstacle's near edge [m]");
  AppendYAxis(out, c, y_step, TickDecimals(y_step), "sole height [m]");
  AppendObstacles(out, name, o, g, c);
  out += fmt::format("<line class=\"sv-ground\" x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\"/>\n",
                     Px(c.left), Px(c.Y(0.0)), Px(c.right()), Px(c.Y(0.0)));
  if (trail != nullptr) {
    AppendSwing(out, *trail, g.trail_path, trail_f, g.axis, actor.body, c, "trail");
  }
  AppendSwing(out, *lead, g.lead_path, lead_f, g.axis, actor.body, c, "lead");
  out += "</svg>\n";
  AppendFacts(out, v, trail, actor.body);
  out += "</div>\n";
}

}  // namespace

void AppendSideViews(std::string& out, const world::World& world, const record::RunRecord& run,
                     const eval::RunMetrics& metrics, const ReportOptions& options) {
  const std::size_t detailed = DetailedActors(run, options);
  out += "<h2>Crossings, seen from the side</h2>\n";
  out +=
      "<p class=\"caption\">Each crossing to scale (as many pixels per metre across as up): the "
      "obstacle as the lead swing's line cuts its footprint (outlined dashed: where the trail "
      "swing's line cuts it, when that differs; grey: any other obstacle under the swings), and "
      "the height of each foot's sole above the "
      "ground along its swing, against distance along the walk, by the same profile the planner "
      "shaped and the animation follows. Dots: where each foot lifted and landed; bars: the foot, "
      "heel to toe, where it passes over the obstacle. Steps are indices into trace.json's "
      "footsteps. Human aims: the lead foot over the obstacle at 80 % of its swing, the trail at "
      "35 % (Sparrow et al. 1996, via the paper, section 3); clearances 0.18 and 0.15 leg lengths "
      "(Kuo et al. 2022).</p>\n";
  if (detailed < run.actors.size()) {
    out += fmt::format("<p>Side views for the first {} of {} actors.</p>\n", detailed,
                       run.actors.size());
  }
  std::string without;
  for (std::size_t a = 0; a < detailed; ++a) {
    const record::ActorRecord& actor = run.actors[a];
    const std::vector<ViewFigures> views =
        PairCrossings(actor, eval::FindActorMetrics(metrics, a, actor.name));
    if (views.empty()) {
      without += (without.empty() ? "" : ", ") + Escape(actor.name);
      continue;
    }
    out += fmt::format("<h3>{}</h3>\n", Escape(actor.name));
    for (const ViewFigures& v : views) AppendSideView(out, world, actor, v);
  }
  if (!without.empty()) out += fmt::format("<p>No crossings: {}.</p>\n", without);
}

}  // namespace tauwalk::report::parts
