#include "tauwalk/world/obstacle.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include "tauwalk/core/assert.h"

namespace tauwalk::world {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// DESIGN.md: an obstacle is planned by default when both footprint extents are at least this.
constexpr double kPlannedMinExtent = 1.0;  // [m]

// The scene module owns scene::IsPlanned; this is the same rule, kept local so the world does not
// depend on the loader's object code.
bool DefaultPlanned(const scene::ObstacleDesc& desc) {
  if (desc.shape == scene::Shape::kCylinder) {
    return 2.0 * desc.radius >= kPlannedMinExtent;
  }
  return desc.size.x() >= kPlannedMinExtent && desc.size.y() >= kPlannedMinExtent;
}

// A non-zero direction split into its unit vector and length, so every function can work with unit
// vectors (where chords and offsets are in metres) and rescale t at the end.
struct Direction {
  Vec2 unit;
  double length;
};

Direction Normalize(const Vec2& dir) {
  TAUWALK_ASSERT(IsFinite(dir));
  const double length = dir.norm();
  TAUWALK_ASSERT(length > 0.0);
  return {dir / length, length};
}

// 2-D cross product; for unit `u` its magnitude is the distance of `w` from a line along u.
double Cross(const Vec2& u, const Vec2& w) { return u.x() * w.y() - u.y() * w.x(); }

// Intersection of two t-intervals stored as running [lo, hi]; empty when lo > hi.
void Intersect(double a, double b, Interval& acc) {
  acc.lo = std::max(acc.lo, std::min(a, b));
  acc.hi = std::min(acc.hi, std::max(a, b));
}

// Chord of the line o + t * d (d unit) through the centred axis-aligned rectangle |x| <= half.x,
// |y| <= half.y: the slab method. A zero direction component is handled separately so that a line
// running along an edge (0 * inf) is decided by the offset alone, which makes grazing exact.
std::optional<Interval> RectChord(const Vec2& o, const Vec2& d, const Vec2& half) {
  Interval acc{-kInf, kInf};
  for (int i = 0; i < 2; ++i) {
    if (d[i] == 0.0) {
      if (std::abs(o[i]) > half[i]) return std::nullopt;
      continue;
    }
    Intersect((-half[i] - o[i]) / d[i], (half[i] - o[i]) / d[i], acc);
  }
  if (acc.lo > acc.hi) return std::nullopt;
  return acc;
}

// Chord of the line o + t * d (d unit) through the disc of radius r about `c`. The discriminant is
// formed from the perpendicular offset (r^2 - lateral^2) rather than b^2 - (|w|^2 - r^2), which
// cancels badly when the line starts far from the disc.
std::optional<Interval> DiscChord(const Vec2& o, const Vec2& d, const Vec2& c, double r) {
  const Vec2 w = o - c;
  const double lateral = Cross(d, w);
  const double disc = r * r - lateral * lateral;
  if (disc < 0.0) return std::nullopt;
  const double half = std::sqrt(disc);
  const double b = d.dot(w);
  return Interval{-b - half, -b + half};
}

void Merge(const std::optional<Interval>& piece, std::optional<Interval>& acc) {
  if (!piece) return;
  if (!acc) {
    acc = piece;
    return;
  }
  acc->lo = std::min(acc->lo, piece->lo);
  acc->hi = std::max(acc->hi, piece->hi);
}

// A polygon vertex in the line's frame: t along the unit direction, s the lateral offset. [m]
struct LineFramePoint {
  double t;
  double s;
};

// A convex quadrilateral clipped by two half-planes has at most 6 vertices; 8 leaves slack.
constexpr std::size_t kMaxClipVertices = 8;
using ClipPolygon = std::array<LineFramePoint, kMaxClipVertices>;

// One Sutherland-Hodgman pass: keeps the part of the convex polygon with sign * s <= bound. A
// vertex created on the clip line gets s = sign * bound exactly, so the next pass sees it inside.
std::size_t ClipHalfPlane(const ClipPolygon& in, std::size_t n, double sign, double bound,
                          ClipPolygon& out) {
  std::size_t m = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const LineFramePoint& a = in[i];
    const LineFramePoint& b = in[(i + 1) % n];
    const bool a_in = sign * a.s <= bound;
    const bool b_in = sign * b.s <= bound;
    if (a_in) out[m++] = a;
    if (a_in != b_in) {
      // a and b lie strictly on opposite sides, so b.s != a.s.
      const double f = (sign * bound - a.s) / (b.s - a.s);
      out[m++] = {a.t + f * (b.t - a.t), sign * bound};
    }
  }
  return m;
}

}  // namespace

double Obstacle::BoundingRadius() const {
  return shape == scene::Shape::kCylinder ? radius : half_extents.norm();
}

Obstacle MakeObstacle(const scene::ObstacleDesc& desc, ObstacleId id) {
  Obstacle o;
  o.id = id;
  o.name = desc.id;
  o.shape = desc.shape;
  o.center = desc.center;
  o.height = desc.height;
  if (desc.shape == scene::Shape::kCylinder) {
    o.radius = desc.radius;
  } else {
    o.half_extents = 0.5 * desc.size;
    o.yaw = DegToRad(desc.yaw_deg);
  }
  o.planned = desc.planned.value_or(DefaultPlanned(desc));
  return o;
}

bool Contains(const Obstacle& o, const Vec2& p, double pad) {
  TAUWALK_ASSERT(pad >= 0.0);
  if (o.shape == scene::Shape::kCylinder) {
    const double r = o.radius + pad;
    return std::hypot(p.x() - o.center.x(), p.y() - o.center.y()) <= r;
  }
  // Outside excess per axis; with pad == 0 this reduces to |lx| <= hx && |lz| <= hz, the test
  // bvhcheck.py's footprint_inside makes, without any rounding from a square root.
  const Vec2 q = o.ToLocal(p).cwiseAbs();
  const double ex = std::max(0.0, q.x() - o.half_extents.x());
  const double ez = std::max(0.0, q.y() - o.half_extents.y());
  return ex * ex + ez * ez <= pad * pad;
}

double DistanceTo(const Obstacle& o, const Vec2& p) {
  if (o.shape == scene::Shape::kCylinder) {
    return std::max(0.0, std::hypot(p.x() - o.center.x(), p.y() - o.center.y()) - o.radius);
  }
  const Vec2 q = o.ToLocal(p).cwiseAbs();
  return std::hypot(std::max(0.0, q.x() - o.half_extents.x()),
                    std::max(0.0, q.y() - o.half_extents.y()));
}

Vec2 ClosestPoint(const Obstacle& o, const Vec2& p) {
  if (o.shape == scene::Shape::kCylinder) {
    const Vec2 w = p - o.center;
    const double d = std::hypot(w.x(), w.y());
    if (d <= o.radius) return p;
    return o.center + w * (o.radius / d);
  }
  const Vec2 local = o.ToLocal(p);
  const Vec2 clamped = local.cwiseMax(-o.half_extents).cwiseMin(o.half_extents);
  // Return p untouched when inside: a round trip through the box frame would move it by an ulp.
  if (clamped == local) return p;
  return o.center + RotateByYaw(clamped, o.yaw);
}

std::optional<Interval> LineChord(const Obstacle& o, const Vec2& origin, const Vec2& dir,
                                  double pad) {
  TAUWALK_ASSERT(pad >= 0.0);
  const Direction d = Normalize(dir);
  std::optional<Interval> chord;
  if (o.shape == scene::Shape::kCylinder) {
    chord = DiscChord(origin, d.unit, o.center, o.radius + pad);
  } else {
    const Vec2 lo = o.ToLocal(origin);
    const Vec2 ld = RotateByYaw(d.unit, -o.yaw);
    const Vec2& h = o.half_extents;
    if (pad == 0.0) {
      chord = RectChord(lo, ld, h);
    } else {
      // The rounded box (Minkowski sum of the box and a disc of radius pad) is the union of two
      // rectangles, each grown along one axis, and four corner discs. It is convex, so its chord
      // is the hull of the pieces' chords.
      Merge(RectChord(lo, ld, {h.x() + pad, h.y()}), chord);
      Merge(RectChord(lo, ld, {h.x(), h.y() + pad}), chord);
      for (const double sx : {-1.0, 1.0}) {
        for (const double sz : {-1.0, 1.0}) {
          Merge(DiscChord(lo, ld, Vec2(sx * h.x(), sz * h.y()), pad), chord);
        }
      }
    }
  }
  if (!chord) return std::nullopt;
  return Interval{chord->lo / d.length, chord->hi / d.length};
}

std::optional<Interval> StripInterval(const Obstacle& o, const Vec2& origin, const Vec2& dir,
                                      double half_width) {
  TAUWALK_ASSERT(half_width >= 0.0);
  const Direction d = Normalize(dir);
  const Vec2 left = LeftOf(d.unit);
  const Vec2 w = o.center - origin;
  const double tc = w.dot(d.unit);
  const double sc = w.dot(left);

  Interval result;
  if (o.shape == scene::Shape::kCylinder) {
    // The disc's slice of the strip spans lateral offsets [s_lo, s_hi]; its widest chord along the
    // line is at the offset in that range nearest the centre.
    const double s_lo = std::max(sc - o.radius, -half_width);
    const double s_hi = std::min(sc + o.radius, half_width);
    if (s_lo > s_hi) return std::nullopt;
    const double s = std::clamp(sc, s_lo, s_hi) - sc;
    const double half = std::sqrt(std::max(0.0, o.radius * o.radius - s * s));
    result = {tc - half, tc + half};
  } else {
    // The part of the box in the strip is a convex polygon whose extreme points along the line are
    // among its vertices: clip the rectangle to the strip and project what is left.
    // The box axes in the world: RotateByYaw of [1, 0] and [0, 1], with one cos/sin pair.
    const double c = std::cos(o.yaw), s = std::sin(o.yaw);
    const Vec2 axis_x(c, -s);
    const Vec2 axis_z(s, c);
    const Vec2 ex = o.half_extents.x() * axis_x;
    const Vec2 ez = o.half_extents.y() * axis_z;
    ClipPolygon poly{};
    const std::array<Vec2, 4> corners = {ex + ez, -ex + ez, -ex - ez, ex - ez};
    for (std::size_t i = 0; i < corners.size(); ++i) {
      poly[i] = {tc + corners[i].dot(d.unit), sc + corners[i].dot(left)};
    }
    ClipPolygon clipped{};
    std::size_t n = ClipHalfPlane(poly, corners.size(), 1.0, half_width, clipped);
    n = ClipHalfPlane(clipped, n, -1.0, half_width, poly);
    if (n == 0) return std::nullopt;
    result = {kInf, -kInf};
    for (std::size_t i = 0; i < n; ++i) {
      result.lo = std::min(result.lo, poly[i].t);
      result.hi = std::max(result.hi, poly[i].t);
    }
  }
  return Interval{result.lo / d.length, result.hi / d.length};
}

Interval LateralExtent(const Obstacle& o, const Vec2& origin, const Vec2& dir) {
  const Direction d = Normalize(dir);
  const Vec2 left = LeftOf(d.unit);
  const double sc = (o.center - origin).dot(left);
  double reach = o.radius;
  if (o.shape == scene::Shape::kBox) {
    // Support function of the box along `left`, taken in the box's frame.
    const Vec2 l = RotateByYaw(left, -o.yaw);
    reach = o.half_extents.x() * std::abs(l.x()) + o.half_extents.y() * std::abs(l.y());
  }
  return {sc - reach, sc + reach};
}

double DepthInside(const Obstacle& o, const Vec2& p) {
  if (o.shape == scene::Shape::kCylinder) return std::max(o.radius - (p - o.center).norm(), 0.0);
  const Vec2 local = o.ToLocal(p);
  return std::max(
      std::min(o.half_extents.x() - std::abs(local.x()), o.half_extents.y() - std::abs(local.y())),
      0.0);
}

}  // namespace tauwalk::world
