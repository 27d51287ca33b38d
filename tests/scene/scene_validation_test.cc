// ValidateScene on scenes built in code: the same rules as for files, with JSON-pointer paths.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "scene/scene_test_util.h"
#include "tauwalk/scene/scene_loader.h"

namespace tauwalk::scene {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

SceneDesc SmallScene() {
  SceneDesc scene;
  scene.name = "small";
  ObstacleDesc shop;
  shop.id = "shop";
  shop.shape = Shape::kBox;
  shop.center = {10, 6};
  shop.size = {12, 4};
  shop.height = 6;
  ObstacleDesc post;
  post.id = "post";
  post.shape = Shape::kCylinder;
  post.center = {6, 1.2};
  post.radius = 0.08;
  post.height = 3.5;
  ObstacleDesc can = post;
  can.id = "can";
  can.center = {9, 0.1};
  can.radius = 0.035;
  can.height = 0.12;
  scene.obstacles = {shop, post, can};
  ActorDesc walker;
  walker.id = "walker";
  walker.start = {0, 0};
  walker.goal = {25, 0};
  scene.actors = {walker};
  return scene;
}

void ExpectOneError(const SceneDesc& scene, ErrorCode code, const std::string& path,
                    const std::string& fragment) {
  const Status status = ValidateScene(scene, "built.json");
  ASSERT_FALSE(status.ok());
  ASSERT_EQ(status.errors().size(), 1u) << test_support::Describe(status.errors());
  const Error& error = status.errors()[0];
  EXPECT_EQ(error.code, code);
  EXPECT_EQ(error.file, "built.json");
  EXPECT_EQ(error.path, path);
  EXPECT_NE(error.message.find(fragment), std::string::npos) << error.message;
}

TEST(ValidateScene, AcceptsAValidScene) {
  const Status status = ValidateScene(SmallScene(), "built.json");
  EXPECT_TRUE(status.ok()) << test_support::Describe(status.errors());
}

TEST(ValidateScene, UsesJsonPointerPaths) {
  SceneDesc scene = SmallScene();
  scene.obstacles[2].radius = -0.01;
  ExpectOneError(scene, ErrorCode::kInvalidValue, "/obstacles/2/radius",
                 "expected a number > 0, got -0.01");
}

TEST(ValidateScene, RejectsNonFiniteValues) {
  SceneDesc scene = SmallScene();
  scene.obstacles[0].height = kInf;
  ExpectOneError(scene, ErrorCode::kInvalidValue, "/obstacles/0/height",
                 "expected a finite number > 0, got inf");
  scene = SmallScene();
  scene.obstacles[1].center = {kNaN, 1};
  ExpectOneError(scene, ErrorCode::kInvalidValue, "/obstacles/1/center",
                 "expected [x, z] (2 finite numbers), got [nan, 1]");
  scene = SmallScene();
  scene.actors[0].speed = kNaN;
  ExpectOneError(scene, ErrorCode::kInvalidValue, "/actors/0/speed",
                 "expected a finite number in [0.3, 2.5], got nan");
  scene = SmallScene();
  scene.actors[0].body.step_time = -kInf;
  ExpectOneError(scene, ErrorCode::kInvalidValue, "/actors/0/body/step_time",
                 "expected a finite number > 0, got -inf");
}

TEST(ValidateScene, IgnoresTheOtherShapesFields) {
  // A cylinder's size and yaw and a box's radius are not read, so they are not checked.
  SceneDesc scene = SmallScene();
  scene.obstacles[0].radius = -1;
  scene.obstacles[1].size = {-1, kNaN};
  scene.obstacles[1].yaw_deg = kInf;
  const Status status = ValidateScene(scene, "built.json");
  EXPECT_TRUE(status.ok()) << test_support::Describe(status.errors());
}

TEST(ValidateScene, RejectsRepeatedIds) {
  SceneDesc scene = SmallScene();
  scene.obstacles[2].id = "shop";
  ExpectOneError(scene, ErrorCode::kInvalidValue, "/obstacles/2/id",
                 R"(expected a unique obstacle id, got "shop", already used by /obstacles/0)");
}

TEST(ValidateScene, RejectsPointsInsideObstacles) {
  SceneDesc scene = SmallScene();
  scene.actors[0].waypoints = {{5, 0}, {10, 5}};  // the second is in the shop
  ExpectOneError(scene, ErrorCode::kInvalidScene, "/actors/0/waypoints/1",
                 R"(waypoint [10, 5] is inside obstacle "shop")");
}

TEST(ValidateScene, SkipsFootprintsThatAreThemselvesInvalid) {
  // The shop's size is wrong; that is the one error, not also "start inside shop".
  SceneDesc scene = SmallScene();
  scene.obstacles[0].size = {kInf, 4};
  scene.actors[0].start = {10, 6};
  ExpectOneError(scene, ErrorCode::kInvalidValue, "/obstacles/0/size",
                 "expected [x extent, z extent] (2 finite numbers > 0), got [inf, 4]");
}

TEST(ValidateScene, RequiresAnActor) {
  SceneDesc scene = SmallScene();
  scene.actors.clear();
  ExpectOneError(scene, ErrorCode::kInvalidScene, "/actors", "expected at least one actor");
}

TEST(ValidateScene, ReportsEveryErrorInFieldOrder) {
  SceneDesc scene = SmallScene();
  scene.obstacles[1].height = 0;
  scene.obstacles[0].id = "";
  scene.actors[0].facing = Vec2::Zero();
  scene.actors[0].height = 2.6;
  scene.actors[0].start_time = -0.5;
  const Status status = ValidateScene(scene, "built.json");
  ASSERT_EQ(status.errors().size(), 5u) << test_support::Describe(status.errors());
  EXPECT_EQ(status.errors()[0].path, "/obstacles/0/id");
  EXPECT_EQ(status.errors()[1].path, "/obstacles/1/height");
  EXPECT_EQ(status.errors()[2].path, "/actors/0/height");
  EXPECT_EQ(status.errors()[3].path, "/actors/0/facing");
  EXPECT_EQ(status.errors()[4].path, "/actors/0/start_time");
}

}  // namespace
}  // namespace tauwalk::scene
