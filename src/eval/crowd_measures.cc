#include "tauwalk/eval/crowd_measures.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "tauwalk/eval/trajectories.h"

namespace tauwalk::eval {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using Polygon = std::vector<Vec2>;

double Cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// The part of convex `in` where dot(q, n) <= c (Sutherland-Hodgman against one half-plane).
void ClipHalfPlane(const Polygon& in, const Vec2& n, double c, Polygon* out) {
  out->clear();
  const std::size_t count = in.size();
  for (std::size_t k = 0; k < count; ++k) {
    const Vec2& a = in[k];
    const Vec2& b = in[(k + 1) % count];
    const double da = a.dot(n) - c, db = b.dot(n) - c;
    if (da <= 0.0) out->push_back(a);
    if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0)) {
      out->push_back(a + (da / (da - db)) * (b - a));
    }
  }
}

double PolygonArea(const Polygon& p) {
  double twice = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) twice += Cross(p[k], p[(k + 1) % p.size()]);
  return 0.5 * std::abs(twice);
}

struct Rect {
  double x0, x1, z0, z1;
  explicit Rect(const scene::MeasurementArea& a)
      : x0(a.center.x() - 0.5 * a.size.x()),
        x1(a.center.x() + 0.5 * a.size.x()),
        z0(a.center.y() - 0.5 * a.size.y()),
        z1(a.center.y() + 0.5 * a.size.y()) {}
  bool Contains(const Vec2& p) const {
    return p.x() >= x0 && p.x() <= x1 && p.y() >= z0 && p.y() <= z1;
  }
  double Distance(const Vec2& p) const {
    const double dx = std::max({x0 - p.x(), 0.0, p.x() - x1});
    const double dz = std::max({z0 - p.y(), 0.0, p.y() - z1});
    return std::hypot(dx, dz);
  }
};

// The middle `share` of [first, last] (indices of a sorted list, or a time span).
std::pair<std::size_t, std::size_t> MiddleIndices(std::size_t n, double share) {
  const auto cut =
      static_cast<std::size_t>(std::floor(0.5 * (1.0 - share) * static_cast<double>(n) + 1e-9));
  return {cut, n - 1 - cut};
}

double ValidRate(double rate_hz) {
  return rate_hz > 0.0 && rate_hz <= 1000.0 ? rate_hz : kTrajectoryRateHz;
}

// The line's crossing bookkeeping over the samples.
struct LineState {
  const scene::MeasurementLine* line;
  std::vector<char> counted, counted_back;  // Per actor: already counted that way.
  std::vector<double> times;
  int back = 0;
};

void CrossLine(LineState& s, std::size_t actor, const TrajectorySample& a,
               const TrajectorySample& b) {
  const Vec2 from = s.line->from, d = s.line->to - s.line->from;
  const double sa = Cross(d, a.position - from), sb = Cross(d, b.position - from);
  const bool forward = sa > 0.0 && sb <= 0.0, back = sa < 0.0 && sb >= 0.0;
  if (!forward && !back) return;
  const double alpha = sa / (sa - sb);
  const Vec2 q = a.position + alpha * (b.position - a.position);
  const double u = (q - from).dot(d) / d.squaredNorm();
  if (u < 0.0 || u > 1.0) return;
  std::vector<char>& done = forward ? s.counted : s.counted_back;
  if (done[actor]) return;
  done[actor] = 1;
  if (forward) {
    s.times.push_back(a.t_s + alpha * (b.t_s - a.t_s));
  } else {
    ++s.back;
  }
}

LineFlow FinishLine(const LineState& s, double share) {
  LineFlow flow;
  flow.id = s.line->id;
  flow.length_m = (s.line->to - s.line->from).norm();
  flow.times_s = s.times;
  std::sort(flow.times_s.begin(), flow.times_s.end());
  flow.crossings = static_cast<int>(flow.times_s.size());
  flow.crossings_back = s.back;
  const std::size_t n = flow.times_s.size();
  flow.flow_per_s = n >= 2 ? FlowBetween(flow.times_s, 0, n - 1) : kNaN;
  flow.steady_flow_per_s = kNaN;
  flow.steady_from_s = flow.steady_to_s = kNaN;
  if (n >= 2) {
    const auto [first, last] = MiddleIndices(n, share);
    if (last > first) {
      flow.steady_flow_per_s = FlowBetween(flow.times_s, first, last);
      flow.steady_from_s = flow.times_s[first];
      flow.steady_to_s = flow.times_s[last];
    }
  }
  flow.steady_specific_flow = flow.steady_flow_per_s / flow.length_m;
  return flow;
}

struct AreaFrame {
  double t_s;
  int inside;
  AreaFigures classic, voronoi;
  LaneOrderFigures lanes;
};

// Means over the frames within [from, to]; speeds over the frames where they are known.
AreaFigures MeanOver(const std::vector<AreaFrame>& frames, double from, double to,
                     AreaFigures AreaFrame::*which, int* count) {
  AreaFigures mean;
  int n = 0, with_speed = 0;
  double speed = 0.0;
  for (const AreaFrame& f : frames) {
    if (f.t_s < from - 1e-9 || f.t_s > to + 1e-9) continue;
    const AreaFigures& x = f.*which;
    ++n;
    mean.density_per_m2 += x.density_per_m2;
    mean.specific_flow += x.specific_flow;
    if (std::isfinite(x.speed_mps)) {
      speed += x.speed_mps;
      ++with_speed;
    }
  }
  *count = n;
  if (n > 0) {
    mean.density_per_m2 /= n;
    mean.specific_flow /= n;
  }
  mean.speed_mps = with_speed > 0 ? speed / with_speed : kNaN;
  return mean;
}

AreaMeasure FinishArea(const scene::MeasurementArea& area, const std::vector<AreaFrame>& frames,
                       double share) {
  AreaMeasure m;
  m.id = area.id;
  m.area_m2 = area.size.x() * area.size.y();
  double first = kNaN, last = kNaN;
  for (const AreaFrame& f : frames) {
    if (f.inside == 0) continue;
    if (!std::isfinite(first)) first = f.t_s;
    last = f.t_s;
  }
  m.steady_from_s = m.steady_to_s = kNaN;
  m.classic.speed_mps = m.voronoi.speed_mps = kNaN;
  m.lane_order = m.lane_order_mixed = kNaN;
  if (!std::isfinite(first)) return m;
  const double cut = 0.5 * (1.0 - share) * (last - first);
  m.steady_from_s = first + cut;
  m.steady_to_s = last - cut;
  m.classic = MeanOver(frames, m.steady_from_s, m.steady_to_s, &AreaFrame::classic, &m.frames);
  m.voronoi = MeanOver(frames, m.steady_from_s, m.steady_to_s, &AreaFrame::voronoi, &m.frames);
  double order = 0.0, mixed = 0.0;
  int ordered = 0;
  for (const AreaFrame& f : frames) {
    if (f.t_s < m.steady_from_s - 1e-9 || f.t_s > m.steady_to_s + 1e-9) continue;
    if (!std::isfinite(f.lanes.order)) continue;
    order += f.lanes.order;
    mixed += f.lanes.mixed;
    ++ordered;
  }
  m.lane_order = ordered > 0 ? order / ordered : kNaN;
  m.lane_order_mixed = ordered > 0 ? mixed / ordered : kNaN;
  return m;
}

}  // namespace

double FlowBetween(std::span<const double> times, std::size_t first, std::size_t last) {
  if (last >= times.size() || last <= first) return kNaN;
  const double span = times[last] - times[first];
  return span > 0.0 ? static_cast<double>(last - first) / span : kNaN;
}

double FlowInWindow(std::span<const double> times, double from_s, double to_s) {
  if (!(to_s > from_s)) return kNaN;
  const auto n =
      std::count_if(times.begin(), times.end(), [&](double t) { return t >= from_s && t < to_s; });
  return static_cast<double>(n) / (to_s - from_s);
}

AreaFigures ClassicFigures(const scene::MeasurementArea& area, std::span<const Vec2> positions,
                           std::span<const Vec2> velocities) {
  const Rect rect(area);
  int inside = 0;
  double speed = 0.0;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    if (!rect.Contains(positions[i])) continue;
    ++inside;
    speed += velocities[i].norm();
  }
  AreaFigures f;
  f.density_per_m2 = inside / (area.size.x() * area.size.y());
  f.speed_mps = inside > 0 ? speed / inside : kNaN;
  f.specific_flow = inside > 0 ? f.density_per_m2 * f.speed_mps : 0.0;
  return f;
}

AreaFigures VoronoiFigures(const scene::MeasurementArea& area, std::span<const Vec2> positions,
                           std::span<const Vec2> velocities, const CrowdMeasureConfig& config) {
  const Rect rect(area);
  const double r = config.cutoff_radius_m > 0.0 ? config.cutoff_radius_m : 1.0;
  const int edges = std::max(3, config.cutoff_edges);
  // Only people whose cut-off polygon reaches the area own part of it; only those within 2r of
  // such a person cut its cell.
  std::vector<std::size_t> near;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    if (rect.Distance(positions[i]) <= 3.0 * r) near.push_back(i);
  }
  Polygon unit;
  for (int k = 0; k < edges; ++k) {
    const double a = 2.0 * kPi * k / edges;
    unit.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  const Vec2 normals[4] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  const double offsets[4] = {rect.x1, -rect.x0, rect.z1, -rect.z0};
  double density = 0.0, covered = 0.0, speed_area = 0.0;
  Polygon cell, scratch;
  for (const std::size_t i : near) {
    const Vec2& p = positions[i];
    if (rect.Distance(p) > r) continue;
    cell.clear();
    for (const Vec2& v : unit) cell.push_back(p + v);
    for (const std::size_t j : near) {
      const Vec2 d = positions[j] - p;
      if (j == i || d.squaredNorm() > 4.0 * r * r || d.squaredNorm() < 1e-18) continue;
      // Keep the side of the perpendicular bisector nearer p.
      ClipHalfPlane(cell, d, d.dot(p + 0.5 * d), &scratch);
      std::swap(cell, scratch);
      if (cell.empty()) break;
    }
    const double whole = PolygonArea(cell);
    if (!(whole > 0.0)) continue;
    for (int k = 0; k < 4 && !cell.empty(); ++k) {
      ClipHalfPlane(cell, normals[k], offsets[k], &scratch);
      std::swap(cell, scratch);
    }
    const double in_area = cell.empty() ? 0.0 : PolygonArea(cell);
    density += in_area / whole;
    covered += in_area;
    speed_area += in_area * velocities[i].norm();
  }
  AreaFigures f;
  f.density_per_m2 = density / (area.size.x() * area.size.y());
  f.speed_mps = covered > 0.0 ? speed_area / covered : kNaN;
  f.specific_flow = covered > 0.0 ? f.density_per_m2 * f.speed_mps : 0.0;
  return f;
}

LaneOrderFigures LaneOrder(const scene::MeasurementArea& area, std::span<const Vec2> positions,
                           std::span<const char> heads_plus_x, double band_m) {
  const Vec2 low = area.center - 0.5 * area.size;
  const int bands = std::max(1, static_cast<int>(std::ceil(area.size.y() / band_m - 1e-9)));
  std::vector<int> plus(static_cast<std::size_t>(bands), 0), minus(plus.size(), 0);
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const Vec2 p = positions[i] - low;
    if (p.x() < 0.0 || p.x() > area.size.x() || p.y() < 0.0 || p.y() > area.size.y()) continue;
    const auto band =
        static_cast<std::size_t>(std::min(bands - 1, static_cast<int>(p.y() / band_m)));
    ++(heads_plus_x[i] ? plus : minus)[band];
  }
  LaneOrderFigures f;
  int occupied = 0;
  for (std::size_t b = 0; b < plus.size(); ++b) {
    const int n = plus[b] + minus[b];
    if (n == 0) continue;
    const double order = static_cast<double>(plus[b] - minus[b]) / n;
    f.order += order * order;
    f.mixed += 1.0 / n;  // The expected square for ways drawn at random, half each.
    ++occupied;
  }
  if (occupied == 0) return {kNaN, kNaN};
  f.order /= occupied;
  f.mixed /= occupied;
  return f;
}

CrowdMeasures MeasureCrowd(const record::RunRecord& run, const scene::Measurements& measurements,
                           const CrowdMeasureConfig& config) {
  CrowdMeasures result;
  result.rate_hz = ValidRate(config.rate_hz);
  result.steady_share =
      config.steady_share > 0.0 && config.steady_share <= 1.0 ? config.steady_share : 0.8;
  const std::size_t actors = run.actors.size();
  std::vector<LineState> lines;
  for (const scene::MeasurementLine& line : measurements.lines) {
    lines.push_back({&line, std::vector<char>(actors, 0), std::vector<char>(actors, 0), {}, 0});
  }
  std::vector<std::vector<AreaFrame>> area_frames(measurements.areas.size());
  std::vector<std::optional<TrajectorySample>> previous(actors);
  std::vector<Vec2> positions, velocities;
  std::vector<char> heads_plus_x;  // Of those at `positions`.
  // Where each is going, along x: from where it stood at the start to its goal.
  std::vector<char> goes_plus_x(actors, 0);
  for (std::size_t i = 0; i < actors; ++i) {
    const record::ActorRecord& a = run.actors[i];
    goes_plus_x[i] = a.goal.x() > 0.5 * (a.stance_left.x() + a.stance_right.x()) ? 1 : 0;
  }
  const double band_m = config.lane_band_m > 0.0 ? config.lane_band_m : 0.5;
  double frame_t = kNaN;
  const auto finish_frame = [&] {
    if (!std::isfinite(frame_t)) return;
    for (std::size_t k = 0; k < measurements.areas.size(); ++k) {
      const scene::MeasurementArea& area = measurements.areas[k];
      const AreaFigures classic = ClassicFigures(area, positions, velocities);
      const int inside =
          static_cast<int>(std::lround(classic.density_per_m2 * area.size.x() * area.size.y()));
      area_frames[k].push_back({frame_t, inside, classic,
                                VoronoiFigures(area, positions, velocities, config),
                                LaneOrder(area, positions, heads_plus_x, band_m)});
    }
    positions.clear();
    velocities.clear();
    heads_plus_x.clear();
  };
  ForEachTrajectorySample(run, result.rate_hz, [&](const TrajectorySample& s) {
    if (s.t_s != frame_t) {
      finish_frame();
      frame_t = s.t_s;
    }
    if (!measurements.areas.empty()) {
      positions.push_back(s.position);
      velocities.push_back(s.velocity);
      heads_plus_x.push_back(goes_plus_x[s.actor]);
    }
    if (previous[s.actor].has_value()) {
      for (LineState& line : lines) CrossLine(line, s.actor, *previous[s.actor], s);
    }
    previous[s.actor] = s;
  });
  finish_frame();
  for (const LineState& line : lines) result.lines.push_back(FinishLine(line, result.steady_share));
  for (std::size_t k = 0; k < measurements.areas.size(); ++k) {
    result.areas.push_back(FinishArea(measurements.areas[k], area_frames[k], result.steady_share));
  }
  return result;
}

}  // namespace tauwalk::eval
