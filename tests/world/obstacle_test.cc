#include "tauwalk/world/obstacle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace tauwalk::world {
namespace {

// Round-off of a handful of flops on metre-sized numbers.
constexpr double kExactTol = 1e-12;  // [m]
// How far outside a boundary a point built by rotating a local point may land.
constexpr double kOnEdgeTol = 1e-12;  // [m]
// Brute-force samples along a line or a boundary are this far apart.
constexpr double kFineStep = 1e-4;  // [m] (0.1 mm)
// A sampled extreme is within one step of the true one; the second step absorbs the slack of
// where the sampling starts.
constexpr double kSampleTol = 2.0 * kFineStep;  // [m]
// Points of the interior sampling grid per box axis (or rings and spokes of a disc).
constexpr int kGridSamples = 100;

Obstacle Box(Vec2 center, Vec2 size, double yaw_deg, double height = 1.0) {
  scene::ObstacleDesc desc;
  desc.id = "box";
  desc.shape = scene::Shape::kBox;
  desc.center = center;
  desc.size = size;
  desc.yaw_deg = yaw_deg;
  desc.height = height;
  return MakeObstacle(desc, ObstacleId(0));
}

Obstacle Disc(Vec2 center, double radius, double height = 1.0) {
  scene::ObstacleDesc desc;
  desc.id = "disc";
  desc.shape = scene::Shape::kCylinder;
  desc.center = center;
  desc.radius = radius;
  desc.height = height;
  return MakeObstacle(desc, ObstacleId(0));
}

// /work/shared/tools/bvhcheck.py, footprint_inside / footprint_dist: into the box frame from the
// world offset (dx, dz), written out independently of RotateByYaw.
Vec2 BvhcheckLocal(const Vec2& center, double yaw_deg, const Vec2& p) {
  const double yaw = yaw_deg * kPi / 180.0;
  const double dx = p.x() - center.x(), dz = p.y() - center.y();
  return {std::cos(yaw) * dx - std::sin(yaw) * dz, std::sin(yaw) * dx + std::cos(yaw) * dz};
}

// The inverse of BvhcheckLocal: a point given in the box frame, in world coordinates.
Vec2 BvhcheckWorld(const Vec2& center, double yaw_deg, const Vec2& local) {
  const double yaw = yaw_deg * kPi / 180.0;
  const double lx = local.x(), lz = local.y();
  return center +
         Vec2(std::cos(yaw) * lx + std::sin(yaw) * lz, -std::sin(yaw) * lx + std::cos(yaw) * lz);
}

double BvhcheckDist(const Vec2& center, const Vec2& size, double yaw_deg, const Vec2& p) {
  const Vec2 l = BvhcheckLocal(center, yaw_deg, p);
  const double ex = std::max(0.0, std::abs(l.x()) - size.x() / 2);
  const double ez = std::max(0.0, std::abs(l.y()) - size.y() / 2);
  return std::hypot(ex, ez);
}

// ---------------------------------------------------------------- MakeObstacle

TEST(MakeObstacleTest, ConvertsBoxDescription) {
  scene::ObstacleDesc desc;
  desc.id = "rail";
  desc.shape = scene::Shape::kBox;
  desc.center = {14.0, 0.0};
  desc.size = {0.06, 2.0};
  desc.height = 0.3;
  desc.yaw_deg = 20.0;
  const Obstacle o = MakeObstacle(desc, ObstacleId(7));
  EXPECT_EQ(o.id, ObstacleId(7));
  EXPECT_EQ(o.name, "rail");
  EXPECT_EQ(o.shape, scene::Shape::kBox);
  EXPECT_EQ(o.center, Vec2(14.0, 0.0));
  EXPECT_EQ(o.half_extents, Vec2(0.03, 1.0));
  EXPECT_DOUBLE_EQ(o.yaw, DegToRad(20.0));
  EXPECT_EQ(o.height, 0.3);
  EXPECT_FALSE(o.planned);
  EXPECT_NEAR(o.BoundingRadius(), std::hypot(0.03, 1.0), kExactTol);
}

TEST(MakeObstacleTest, ConvertsCylinderDescriptionAndIgnoresYaw) {
  scene::ObstacleDesc desc;
  desc.id = "post";
  desc.shape = scene::Shape::kCylinder;
  desc.center = {6.0, 1.2};
  desc.radius = 0.08;
  desc.height = 3.5;
  desc.yaw_deg = 45.0;
  const Obstacle o = MakeObstacle(desc, ObstacleId(1));
  EXPECT_EQ(o.shape, scene::Shape::kCylinder);
  EXPECT_EQ(o.radius, 0.08);
  EXPECT_EQ(o.yaw, 0.0);
  EXPECT_EQ(o.half_extents, Vec2::Zero());
  EXPECT_EQ(o.BoundingRadius(), 0.08);
  EXPECT_FALSE(o.planned);
}

TEST(MakeObstacleTest, PlannedDefaultsToBothExtentsAtLeastOneMetre) {
  EXPECT_TRUE(Box({0, 0}, {12.0, 4.0}, 0).planned);
  EXPECT_TRUE(Box({0, 0}, {1.0, 1.0}, 0).planned);
  EXPECT_FALSE(Box({0, 0}, {1.0, 0.99}, 0).planned);
  EXPECT_FALSE(Box({0, 0}, {0.99, 5.0}, 0).planned);
  // A cylinder's extents are its diameter.
  EXPECT_TRUE(Disc({0, 0}, 0.5).planned);
  EXPECT_FALSE(Disc({0, 0}, 0.49).planned);
}

TEST(MakeObstacleTest, ExplicitPlannedOverridesDefault) {
  scene::ObstacleDesc desc;
  desc.id = "car";
  desc.size = {4.0, 2.0};
  desc.height = 1.5;
  desc.planned = false;
  EXPECT_FALSE(MakeObstacle(desc, ObstacleId(0)).planned);
  desc.size = {0.3, 0.3};
  desc.planned = true;
  EXPECT_TRUE(MakeObstacle(desc, ObstacleId(0)).planned);
}

// ---------------------------------------------------------------- agreement with bvhcheck.py

TEST(BoxFrameTest, ToLocalMatchesBvhcheckFormula) {
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> coord(-5.0, 5.0);
  for (const double yaw_deg : {0.0, 20.0, 30.0, 90.0, -45.0, 137.0}) {
    const Vec2 center(1.5, -2.0);
    const Obstacle o = Box(center, {2.0, 1.0}, yaw_deg);
    for (int i = 0; i < 200; ++i) {
      const Vec2 p(coord(rng), coord(rng));
      const Vec2 expected = BvhcheckLocal(center, yaw_deg, p);
      const Vec2 local = o.ToLocal(p);
      EXPECT_NEAR(local.x(), expected.x(), kExactTol) << "yaw " << yaw_deg;
      EXPECT_NEAR(local.y(), expected.y(), kExactTol) << "yaw " << yaw_deg;
    }
  }
}

TEST(BoxFrameTest, YawedBoxPointQueriesMatchBvhcheck) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coord(-3.0, 3.0);
  const Vec2 center(0.5, 0.25);
  const Vec2 size(2.0, 0.6);
  for (const double yaw_deg : {0.0, 20.0, 30.0, 90.0, -60.0}) {
    const Obstacle o = Box(center, size, yaw_deg);
    int inside = 0;
    for (int i = 0; i < 2000; ++i) {
      const Vec2 p = center + Vec2(coord(rng), coord(rng));
      const Vec2 l = BvhcheckLocal(center, yaw_deg, p);
      const double margin =
          std::max(std::abs(l.x()) - size.x() / 2, std::abs(l.y()) - size.y() / 2);
      if (std::abs(margin) < kOnEdgeTol) continue;  // too close to call either way
      EXPECT_EQ(Contains(o, p), margin <= 0.0) << "yaw " << yaw_deg;
      EXPECT_NEAR(DistanceTo(o, p), BvhcheckDist(center, size, yaw_deg, p), kExactTol);
      const Vec2 closest = ClosestPoint(o, p);
      if (margin <= 0.0) {
        EXPECT_EQ(closest, p);  // bit for bit, not a round trip through the box frame
      } else {
        EXPECT_NEAR((closest - p).norm(), DistanceTo(o, p), kExactTol);
        EXPECT_TRUE(Contains(o, closest, kOnEdgeTol));
      }
      inside += margin <= 0.0;
    }
    EXPECT_GT(inside, 50);
  }
}

TEST(BoxFrameTest, YawTurnsLocalXTowardMinusZ) {
  // A 2 x 0.2 box yawed by +90 degrees lies along the world z axis (its local +x points to -z).
  const Obstacle o = Box({0, 0}, {2.0, 0.2}, 90.0);
  EXPECT_TRUE(Contains(o, {0.0, -0.9}));
  EXPECT_TRUE(Contains(o, {0.0, 0.9}));
  EXPECT_FALSE(Contains(o, {0.9, 0.0}));
  EXPECT_NEAR(o.ToLocal({0.0, -1.0}).x(), 1.0, kExactTol);
}

// ---------------------------------------------------------------- boxes: point queries

TEST(BoxPointTest, AxisAlignedBoundaryIsInsideExactly) {
  const Obstacle o = Box({2.0, 3.0}, {2.0, 1.0}, 0.0);
  EXPECT_TRUE(Contains(o, {3.0, 3.0}));  // edge midpoint
  EXPECT_TRUE(Contains(o, {3.0, 3.5}));  // corner
  EXPECT_TRUE(Contains(o, {1.0, 2.5}));  // opposite corner
  EXPECT_EQ(DistanceTo(o, {3.0, 3.5}), 0.0);
  EXPECT_FALSE(Contains(o, {std::nextafter(3.0, 4.0), 3.0}));
  EXPECT_EQ(ClosestPoint(o, {3.0, 3.5}), Vec2(3.0, 3.5));
}

class YawedBoxTest : public testing::TestWithParam<double> {
 protected:
  const Vec2 center_{2.0, 3.0};
  const Vec2 half_{1.0, 0.5};
  Obstacle box_ = Box(center_, 2.0 * half_, GetParam());
  // A point given in the box frame, in world coordinates.
  Vec2 At(double lx, double lz) const { return BvhcheckWorld(center_, GetParam(), {lx, lz}); }
};

TEST_P(YawedBoxTest, ContainsInteriorEdgesAndCorners) {
  const double hx = half_.x(), hz = half_.y();
  EXPECT_TRUE(Contains(box_, center_));
  EXPECT_TRUE(Contains(box_, At(0.9 * hx, -0.9 * hz)));
  for (const double sx : {-1.0, 1.0}) {
    for (const double sz : {-1.0, 1.0}) {
      EXPECT_TRUE(Contains(box_, At(sx * hx, sz * hz), kOnEdgeTol));        // corner
      EXPECT_TRUE(Contains(box_, At(sx * hx, 0.3 * sz * hz), kOnEdgeTol));  // on an x edge
      EXPECT_TRUE(Contains(box_, At(0.3 * sx * hx, sz * hz), kOnEdgeTol));  // on a z edge
      EXPECT_FALSE(Contains(box_, At(sx * (hx + 1e-3), 0.0)));
      EXPECT_FALSE(Contains(box_, At(0.0, sz * (hz + 1e-3))));
      EXPECT_FALSE(Contains(box_, At(sx * (hx + 1e-3), sz * (hz + 1e-3))));
    }
  }
}

TEST_P(YawedBoxTest, DistanceIsZeroInsideAndEuclideanOutside) {
  const double hx = half_.x(), hz = half_.y();
  EXPECT_EQ(DistanceTo(box_, center_), 0.0);
  EXPECT_EQ(DistanceTo(box_, At(0.5 * hx, 0.5 * hz)), 0.0);
  EXPECT_NEAR(DistanceTo(box_, At(hx, 0.2)), 0.0, kOnEdgeTol);
  EXPECT_NEAR(DistanceTo(box_, At(hx + 0.3, 0.2)), 0.3, kExactTol);        // beside an x edge
  EXPECT_NEAR(DistanceTo(box_, At(-0.4, -hz - 0.25)), 0.25, kExactTol);    // beside a z edge
  EXPECT_NEAR(DistanceTo(box_, At(-hx - 0.3, hz + 0.4)), 0.5, kExactTol);  // off a corner
}

TEST_P(YawedBoxTest, ClosestPointIsOnTheFootprint) {
  const double hx = half_.x(), hz = half_.y();
  const Vec2 inside = At(0.3, -0.2);
  EXPECT_EQ(ClosestPoint(box_, inside), inside);
  const auto expect_near = [](const Vec2& a, const Vec2& b) {
    EXPECT_NEAR((a - b).norm(), 0.0, kExactTol) << a.transpose() << " vs " << b.transpose();
  };
  expect_near(ClosestPoint(box_, At(hx + 0.3, 0.2)), At(hx, 0.2));
  expect_near(ClosestPoint(box_, At(-0.4, -hz - 0.25)), At(-0.4, -hz));
  expect_near(ClosestPoint(box_, At(-hx - 0.3, hz + 0.4)), At(-hx, hz));
  expect_near(ClosestPoint(box_, At(hx + 2.0, -hz - 0.1)), At(hx, -hz));
  // Its distance is the distance.
  const Vec2 p = At(hx + 0.7, hz + 0.1);
  EXPECT_NEAR((ClosestPoint(box_, p) - p).norm(), DistanceTo(box_, p), kExactTol);
}

TEST_P(YawedBoxTest, PaddedBoxIsRoundedRectangle) {
  const double hx = half_.x(), hz = half_.y();
  const double pad = 0.2;
  EXPECT_TRUE(Contains(box_, At(hx + 0.99 * pad, 0.0), pad));
  EXPECT_FALSE(Contains(box_, At(hx + 1.01 * pad, 0.0), pad));
  // Diagonally off a corner the grown footprint is round, not square.
  const double d = pad / std::sqrt(2.0);
  EXPECT_TRUE(Contains(box_, At(hx + 0.99 * d, hz + 0.99 * d), pad));
  EXPECT_FALSE(Contains(box_, At(hx + 1.01 * d, hz + 1.01 * d), pad));
  EXPECT_FALSE(Contains(box_, At(hx + 0.9 * pad, hz + 0.9 * pad), pad));
}

INSTANTIATE_TEST_SUITE_P(Yaws, YawedBoxTest, testing::Values(0.0, 30.0, 90.0),
                         [](const testing::TestParamInfo<double>& param_info) {
                           return "Yaw" + std::to_string(int(param_info.param));
                         });

// ---------------------------------------------------------------- discs: point queries

TEST(DiscPointTest, ContainsDistanceAndClosestPoint) {
  const Obstacle o = Disc({1.0, 2.0}, 0.5);
  EXPECT_TRUE(Contains(o, {1.0, 2.0}));
  EXPECT_TRUE(Contains(o, {1.5, 2.0}));                 // on the rim
  EXPECT_TRUE(Contains(o, {1.0, 1.5}));                 // on the rim
  EXPECT_FALSE(Contains(o, {1.0 + 0.36, 2.0 + 0.36}));  // in the bounding square, not the disc
  EXPECT_TRUE(Contains(o, {1.0 + 0.36, 2.0 + 0.36}, 0.01));
  EXPECT_FALSE(Contains(o, {1.6, 2.0}, 0.09));
  EXPECT_TRUE(Contains(o, {1.6, 2.0}, 0.11));

  EXPECT_EQ(DistanceTo(o, {1.2, 2.1}), 0.0);
  EXPECT_NEAR(DistanceTo(o, {1.0 + 3.0, 2.0 + 4.0}), 4.5, kExactTol);
  EXPECT_EQ(ClosestPoint(o, {1.2, 2.1}), Vec2(1.2, 2.1));
  const Vec2 c = ClosestPoint(o, {1.0 + 3.0, 2.0 + 4.0});
  EXPECT_NEAR(c.x(), 1.0 + 0.3, kExactTol);
  EXPECT_NEAR(c.y(), 2.0 + 0.4, kExactTol);
}

// ---------------------------------------------------------------- LineChord

// The first and last t, at kFineStep spacing over [t0, t1], where `inside` holds.
template <typename Inside>
std::optional<Interval> SampleChord(const Vec2& origin, const Vec2& dir, double t0, double t1,
                                    Inside inside) {
  std::optional<Interval> chord;
  const int steps = int(std::ceil((t1 - t0) / kFineStep));
  for (int i = 0; i <= steps; ++i) {
    const double t = t0 + i * kFineStep;
    if (!inside(origin + t * dir)) continue;
    if (!chord) chord = Interval{t, t};
    chord->hi = t;
  }
  return chord;
}

TEST(LineChordTest, AngledLineThroughYawedBoxMatchesSampling) {
  const Obstacle o = Box({4.0, 1.0}, {2.0, 0.8}, 30.0);
  int hits = 0;
  for (const double line_deg : {0.0, 20.0, -35.0, 80.0}) {
    const Vec2 dir = YawToDirection(DegToRad(line_deg));
    for (const double offset : {-0.6, -0.1, 0.0, 0.3}) {
      const Vec2 origin = o.center - 3.0 * dir + offset * LeftOf(dir);
      for (const double pad : {0.0, 0.25}) {
        const auto exact = LineChord(o, origin, dir, pad);
        // DistanceTo, not Contains, as the oracle for the grown footprint.
        const auto sampled = SampleChord(origin, dir, -1.0, 5.0, [&](const Vec2& p) {
          return pad == 0.0 ? Contains(o, p) : DistanceTo(o, p) <= pad;
        });
        ASSERT_EQ(exact.has_value(), sampled.has_value())
            << "line " << line_deg << " offset " << offset << " pad " << pad;
        if (!exact) continue;
        ++hits;
        EXPECT_NEAR(exact->lo, sampled->lo, kSampleTol);
        EXPECT_NEAR(exact->hi, sampled->hi, kSampleTol);
        EXPECT_LE(exact->lo, sampled->lo + kExactTol);  // samples lie inside the exact chord
        EXPECT_GE(exact->hi, sampled->hi - kExactTol);
      }
    }
  }
  EXPECT_GT(hits, 20);
}

TEST(LineChordTest, BehindTheOriginGivesNegativeT) {
  const Obstacle o = Box({0.0, 0.0}, {2.0, 1.0}, 0.0);
  const auto chord = LineChord(o, {5.0, 0.2}, {1.0, 0.0});
  ASSERT_TRUE(chord);
  EXPECT_NEAR(chord->lo, -6.0, kExactTol);
  EXPECT_NEAR(chord->hi, -4.0, kExactTol);
  EXPECT_NEAR(chord->length(), 2.0, kExactTol);
  EXPECT_NEAR(chord->mid(), -5.0, kExactTol);
}

TEST(LineChordTest, MissingLineGivesNothing) {
  const Obstacle box = Box({0.0, 0.0}, {2.0, 1.0}, 30.0);
  EXPECT_FALSE(LineChord(box, {-5.0, 3.0}, {1.0, 0.0}));
  EXPECT_FALSE(LineChord(box, {-5.0, 3.0}, {1.0, 0.0}, 0.5));
  const Obstacle disc = Disc({0.0, 0.0}, 0.5);
  EXPECT_FALSE(LineChord(disc, {-5.0, 0.51}, {1.0, 0.0}));
  EXPECT_FALSE(LineChord(disc, {-5.0, 0.61}, {1.0, 0.0}, 0.1));
}

TEST(LineChordTest, GrazingLinesTouchTheBoundary) {
  const Obstacle o = Box({0.0, 0.0}, {2.0, 1.0}, 0.0);
  // Along an edge: the whole edge.
  const auto edge = LineChord(o, {-5.0, 0.5}, {1.0, 0.0});
  ASSERT_TRUE(edge);
  EXPECT_NEAR(edge->lo, 4.0, kExactTol);
  EXPECT_NEAR(edge->hi, 6.0, kExactTol);
  EXPECT_FALSE(LineChord(o, {-5.0, std::nextafter(0.5, 1.0)}, {1.0, 0.0}));
  // Through a corner only: a zero-length chord at the corner.
  const auto corner = LineChord(o, {1.0, 0.5}, {1.0, -1.0});
  ASSERT_TRUE(corner);
  EXPECT_NEAR(corner->lo, 0.0, kExactTol);
  EXPECT_NEAR(corner->hi, 0.0, kExactTol);
  // A padded box touched at distance pad from its edge.
  const auto padded = LineChord(o, {-5.0, 0.75}, {1.0, 0.0}, 0.25);
  ASSERT_TRUE(padded);
  EXPECT_NEAR(padded->lo, 4.0, kExactTol);
  EXPECT_NEAR(padded->hi, 6.0, kExactTol);
}

TEST(LineChordTest, PaddedBoxCornersAreRound) {
  const Obstacle o = Box({0.0, 0.0}, {2.0, 1.0}, 0.0);
  const double pad = 0.4;
  // A line above the box, inside the pad: it cuts the two corner discs.
  const double z = 0.5 + 0.5 * pad;
  const double half = 1.0 + std::sqrt(pad * pad - 0.25 * pad * pad);
  const auto chord = LineChord(o, {-5.0, z}, {1.0, 0.0}, pad);
  ASSERT_TRUE(chord);
  EXPECT_NEAR(chord->lo, 5.0 - half, kExactTol);
  EXPECT_NEAR(chord->hi, 5.0 + half, kExactTol);
}

TEST(LineChordTest, Discs) {
  const Obstacle o = Disc({3.0, -1.0}, 0.5);
  const Vec2 dir(1.0, 0.0);
  const auto through = LineChord(o, {0.0, -1.0}, dir);
  ASSERT_TRUE(through);
  EXPECT_NEAR(through->lo, 2.5, kExactTol);
  EXPECT_NEAR(through->hi, 3.5, kExactTol);
  const auto offset = LineChord(o, {0.0, -1.3}, dir);
  ASSERT_TRUE(offset);
  EXPECT_NEAR(offset->length(), 2.0 * std::sqrt(0.25 - 0.09), kExactTol);
  EXPECT_NEAR(offset->mid(), 3.0, kExactTol);
  const auto padded = LineChord(o, {0.0, -1.3}, dir, 0.1);
  ASSERT_TRUE(padded);
  EXPECT_NEAR(padded->length(), 2.0 * std::sqrt(0.36 - 0.09), kExactTol);
  const auto tangent = LineChord(o, {0.0, -0.5}, dir);
  ASSERT_TRUE(tangent);
  EXPECT_NEAR(tangent->length(), 0.0, kExactTol);
  // At an angle, against sampling.
  const Vec2 slanted = YawToDirection(DegToRad(-25.0));
  const Vec2 origin(1.0, -1.4);
  const auto exact = LineChord(o, origin, slanted);
  const auto sampled =
      SampleChord(origin, slanted, -1.0, 5.0, [&](const Vec2& p) { return Contains(o, p); });
  ASSERT_TRUE(exact && sampled);
  EXPECT_NEAR(exact->lo, sampled->lo, kSampleTol);
  EXPECT_NEAR(exact->hi, sampled->hi, kSampleTol);
}

TEST(LineChordTest, TIsInUnitsOfDir) {
  const Obstacle o = Box({4.0, 1.0}, {2.0, 0.8}, 30.0);
  const Vec2 dir = YawToDirection(DegToRad(10.0));
  const Vec2 origin = o.center - 3.0 * dir;
  const auto unit = LineChord(o, origin, dir);
  const auto doubled = LineChord(o, origin, 2.0 * dir);
  ASSERT_TRUE(unit && doubled);
  EXPECT_NEAR(doubled->lo, 0.5 * unit->lo, kExactTol);
  EXPECT_NEAR(doubled->hi, 0.5 * unit->hi, kExactTol);
}

// ---------------------------------------------------------------- StripInterval

// Brute force: sample the footprint densely (an interior grid, its boundary at kFineStep, and the
// strip's edge and centre lines at kFineStep where they run inside it), keep the samples within the
// strip and take the extremes of t. Every sample lies in the true set, so the result is inside the
// exact interval and, the extremes being on the sampled lines, within one step of it.
std::optional<Interval> BruteStrip(const Obstacle& o, const Vec2& origin, const Vec2& dir,
                                   double half_width) {
  const Vec2 left = LeftOf(dir);
  std::optional<Interval> result;
  const auto consider = [&](const Vec2& p) {
    const Vec2 w = p - origin;
    if (std::abs(w.dot(left)) > half_width + kOnEdgeTol) return;
    const double t = w.dot(dir);
    if (!result) result = Interval{t, t};
    result->lo = std::min(result->lo, t);
    result->hi = std::max(result->hi, t);
  };
  const double yaw_deg = RadToDeg(o.yaw);
  if (o.shape == scene::Shape::kBox) {
    const Vec2 h = o.half_extents;
    const auto at = [&](double lx, double lz) {
      return BvhcheckWorld(o.center, yaw_deg, {lx, lz});
    };
    for (int i = 0; i <= kGridSamples; ++i) {
      for (int j = 0; j <= kGridSamples; ++j) {
        consider(
            at(-h.x() + 2.0 * h.x() * i / kGridSamples, -h.y() + 2.0 * h.y() * j / kGridSamples));
      }
    }
    const int nx = int(std::ceil(2.0 * h.x() / kFineStep));
    const int nz = int(std::ceil(2.0 * h.y() / kFineStep));
    for (const double s : {-1.0, 1.0}) {
      for (int i = 0; i <= nx; ++i) consider(at(-h.x() + 2.0 * h.x() * i / nx, s * h.y()));
      for (int j = 0; j <= nz; ++j) consider(at(s * h.x(), -h.y() + 2.0 * h.y() * j / nz));
    }
  } else {
    const double r = o.radius;
    for (int i = 1; i <= kGridSamples; ++i) {
      for (int j = 0; j < kGridSamples; ++j) {
        const double a = 2.0 * kPi * j / kGridSamples;
        consider(o.center + (r * i / kGridSamples) * Vec2(std::cos(a), std::sin(a)));
      }
    }
    consider(o.center);
    const int n = int(std::ceil(2.0 * kPi * r / kFineStep));
    for (int j = 0; j < n; ++j) {
      const double a = 2.0 * kPi * j / n;
      consider(o.center + r * Vec2(std::cos(a), std::sin(a)));
    }
  }
  const double tc = (o.center - origin).dot(dir);
  const double reach = o.BoundingRadius();
  const int n = int(std::ceil((2.0 * reach + 0.2) / kFineStep));
  for (const double s : {-half_width, 0.0, half_width}) {
    for (int i = 0; i <= n; ++i) {
      const Vec2 p = origin + (tc - reach - 0.1 + i * kFineStep) * dir + s * left;
      if (Contains(o, p, kOnEdgeTol)) consider(p);
    }
  }
  return result;
}

struct StripCase {
  Obstacle obstacle;
  Vec2 origin;
  Vec2 dir;
  double half_width;
};

// Lines across the footprint at several lateral positions, among them strips that only clip a
// corner (or the rim) by a few centimetres on either side, and strips that miss.
std::vector<StripCase> StripCases(const Obstacle& o) {
  std::vector<StripCase> cases;
  for (const double line_deg : {0.0, 25.0, -70.0}) {
    const Vec2 dir = YawToDirection(DegToRad(line_deg));
    for (const double half_width : {0.0, 0.05, 0.4}) {
      const Vec2 base = o.center - 2.0 * dir;
      const Interval extent = LateralExtent(o, base, dir);
      // A line at lateral offset `s` from base sees the footprint at offsets extent - s.
      for (const double s : {0.0, 0.2, extent.hi + half_width - 0.03, extent.lo - half_width + 0.03,
                             extent.hi + half_width + 0.03}) {
        cases.push_back({o, base + s * LeftOf(dir), dir, half_width});
      }
    }
  }
  return cases;
}

void ExpectStripMatchesBruteForce(const std::vector<StripCase>& cases) {
  for (const StripCase& c : cases) {
    const auto exact = StripInterval(c.obstacle, c.origin, c.dir, c.half_width);
    const auto brute = BruteStrip(c.obstacle, c.origin, c.dir, c.half_width);
    const Interval lateral = LateralExtent(c.obstacle, c.origin, c.dir);
    const bool overlaps = lateral.lo <= c.half_width && lateral.hi >= -c.half_width;
    SCOPED_TRACE(testing::Message()
                 << "yaw " << RadToDeg(c.obstacle.yaw) << " dir " << c.dir.transpose() << " origin "
                 << c.origin.transpose() << " half_width " << c.half_width);
    ASSERT_EQ(exact.has_value(), overlaps);
    ASSERT_EQ(brute.has_value(), overlaps);
    if (!exact) continue;
    EXPECT_LE(exact->lo, brute->lo + kExactTol);
    EXPECT_GE(exact->hi, brute->hi - kExactTol);
    EXPECT_NEAR(exact->lo, brute->lo, kSampleTol);
    EXPECT_NEAR(exact->hi, brute->hi, kSampleTol);
  }
}

TEST(StripIntervalTest, BoxesMatchBruteForce) {
  for (const double yaw_deg : {0.0, 20.0, 30.0, 90.0, 135.0}) {
    ExpectStripMatchesBruteForce(StripCases(Box({3.0, -1.0}, {2.0, 1.0}, yaw_deg)));
    ExpectStripMatchesBruteForce(StripCases(Box({-2.0, 4.0}, {0.06, 2.0}, yaw_deg)));  // a rail
  }
}

TEST(StripIntervalTest, DiscsMatchBruteForce) {
  ExpectStripMatchesBruteForce(StripCases(Disc({1.0, 2.0}, 0.5)));
  ExpectStripMatchesBruteForce(StripCases(Disc({-3.0, 0.0}, 0.035)));  // a can
}

TEST(StripIntervalTest, ZeroWidthStripIsTheLineChord) {
  const Obstacle o = Box({4.0, 1.0}, {2.0, 0.8}, 30.0);
  const Vec2 dir = YawToDirection(DegToRad(15.0));
  const Vec2 origin = o.center - 3.0 * dir + 0.1 * LeftOf(dir);
  const auto strip = StripInterval(o, origin, dir, 0.0);
  const auto chord = LineChord(o, origin, dir);
  ASSERT_TRUE(strip && chord);
  EXPECT_NEAR(strip->lo, chord->lo, kExactTol);
  EXPECT_NEAR(strip->hi, chord->hi, kExactTol);
}

TEST(StripIntervalTest, WideStripHoldsTheWholeFootprint) {
  // Axis-aligned box, strip along +x wider than the box: the box's own x range.
  const Obstacle o = Box({4.0, 1.0}, {2.0, 0.8}, 0.0);
  const auto strip = StripInterval(o, {0.0, 0.0}, {1.0, 0.0}, 5.0);
  ASSERT_TRUE(strip);
  EXPECT_NEAR(strip->lo, 3.0, kExactTol);
  EXPECT_NEAR(strip->hi, 5.0, kExactTol);
  // A disc seen by a strip that holds its centre: its full diameter.
  const auto disc = StripInterval(Disc({2.0, 0.3}, 0.5), {0.0, 0.0}, {1.0, 0.0}, 0.4);
  ASSERT_TRUE(disc);
  EXPECT_NEAR(disc->lo, 1.5, kExactTol);
  EXPECT_NEAR(disc->hi, 2.5, kExactTol);
}

// ---------------------------------------------------------------- LateralExtent

TEST(LateralExtentTest, LeftOfTheWalkingDirectionIsPositive) {
  // Walking along +x, left is -z.
  const Vec2 origin(0.0, 0.0), dir(1.0, 0.0);
  const Interval disc = LateralExtent(Disc({5.0, -2.0}, 0.5), origin, dir);
  EXPECT_NEAR(disc.lo, 1.5, kExactTol);
  EXPECT_NEAR(disc.hi, 2.5, kExactTol);
  const Interval box = LateralExtent(Box({5.0, 2.0}, {2.0, 1.0}, 0.0), origin, dir);
  EXPECT_NEAR(box.lo, -2.5, kExactTol);
  EXPECT_NEAR(box.hi, -1.5, kExactTol);
}

TEST(LateralExtentTest, YawedBoxMatchesItsCorners) {
  const Vec2 center(3.0, -1.0), size(2.0, 1.0);
  for (const double yaw_deg : {0.0, 30.0, 90.0, 200.0}) {
    const Obstacle o = Box(center, size, yaw_deg);
    for (const double line_deg : {0.0, 45.0, -100.0}) {
      const Vec2 dir = YawToDirection(DegToRad(line_deg));
      const Vec2 origin(-1.0, 0.5);
      double lo = 1e9, hi = -1e9;
      for (const double sx : {-0.5, 0.5}) {
        for (const double sz : {-0.5, 0.5}) {
          const Vec2 corner = BvhcheckWorld(center, yaw_deg, {sx * size.x(), sz * size.y()});
          const double s = (corner - origin).dot(LeftOf(dir));
          lo = std::min(lo, s);
          hi = std::max(hi, s);
        }
      }
      const Interval e = LateralExtent(o, origin, dir);
      EXPECT_NEAR(e.lo, lo, kExactTol) << "yaw " << yaw_deg << " line " << line_deg;
      EXPECT_NEAR(e.hi, hi, kExactTol) << "yaw " << yaw_deg << " line " << line_deg;
    }
  }
}

}  // namespace
}  // namespace tauwalk::world
