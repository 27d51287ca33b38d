#include "tauwalk/scene/builtin_scenes.h"

#include <string>
#include <utility>

namespace tauwalk::scene {
namespace {

ObstacleDesc Box(std::string id, Vec2 center, Vec2 size, double height, double yaw_deg = 0.0) {
  ObstacleDesc obstacle;
  obstacle.id = std::move(id);
  obstacle.shape = Shape::kBox;
  obstacle.center = center;
  obstacle.size = size;
  obstacle.height = height;
  obstacle.yaw_deg = yaw_deg;
  return obstacle;
}

ObstacleDesc Cylinder(std::string id, Vec2 center, double radius, double height) {
  ObstacleDesc obstacle;
  obstacle.id = std::move(id);
  obstacle.shape = Shape::kCylinder;
  obstacle.center = center;
  obstacle.radius = radius;
  obstacle.height = height;
  return obstacle;
}

// Street furniture. [m]
constexpr double kLampPostRadius = 0.08;
constexpr double kLampPostHeight = 4.5;
constexpr double kCanRadius = 0.033;  // a 330 ml drinks can
constexpr double kCanHeight = 0.12;

}  // namespace

SceneDesc StreetScene() {
  // The walker goes along z = 0 from x = 0 to x = 50. Things are met in this order: a drinks can, a
  // lamp post, a pillar box, a kerb-height planter, a second lamp post, a hose lying across the
  // pavement at an angle and a low rail. Each detour or crossing is over before the next begins,
  // and step-overs are at least eight steps apart, so that the steps adjusted for one are not
  // counted against the next. After each detour the walker heads for the goal, not back to the
  // kerb line, so the furniture further on stands where that line passes. The planned flag is left
  // to the default rule (IsPlanned): the buildings are planned, the furniture is met reactively.
  SceneDesc scene;
  scene.name = "street";
  scene.obstacles = {
      // Buildings, both sides of the pavement.
      Box("shop_north_1", {8, 6}, {14, 4}, 8), Box("shop_north_2", {26, 6.5}, {18, 5}, 12),
      Box("shop_north_3", {44, 6}, {12, 4}, 7), Box("bank_south", {9, -6}, {16, 4}, 10),
      Box("cafe_south", {28, -6}, {16, 4}, 6), Box("flats_south", {45, -6.5}, {10, 5}, 15),
      // Too tall to step over: walked around.
      Cylinder("lamp_post_1", {10, 0.1}, kLampPostRadius, kLampPostHeight),
      Cylinder("letter_box", {16, 0.2}, 0.27, 1.5),  // a pillar box
      Cylinder("lamp_post_2", {29, -0.15}, kLampPostRadius, kLampPostHeight),
      Cylinder("lamp_post_3", {20, 3.0}, kLampPostRadius, kLampPostHeight),  // beside the path
      // Low enough to step over.
      Cylinder("drinks_can", {5, 0.01}, kCanRadius, kCanHeight),
      Box("planter", {23, 0}, {0.3, 1.8}, 0.16), Box("hose", {35, 0}, {0.03, 3.0}, 0.03, 15),
      Box("low_rail", {43, 0}, {0.06, 2.4}, 0.3),
      Cylinder("drinks_can_2", {25, 1.6}, kCanRadius, kCanHeight),  // beside the path
  };
  ActorDesc walker;
  walker.id = "walker";
  walker.start = {0, 0};
  walker.goal = {50, 0};
  walker.height = 1.75;
  walker.speed = 1.35;
  scene.actors = {std::move(walker)};
  return scene;
}

}  // namespace tauwalk::scene
