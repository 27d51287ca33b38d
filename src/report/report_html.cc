#include "tauwalk/report/report_html.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

#include "report/report_parts.h"

namespace tauwalk::report {
namespace {

using parts::CodePoints;
using parts::Escape;
using parts::Fixed;
using parts::ObstacleName;

// The map's user unit is the centimetre: every coordinate is an integer, which keeps a crowd's
// thousands of footprints small and the bytes independent of floating-point printing.
constexpr double kUnitsPerMetre = 100.0;
constexpr double kMarginM = 1.0;
// Text and strokes are sized in screen pixels, whatever the scale.
constexpr double kFontPx = 12.0;
constexpr double kLinePx = 1.0;
// A foot mark's width over its length (a shoe is about 0.38 of its length wide at the ball).
constexpr double kFootWidthOverLength = 0.38;
// Foot marks are drawn to scale, but never shorter than this on screen (a small-scale map of a
// long street would show specks). [px]
constexpr double kMinFootPx = 12.0;
// Obstacles smaller than this on screen get a ring around them so that a can is seen. [px]
constexpr double kMinObstaclePx = 6.0;
// Decision labels tried above and below their point, this many line heights apart at most.
constexpr int kLabelTries = 16;

enum class ObstacleFate { kStepOver, kWalkAround, kPlanned, kOther };

const char* FateClass(ObstacleFate fate) {
  switch (fate) {
    case ObstacleFate::kStepOver:
      return "ob step";
    case ObstacleFate::kWalkAround:
      return "ob around";
    case ObstacleFate::kPlanned:
      return "ob planned";
    case ObstacleFate::kOther:
      break;
  }
  return "ob other";
}

// World metres to map units (cm), rounded. Callers skip non-finite points.
std::int64_t Cm(double metres) { return std::llround(metres * kUnitsPerMetre); }

// The view from above: +X to the right, +Z down the page (world.h, docs/conventions.md: walking
// along +X, left is -Z, which is then up the page, on the walker's left as seen).
std::int64_t MapX(const Vec2& p) { return Cm(p.x()); }
std::int64_t MapY(const Vec2& p) { return Cm(p.y()); }

struct Box {
  double lo_x = 0.0, lo_z = 0.0, hi_x = 0.0, hi_z = 0.0;
  bool empty = true;
  void Add(const Vec2& p) {
    if (!IsFinite(p)) return;
    if (empty) {
      lo_x = hi_x = p.x();
      lo_z = hi_z = p.y();
      empty = false;
      return;
    }
    lo_x = std::min(lo_x, p.x());
    hi_x = std::max(hi_x, p.x());
    lo_z = std::min(lo_z, p.y());
    hi_z = std::max(hi_z, p.y());
  }
};

void AddActors(Box& box, const record::RunRecord& run) {
  for (const record::ActorRecord& actor : run.actors) {
    box.Add(actor.goal);
    box.Add(actor.stance_left);
    box.Add(actor.stance_right);
    for (const Vec2& corner : actor.route) box.Add(corner);
    for (const record::Footstep& step : actor.footsteps) {
      box.Add(step.from);
      box.Add(step.to);
    }
  }
}

void AddObstacle(Box& box, const world::Obstacle& o) {
  const double r = o.BoundingRadius();
  box.Add(o.center - Vec2(r, r));
  box.Add(o.center + Vec2(r, r));
}

// What the map shows: where the actors went (footsteps, routes, starts, goals) and the obstacles
// met on the way, with kContextM around it for the planned ones (buildings, walls), which are cut
// at its edge. A SteerSuite hallway is two 80 m blocks either side of a 15 m corridor: fitting the
// blocks would shrink the corridor to a line. With nothing met on the way, every obstacle.
Box MapBounds(const world::World& world, const record::RunRecord& run) {
  constexpr double kContextM = 5.0;
  Box activity, full;
  AddActors(activity, run);
  for (const world::Obstacle& o : world.obstacles()) {
    if (!o.planned) AddObstacle(activity, o);
    AddObstacle(full, o);
  }
  if (activity.empty) {
    if (full.empty) full.Add(Vec2::Zero());
    return full;
  }
  Box view = activity;
  if (!full.empty) {
    view.lo_x = std::max(activity.lo_x - kContextM, std::min(full.lo_x, activity.lo_x));
    view.lo_z = std::max(activity.lo_z - kContextM, std::min(full.lo_z, activity.lo_z));
    view.hi_x = std::min(activity.hi_x + kContextM, std::max(full.hi_x, activity.hi_x));
    view.hi_z = std::min(activity.hi_z + kContextM, std::max(full.hi_z, activity.hi_z));
  }
  return view;
}

// What the actors did with each obstacle, by obstacle index. An actor's last decision about an
// obstacle counts (a step over that found no footing becomes a walk around); a measured crossing
// is a step over whatever was decided. Stepping over shows over walking around when actors differ
// (a tall one steps over what a short one walks around); the title tells both counts.
struct Fates {
  std::vector<int> stepped;
  std::vector<int> walked;
};

Fates ObstacleFates(const world::World& world, const record::RunRecord& run,
                    const eval::RunMetrics& metrics) {
  const std::size_t n = world.obstacles().size();
  Fates fates{std::vector<int>(n, 0), std::vector<int>(n, 0)};
  std::vector<int> last(n, -1);  // Per obstacle, for the current actor: 0 step, 1 around.
  for (const record::ActorRecord& actor : run.actors) {
    std::fill(last.begin(), last.end(), -1);
    for (const record::Decision& d : actor.decisions) {
      if (!d.obstacle.valid() || d.obstacle.index() >= n) continue;
      last[d.obstacle.index()] = d.action == record::Action::kStepOver ? 0 : 1;
    }
    for (const eval::ActorMetrics& m : metrics.actors) {
      if (m.id != actor.name) continue;
      for (const eval::CrossingFigures& c : m.crossings) {
        if (c.obstacle.valid() && c.obstacle.index() < n) last[c.obstacle.index()] = 0;
      }
      break;
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (last[i] == 0) ++fates.stepped[i];
      if (last[i] == 1) ++fates.walked[i];
    }
  }
  return fates;
}

ObstacleFate FateOf(const Fates& fates, const world::Obstacle& o, std::size_t i) {
  if (fates.stepped[i] > 0) return ObstacleFate::kStepOver;
  if (fates.walked[i] > 0) return ObstacleFate::kWalkAround;
  if (o.planned) return ObstacleFate::kPlanned;
  return ObstacleFate::kOther;
}

// The map's frame: the scene's bounds with a margin, in map units, and the scale on screen.
struct Frame {
  std::int64_t x0 = 0, y0 = 0, w = 1, h = 1;  // viewBox [cm]
  double px_per_m = 1.0;
  double unit_px = 0.01;  // Screen pixels per map unit.
  // Map units per screen pixel: text and line widths are given in pixels.
  double Px(double px) const { return px / unit_px; }
};

Frame MakeFrame(const Box& box, const ReportOptions& options) {
  Frame f;
  const double lo_x = box.lo_x - kMarginM, hi_x = box.hi_x + kMarginM;
  const double lo_z = box.lo_z - kMarginM, hi_z = box.hi_z + kMarginM;
  f.x0 = Cm(lo_x);
  f.y0 = Cm(lo_z);
  f.w = std::max<std::int64_t>(1, Cm(hi_x) - f.x0);
  f.h = std::max<std::int64_t>(1, Cm(hi_z) - f.y0);
  const double span_m = static_cast<double>(std::max(f.w, f.h)) / kUnitsPerMetre;
  const double wanted = options.px_per_m > 0.0 ? options.px_per_m : 40.0;
  const double limit = options.max_map_px > 0.0 ? options.max_map_px : 1400.0;
  f.px_per_m = std::min(wanted, limit / span_m);
  f.unit_px = f.px_per_m / kUnitsPerMetre;
  return f;
}

// A decimal for an SVG attribute in map units: 2 decimals are far below a pixel.
std::string Attr(double units) { return Fixed(units, 2); }

void AppendStyle(std::string& out, const Frame& f) {
  // Inside the <svg>, so that the map is complete on its own (copied out, printed, converted).
  out += "<style>\n";
  out += fmt::format(".map text{{font:{}px sans-serif;fill:#222}}\n", Attr(f.Px(kFontPx)));
  out += fmt::format(".grid{{stroke:#e6e6e6;stroke-width:{};fill:none}}\n", Attr(f.Px(kLinePx)));
  // Each class stroked in a darker shade of its fill, so that a thin rail keeps its colour.
  out += fmt::format(".ob{{stroke-width:{}}}\n", Attr(f.Px(0.75)));
  out += ".ob.step{fill:#f39c12;stroke:#a35f00}\n.ob.around{fill:#2e86de;stroke:#134f8c}\n";
  out += ".ob.planned{fill:#c9c3ff;stroke:#6c5ce7}\n.ob.other{fill:#bdbdbd;stroke:#6b6b6b}\n";
  out += fmt::format(".ob.ring{{fill:none;stroke-width:{}}}\n", Attr(f.Px(1.5)));
  out += fmt::format(".walked{{fill:none;stroke:currentColor;stroke-width:{};opacity:.6}}\n",
                     Attr(f.Px(1)));
  out += fmt::format(
      ".route{{fill:none;stroke:currentColor;stroke-width:{};stroke-dasharray:{} {}}}\n",
      Attr(f.Px(1.5)), Attr(f.Px(6)), Attr(f.Px(4)));
  out += ".fl{fill:currentColor}\n";
  out += fmt::format(".fr{{fill:#fff;stroke:currentColor;stroke-width:{}}}\n", Attr(f.Px(kLinePx)));
  out += fmt::format(
      ".start{{fill:currentColor}}\n.goal{{fill:none;stroke:currentColor;"
      "stroke-width:{}}}\n",
      Attr(f.Px(2)));
  out += fmt::format(".decision line{{stroke:#222;stroke-width:{}}}\n", Attr(f.Px(0.75)));
  out += ".decision circle{fill:#222}\n";
  out += fmt::format(
      ".decision text{{paint-order:stroke;stroke:#fff;stroke-width:{};"
      "stroke-linejoin:round}}\n",
      Attr(f.Px(3)));
  out += fmt::format(".scale{{stroke:#222;stroke-width:{};fill:none}}\n", Attr(f.Px(2)));
  out += "</style>\n";
}

// Light lines every metre (every 5 or 10 m on large scenes), one path.
void AppendGrid(std::string& out, const Frame& f) {
  const double span_m = static_cast<double>(std::max(f.w, f.h)) / kUnitsPerMetre;
  const std::int64_t step = span_m <= 60.0 ? 100 : (span_m <= 300.0 ? 500 : 1000);
  std::string d;
  for (std::int64_t x = (f.x0 / step) * step; x <= f.x0 + f.w; x += step) {
    if (x < f.x0) continue;
    d += fmt::format("M{} {}v{}", x, f.y0, f.h);
  }
  for (std::int64_t y = (f.y0 / step) * step; y <= f.y0 + f.h; y += step) {
    if (y < f.y0) continue;
    d += fmt::format("M{} {}h{}", f.x0, y, f.w);
  }
  out += fmt::format("<path class=\"grid\" d=\"{}\"/>\n", d);
}

void AppendObstacles(std::string& out, const world::World& world, const Fates& fates,
                     const Frame& f) {
  out += "<g class=\"obstacles\">\n";
  const auto obstacles = world.obstacles();
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const world::Obstacle& o = obstacles[i];
    if (!IsFinite(o.center)) continue;
    const ObstacleFate fate = FateOf(fates, o, i);
    std::string title = fmt::format("{}: {} m high", Escape(o.name), Fixed(o.height, 2));
    if (fates.stepped[i] > 0) title += fmt::format(", stepped over by {}", fates.stepped[i]);
    if (fates.walked[i] > 0) title += fmt::format(", walked around by {}", fates.walked[i]);
    if (o.planned) title += ", planned around by the route";
    const double small_side = o.shape == scene::Shape::kCylinder
                                  ? 2.0 * o.radius
                                  : 2.0 * std::max(o.half_extents.x(), o.half_extents.y());
    if (small_side * f.px_per_m < kMinObstaclePx) {
      // A ring, so that a can on a long street can be found; the obstacle itself stays to scale.
      out += fmt::format("<circle class=\"ring {}\" cx=\"{}\" cy=\"{}\" r=\"{}\"/>\n",
                         FateClass(fate), MapX(o.center), MapY(o.center), Attr(f.Px(5)));
    }
    if (o.shape == scene::Shape::kCylinder) {
      out += fmt::format(
          "<circle class=\"{}\" cx=\"{}\" cy=\"{}\" r=\"{}\"><title>{}</title></circle>\n",
          FateClass(fate), MapX(o.center), MapY(o.center), Attr(o.radius * kUnitsPerMetre), title);
    } else {
      // The rectangle in the box's own frame, turned by the yaw: a positive yaw turns +X toward -Z,
      // which is up the page, i.e. counter-clockwise: SVG's rotate is clockwise, hence the minus.
      const double hx = o.half_extents.x() * kUnitsPerMetre;
      const double hz = o.half_extents.y() * kUnitsPerMetre;
      const double deg = RadToDeg(o.yaw);
      const std::string turn =
          std::abs(deg) < 1e-9 ? std::string() : fmt::format(" rotate({})", Fixed(-deg, 3));
      out += fmt::format(
          "<rect class=\"{}\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" "
          "transform=\"translate({} {}){}\"><title>{}</title></rect>\n",
          FateClass(fate), Attr(-hx), Attr(-hz), Attr(2 * hx), Attr(2 * hz), MapX(o.center),
          MapY(o.center), turn, title);
    }
  }
  out += "</g>\n";
}

// A relative path step "dx dy", the separator left out before a minus sign (SVG reads "29-3" as
// 29, -3): a crowd's map is mostly these.
void AppendStep(std::string& d, std::int64_t dx, std::int64_t dy, bool first) {
  if (!first && dx >= 0) d += ' ';
  d += std::to_string(dx);
  if (dy >= 0) d += ' ';
  d += std::to_string(dy);
}

// A foot-shaped mark: a pentagon from the heel to the toe tip, widest at the ball, its centre at
// the footstep's `to` (heel 0.475 F behind, toe 0.525 F ahead: docs/conventions.md). Relative
// path steps in whole centimetres keep a crowd's footprints small.
void AppendFoot(std::string& out, const record::Footstep& step, double foot_length) {
  const Vec2 forward = YawToDirection(step.to_yaw);
  const Vec2 left = LeftOf(forward);
  const double w = kFootWidthOverLength * foot_length;
  auto at = [&](double along, double side) -> Vec2 {
    return step.to + forward * (along * foot_length) + left * side;
  };
  // Heel on the left side, ball left, toe tip, ball right, heel right.
  const Vec2 points[] = {at(-0.475, 0.35 * w), at(0.25, 0.5 * w), at(0.525, 0.0),
                         at(0.25, -0.5 * w), at(-0.475, -0.35 * w)};
  std::int64_t x = MapX(points[0]), y = MapY(points[0]);
  std::string d = fmt::format("M{} {}l", x, y);
  for (std::size_t i = 1; i < std::size(points); ++i) {
    const std::int64_t nx = MapX(points[i]), ny = MapY(points[i]);
    AppendStep(d, nx - x, ny - y, i == 1);
    x = nx;
    y = ny;
  }
  out += fmt::format("<path class=\"{}\" d=\"{}z\"/>\n",
                     step.foot == record::Foot::kLeft ? "fl" : "fr", d);
}

// Draws an actor: its route, then either a mark per footstep (`footprints`) or, for the actors
// past the footprint budget, the path its feet walked as one line.
void AppendActor(std::string& out, const record::ActorRecord& actor, std::size_t index, const Frame& f,
                 bool footprints) {
  out += fmt::format("<g class=\"actor\" style=\"color:{}\"><title>{}</title>\n",
                     parts::ActorColour(index), Escape(actor.name));
  std::string points;
  for (const Vec2& corner : actor.route) {
    if (!IsFinite(corner)) continue;
    points += fmt::format("{}{},{}", points.empty() ? "" : " ", MapX(corner), MapY(corner));
  }
  out += fmt::format("<polyline class=\"route\" points=\"{}\"/>\n", points);
  if (footprints) {
    const double body_foot = actor.body.foot_length > 0.0 ? actor.body.foot_length : 0.26;
    // Enlarged to kMinFootPx, but to no more than twice the true size: on a map of a large crowd
    // a bigger mark would cover the neighbours' steps.
    const double foot = std::clamp(kMinFootPx / f.px_per_m, body_foot, 2.0 * body_foot);
    for (const record::Footstep& step : actor.footsteps) {
      if (!IsFinite(step.to) || !std::isfinite(step.to_yaw)) continue;
      AppendFoot(out, step, foot);
    }
  } else {
    // The landing points in order, from where the feet stood.
    std::string d;
    std::int64_t x = 0, y = 0;
    auto add = [&](const Vec2& p) {
      if (!IsFinite(p)) return;
      const std::int64_t nx = MapX(p), ny = MapY(p);
      if (d.empty()) {
        d = fmt::format("M{} {}l", nx, ny);
      } else if (nx != x || ny != y) {
        AppendStep(d, nx - x, ny - y, d.back() == 'l');
      } else {
        return;
      }
      x = nx;
      y = ny;
    };
    add(0.5 * (actor.stance_left + actor.stance_right));
    for (const record::Footstep& step : actor.footsteps) add(step.to);
    if (!d.empty() && d.back() != 'l') out += fmt::format("<path class=\"walked\" d=\"{}\"/>\n", d);
  }
  const Vec2 start = 0.5 * (actor.stance_left + actor.stance_right);
  if (IsFinite(start)) {
    out += fmt::format("<circle class=\"start\" cx=\"{}\" cy=\"{}\" r=\"{}\"/>\n", MapX(start),
                       MapY(start), Attr(f.Px(3)));
  }
  if (IsFinite(actor.goal)) {
    const double r = f.Px(5);
    out += fmt::format("<path class=\"goal\" d=\"M{} {}l{} {}m0 {}l{} {}\"/>\n",
                       Attr(static_cast<double>(MapX(actor.goal)) - r),
                       Attr(static_cast<double>(MapY(actor.goal)) - r), Attr(2 * r), Attr(2 * r),
                       Attr(-2 * r), Attr(-2 * r), Attr(2 * r));
  }
  out += "</g>\n";
}

// A label's box on the map, for keeping labels apart. [map units]
struct LabelBox {
  double x0, y0, x1, y1;
  bool Overlaps(const LabelBox& o) const {
    return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1;
  }
};

// Decision labels, placed beside the point they belong to: the first place, going outward above
// and below it, where the label covers no earlier label, footprint or small obstacle (a leader
// line joins them). The labelled actors are few (options.labelled_actors), so testing every box is
// cheap.
void AppendDecisions(std::string& out, const world::World& world, const record::RunRecord& run,
                     const ReportOptions& options, const Frame& f) {
  out += "<g class=\"decisions\">\n";
  const std::size_t labelled =
      std::min(run.actors.size(), static_cast<std::size_t>(std::max(0, options.labelled_actors)));
  std::vector<LabelBox> taken;
  for (std::size_t a = 0; a < labelled; ++a) {
    for (const record::Footstep& step : run.actors[a].footsteps) {
      if (!IsFinite(step.to)) continue;
      const double x = static_cast<double>(MapX(step.to)), y = static_cast<double>(MapY(step.to));
      const double r = f.Px(kMinFootPx * 0.5);
      taken.push_back({x - r, y - r, x + r, y + r});
    }
  }
  for (const world::Obstacle& o : world.obstacles()) {
    if (o.planned || !IsFinite(o.center)) continue;
    const double r = std::max(o.BoundingRadius() * kUnitsPerMetre, f.Px(5));
    const double x = static_cast<double>(MapX(o.center)), y = static_cast<double>(MapY(o.center));
    taken.push_back({x - r, y - r, x + r, y + r});
  }
  const double line = f.Px(kFontPx * 1.35);
  const double char_w = f.Px(kFontPx * 0.56);
  const double gap = f.Px(14);  // From the point to the nearest label line.
  for (std::size_t a = 0; a < labelled; ++a) {
    const record::ActorRecord& actor = run.actors[a];
    for (const record::Decision& d : actor.decisions) {
      // Where the actor was when it decided; without root keys, at the obstacle.
      Vec2 anchor = record::RootAt(actor, d.t_s).position;
      if (actor.root.empty() || !IsFinite(anchor)) {
        if (!d.obstacle.valid() || d.obstacle.index() >= world.obstacles().size()) continue;
        anchor = world.obstacle(d.obstacle).center;
      }
      if (!IsFinite(anchor)) continue;
      const std::string name = ObstacleName(world, d.obstacle);
      std::string text =
          fmt::format("{}: {}, τ {} s, H/L {}", name,
                      d.action == record::Action::kStepOver ? "step over" : "walk around",
                      Fixed(d.tau_s, 2), Fixed(d.height_over_leg, 2));
      if (run.actors.size() > 1) text = actor.name + " / " + text;
      // Code points, for the width (τ is one character of two bytes).
      const std::size_t chars = CodePoints(text);
      const double width = static_cast<double>(chars) * char_w;
      const double ax = static_cast<double>(MapX(anchor));
      const double ay = static_cast<double>(MapY(anchor));
      // Kept inside the map: a label at the right edge is moved left (the leader still meets it).
      const double right = static_cast<double>(f.x0 + f.w) - f.Px(4);
      const double tx =
          std::max(static_cast<double>(f.x0) + f.Px(4), std::min(ax - f.Px(8), right - width));
      // Baselines tried: gap above the point, gap below it, then a line further out each time.
      double ty = ay - gap;
      LabelBox box{};
      for (int i = 0; i < kLabelTries; ++i) {
        const double out_by = gap + static_cast<double>(i / 2) * line;
        const double baseline = i % 2 == 0 ? ay - out_by : ay + out_by + line * 0.75;
        const LabelBox candidate{tx, baseline - line * 0.75, tx + width, baseline + line * 0.25};
        const bool inside = candidate.y0 >= static_cast<double>(f.y0) &&
                            candidate.y1 <= static_cast<double>(f.y0 + f.h);
        const bool free =
            inside && std::none_of(taken.begin(), taken.end(),
                                   [&](const LabelBox& p) { return p.Overlaps(candidate); });
        if (i == 0 || free) {
          box = candidate;
          ty = baseline;
        }
        if (free) break;
      }
      taken.push_back(box);
      // The leader runs from the point to the label's near edge.
      const double ly = ty < ay ? ty + line * 0.25 : ty - line * 0.75;
      out += fmt::format(
          "<g class=\"decision\"><circle cx=\"{}\" cy=\"{}\" r=\"{}\"/><line x1=\"{}\" "
          "y1=\"{}\" x2=\"{}\" y2=\"{}\"/><text x=\"{}\" y=\"{}\">{}</text></g>\n",
          Attr(ax), Attr(ay), Attr(f.Px(2.5)), Attr(ax), Attr(ay), Attr(ax), Attr(ly), Attr(tx),
          Attr(ty), Escape(text));
    }
  }
  out += "</g>\n";
}

// A bar of a round length near 120 px, bottom left, with its length written over it.
void AppendScaleBar(std::string& out, const Frame& f) {
  const double target_m = 120.0 / f.px_per_m;
  double bar_m = 1.0;
  for (const double candidate : {0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0}) {
    if (candidate <= target_m) bar_m = candidate;
  }
  const double len = bar_m * kUnitsPerMetre;
  const double x = static_cast<double>(f.x0) + f.Px(12);
  const double y = static_cast<double>(f.y0 + f.h) - f.Px(12);
  const double tick = f.Px(5);
  out += fmt::format("<path class=\"scale\" d=\"M{} {}v{}h{}v{}\"/>\n", Attr(x), Attr(y - tick),
                     Attr(tick), Attr(len), Attr(-tick));
  out += fmt::format("<text x=\"{}\" y=\"{}\">{} m ({} px/m); +x right, +z down</text>\n", Attr(x),
                     Attr(y - tick - f.Px(3)), Fixed(bar_m, bar_m < 1.0 ? 1 : 0),
                     Fixed(f.px_per_m, 1));
}

// How many actors, from the first, get a mark per footstep: whole actors while the marks stay
// within options.max_footprints.
std::size_t ActorsWithFootprints(const record::RunRecord& run, const ReportOptions& options) {
  std::size_t total = 0, actors = 0;
  for (const record::ActorRecord& actor : run.actors) {
    total += actor.footsteps.size();
    if (total > static_cast<std::size_t>(std::max(0, options.max_footprints))) break;
    ++actors;
  }
  return actors;
}

std::string Map(const world::World& world, const record::RunRecord& run,
                const eval::RunMetrics& metrics, const ReportOptions& options) {
  const Frame f = MakeFrame(MapBounds(world, run), options);
  std::string out;
  out += fmt::format(
      "<svg class=\"map\" width=\"{}\" height=\"{}\" viewBox=\"{} {} {} {}\" role=\"img\">\n",
      Fixed(static_cast<double>(f.w) * f.unit_px, 0),
      Fixed(static_cast<double>(f.h) * f.unit_px, 0), f.x0, f.y0, f.w, f.h);
  AppendStyle(out, f);
  out += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"#fff\"/>\n", f.x0,
                     f.y0, f.w, f.h);
  AppendGrid(out, f);
  AppendObstacles(out, world, ObstacleFates(world, run, metrics), f);
  const std::size_t with_footprints = ActorsWithFootprints(run, options);
  for (std::size_t i = 0; i < run.actors.size(); ++i) {
    AppendActor(out, run.actors[i], i, f, i < with_footprints);
  }
  AppendDecisions(out, world, run, options, f);
  AppendScaleBar(out, f);
  out += "</svg>\n";
  return out;
}

constexpr const char* kPageStyle =
    "body{font:14px/1.4 sans-serif;margin:1.5em;color:#222;max-width:1500px}\n"
    "h1{font-size:1.5em;margin:0 0 .3em}h2{font-size:1.15em;margin:1.4em 0 .4em}\n"
    "table{border-collapse:collapse;margin:.3em 0}td,th{border:1px solid #ccc;padding:2px 8px;"
    "text-align:left;vertical-align:top}th{background:#f3f3f3}td.n{text-align:right}\n"
    ".facts span{margin-right:1.5em}.mapbox{overflow:auto;border:1px solid #ccc;max-height:90vh}\n"
    ".legend{margin:.4em 0}.legend span{display:inline-block;margin-right:1.2em}\n"
    ".sw{display:inline-block;width:14px;height:10px;border:1px solid #555;"
    "vertical-align:middle;margin-right:4px}\n"
    ".within{color:#1e8449}.outside{color:#c0392b;font-weight:bold}.na{color:#888}\n"
    "details{margin:.3em 0}summary{cursor:pointer}\n";

// The same colours as the map's style (AppendStyle).
void AppendLegend(std::string& out) {
  out += "<div class=\"legend\">";
  for (const auto& [fill, stroke, what] :
       {std::array<const char*, 3>{"#f39c12", "#a35f00", "stepped over"},
        std::array<const char*, 3>{"#2e86de", "#134f8c", "walked around"},
        std::array<const char*, 3>{"#c9c3ff", "#6c5ce7", "planned around by the route"},
        std::array<const char*, 3>{"#bdbdbd", "#6b6b6b", "untouched or other"}}) {
    out +=
        fmt::format("<span><i class=\"sw\" style=\"background:{};border-color:{}\"></i>{}</span>",
                    fill, stroke, what);
  }
  out +=
      "<span><i class=\"sw\" style=\"background:#1f5fbf;border-color:#1f5fbf;"
      "border-radius:40%\"></i>left foot (filled)</span>";
  out +=
      "<span><i class=\"sw\" style=\"background:#fff;border-color:#1f5fbf;"
      "border-radius:40%\"></i>right foot (outlined)</span>";
  out += "<span>one colour per actor: - - - its planned route, ● its start, ✕ its goal</span>";
  out += "<span>◎ a ring marks an obstacle too small to see at this scale</span>";
  out += "<span>a black dot and label: where an actor decided, about which obstacle</span>";
  out += "</div>\n";
}

void AppendActorTable(std::string& out, const record::RunRecord& run,
                      const eval::RunMetrics& metrics) {
  out +=
      "<h2>Actors</h2>\n<table><tr><th>actor</th><th>goal</th><th>time [s]</th><th>steps</th>"
      "<th>speed [m/s]</th><th>stepped over</th><th>walked around</th><th>contacts</th></tr>\n";
  for (std::size_t i = 0; i < run.actors.size(); ++i) {
    const record::ActorRecord& actor = run.actors[i];
    const eval::ActorMetrics* m = eval::FindActorMetrics(metrics, i, actor.name);
    std::string goal = actor.reached_goal ? "reached" : record::EndReasonName(actor.end_reason);
    if (!actor.reached_goal && !actor.end_detail.empty()) goal += ": " + actor.end_detail;
    out += fmt::format(
        "<tr><td>{}</td><td>{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td>"
        "<td class=\"n\">{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td>"
        "<td class=\"n\">{}</td></tr>\n",
        Escape(actor.name), Escape(goal), Fixed(actor.time_s, 2), actor.footsteps.size(),
        m != nullptr ? Fixed(m->gait.speed_mps, 2) : "-",
        m != nullptr ? std::to_string(m->step_overs) : "-",
        m != nullptr ? std::to_string(m->walk_arounds) : "-",
        m != nullptr ? std::to_string(m->contacts.size()) : "-");
  }
  out += "</table>\n";
}

void AppendSteerBench(std::string& out, const eval::SteerBenchScores& scores) {
  const eval::SteerBenchMean& m = scores.mean;
  out += "<h2>SteerBench scores (mean over actors)</h2>\n";
  out +=
      "<table><tr><th>actors</th><th>composite02</th><th>collisions</th><th>time [s]</th>"
      "<th>effort [J/kg]</th><th>length ratio</th></tr>\n";
  out += fmt::format(
      "<tr><td class=\"n\">{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td>"
      "<td class=\"n\">{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td></tr>\n</table>\n",
      m.actors, Fixed(m.composite02, 1), Fixed(m.collisions, 2), Fixed(m.time_s, 2),
      Fixed(m.effort_j_per_kg, 1), Fixed(m.length_ratio, 3));
  out += "<p>Obstacles low enough to step over are not counted as collisions.</p>\n";
}

// The cell's class: the status's name, "na" for n/a (a class holds no '/').
const char* StatusClass(eval::RealismStatus status) {
  return status == eval::RealismStatus::kNotApplicable ? "na" : eval::RealismStatusName(status);
}

void AppendRealism(std::string& out, const std::vector<eval::RealismTable>& tables,
                   const ReportOptions& options) {
  out += "<h2>Realism: measured figures against human reference ranges</h2>\n";
  const std::size_t detailed = std::min(
      tables.size(), static_cast<std::size_t>(std::max(0, options.detailed_realism_actors)));
  for (std::size_t i = 0; i < detailed; ++i) {
    const eval::RealismTable& t = tables[i];
    out += fmt::format(
        "<details{}><summary>{}: {} of {} figures within the human reference "
        "range</summary>\n",
        i == 0 ? " open" : "", Escape(t.actor), t.within, t.judged);
    out +=
        "<table><tr><th>figure</th><th>measured</th><th>human reference</th><th>status</th>"
        "<th>source</th></tr>\n";
    for (const eval::RealismRow& r : t.rows) {
      out += fmt::format(
          "<tr><td>{}</td><td class=\"n\">{}</td><td>{}</td><td class=\"{}\">{}</td><td>{}</td>"
          "</tr>\n",
          Escape(r.figure), Escape(r.measured), Escape(r.range.reference), StatusClass(r.status),
          eval::RealismStatusName(r.status), Escape(r.range.source));
    }
    out += "</table></details>\n";
  }
  if (detailed < tables.size()) {
    out +=
        fmt::format("<p>The other {} actors (full tables: <code>tauwalk realism DIR</code>):</p>\n",
                    tables.size() - detailed);
    out += "<table><tr><th>actor</th><th>within</th><th>judged</th></tr>\n";
    for (std::size_t i = detailed; i < tables.size(); ++i) {
      out += fmt::format("<tr><td>{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td></tr>\n",
                         Escape(tables[i].actor), tables[i].within, tables[i].judged);
    }
    out += "</table>\n";
  }
}

}  // namespace

std::string ReportToHtml(const world::World& world, const record::RunRecord& run,
                         const eval::RunMetrics& metrics, const eval::SteerBenchScores* steerbench,
                         const std::vector<eval::RealismTable>& realism,
                         const ReportOptions& options) {
  int reached = 0;
  double duration = 0.0;
  for (const record::ActorRecord& actor : run.actors) {
    if (actor.reached_goal) ++reached;
    if (std::isfinite(actor.time_s)) duration = std::max(duration, actor.time_s);
  }
  const std::string scene = Escape(run.scene_name.empty() ? "(unnamed)" : run.scene_name);

  std::string out;
  out += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  out += fmt::format("<title>tauwalk run: {}</title>\n", scene);
  out += fmt::format("<style>\n{}{}</style>\n</head>\n<body>\n", kPageStyle, parts::DetailStyle());
  out += fmt::format("<h1>tauwalk run: {}</h1>\n", scene);
  out += fmt::format(
      "<p class=\"facts\"><span>{} {}</span><span>{} of {} reached the goal</span><span>run {} s "
      "(step {} s)</span><span>{} obstacles</span><span>{} step-overs, {} walk-arounds, {} "
      "contacts</span></p>\n",
      run.actors.size(), run.actors.size() == 1 ? "actor" : "actors", reached, run.actors.size(),
      Fixed(duration, 2), Fixed(run.dt_s, 4), world.obstacles().size(), metrics.step_overs,
      metrics.walk_arounds, metrics.contacts);

  out += "<h2>Map, from above</h2>\n";
  AppendLegend(out);
  const std::size_t labelled =
      std::min(run.actors.size(), static_cast<std::size_t>(std::max(0, options.labelled_actors)));
  if (labelled < run.actors.size()) {
    out += fmt::format("<p>Decisions are labelled for the first {} of {} actors.</p>\n", labelled,
                       run.actors.size());
  }
  const std::size_t with_footprints = ActorsWithFootprints(run, options);
  if (with_footprints < run.actors.size()) {
    out += fmt::format(
        "<p>Footprints for the first {} of {} actors; the others show the path their feet walked "
        "(a thin line), to keep this file small.</p>\n",
        with_footprints, run.actors.size());
  }
  out += "<div class=\"mapbox\">\n";
  out += Map(world, run, metrics, options);
  out += "</div>\n";

  AppendActorTable(out, run, metrics);
  parts::AppendSideViews(out, world, run, metrics, options);
  parts::AppendTimelines(out, world, run, metrics, options);
  if (steerbench != nullptr) AppendSteerBench(out, *steerbench);
  if (!realism.empty()) AppendRealism(out, realism, options);
  out += "</body>\n</html>\n";
  return out;
}

}  // namespace tauwalk::report
