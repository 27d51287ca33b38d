#include "tauwalk/perception/perception.h"

#include <algorithm>
#include <cmath>

namespace tauwalk::perception {
namespace {

// Depths closer than this are at or under the eye: the obstacle is being passed, not approached.
constexpr double kNearClipM = 0.05;
// When an obstacle's top is within this fraction of eye height of the eye, h' vanishes and tau is
// read from the image of its base, g', instead (the same point, so the same tau).
constexpr double kFlatTopFraction = 0.05;

double DepthAlong(const Eye& eye, const Vec2& point) {
  return (point - eye.position).dot(eye.heading);
}

// The image used for tau: h' of the top, or g' of the base when the top is near eye level.
double TauImage(const Eye& eye, double depth, double top) {
  const bool flat_top = std::abs(eye.height - top) < kFlatTopFraction * eye.height;
  return (flat_top ? eye.height : eye.height - top) / depth;
}

// tau of a world point from the two eye poses, or nothing.
std::optional<double> TauOfPoint(const Eye& before, const Eye& now, const Vec2& point, double top,
                                 double dt) {
  const double z_before = DepthAlong(before, point);
  const double z_now = DepthAlong(now, point);
  if (z_before <= kNearClipM || z_now <= kNearClipM) return std::nullopt;
  return TauFromImages(TauImage(before, z_before, top), TauImage(now, z_now, top), dt);
}

}  // namespace

std::optional<Image> Project(const Eye& eye, const Vec2& point, double top) {
  const double z = DepthAlong(eye, point);
  if (z <= kNearClipM) return std::nullopt;
  return Image{(eye.height - top) / z, eye.height / z};
}

std::optional<double> TauFromImages(double image_before, double image_now, double dt) {
  // The image grows (in magnitude) only while the point is approached.
  const double growth = std::abs(image_now) - std::abs(image_before);
  if (!(dt > 0.0) || !(growth > 1e-12 * std::abs(image_now))) return std::nullopt;
  return dt * image_before / (image_now - image_before);
}

std::optional<double> Percept::distance_in_steps(double step_time_s) const {
  if (!tau_s) return std::nullopt;
  return *tau_s / step_time_s;
}

std::optional<double> Percept::depth_in_steps(double step_time_s) const {
  if (!tau_s || !tau_far_s) return std::nullopt;
  return (*tau_far_s - *tau_s) / step_time_s;
}

std::optional<Percept> PerceiveObstacle(const world::Obstacle& obstacle, const Eye& before,
                                        const Eye& now, double dt, double corridor_half_width,
                                        const PerceptionConfig& config) {
  if (world::DistanceTo(obstacle, now.position) > config.range_m) return std::nullopt;

  Percept p;
  p.obstacle = obstacle.id;
  Vec2 near_point;
  Vec2 far_point;
  const std::optional<world::Interval> strip =
      world::StripInterval(obstacle, now.position, now.heading, corridor_half_width);
  if (strip && strip->lo > kNearClipM) {
    // In the path: the points the actor is heading for, where its corridor enters and leaves the
    // footprint. Only their depth along the heading matters to the planar image.
    p.in_path = true;
    near_point = now.position + strip->lo * now.heading;
    far_point = now.position + strip->hi * now.heading;
  } else {
    // Beside the path (or being passed): the nearest point of the footprint.
    near_point = world::ClosestPoint(obstacle, now.position);
    far_point = near_point;
    const Vec2 to = near_point - now.position;
    const double distance = to.norm();
    if (distance < 1e-9) return std::nullopt;
    const double half_fov = 0.5 * DegToRad(config.field_of_view_deg);
    if (std::acos(std::clamp(to.dot(now.heading) / distance, -1.0, 1.0)) > half_fov) {
      return std::nullopt;
    }
  }
  const std::optional<Image> image = Project(now, near_point, obstacle.height);
  if (!image) return std::nullopt;
  p.near = *image;
  if (const std::optional<Image> image_before = Project(before, near_point, obstacle.height)) {
    p.near_h_rate = (image->h - image_before->h) / dt;
  }
  p.tau_s = TauOfPoint(before, now, near_point, obstacle.height, dt);
  if (p.in_path) p.tau_far_s = TauOfPoint(before, now, far_point, obstacle.height, dt);
  // H/e = 1 - h/e, and h/e = h'/g' for the top and the base at the same depth. (The paper prints
  // 1 - h' g'dot / (g' h'dot); for two points at one depth h'dot/g'dot = h'/g', which makes that
  // expression vanish, so the ratio of the images themselves is what carries H/e.)
  p.height_over_eye = 1.0 - p.near.h / p.near.g;
  // x'/g' = (x/z)/(e/z) = x/e: lateral offsets scaled by eye height.
  const world::Interval lateral = world::LateralExtent(obstacle, now.position, now.heading);
  p.lateral_min_over_eye = lateral.lo / now.height;
  p.lateral_max_over_eye = lateral.hi / now.height;
  return p;
}

void PerceiveAll(const world::World& world, const Eye& before, const Eye& now, double dt,
                 double corridor_half_width, const PerceptionConfig& config,
                 std::vector<Percept>& out, std::vector<ObstacleId>& scratch,
                 world::ObstacleSet set, double within_m) {
  out.clear();
  world.QueryDisc(now.position, within_m < 0.0 ? config.range_m : std::min(within_m, config.range_m),
                  scratch, set);
  for (const ObstacleId id : scratch) {
    if (std::optional<Percept> p =
            PerceiveObstacle(world.obstacle(id), before, now, dt, corridor_half_width, config)) {
      out.push_back(*p);
    }
  }
}

}  // namespace tauwalk::perception
