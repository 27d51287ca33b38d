// SceneToJson: stable text that ParseScene reads back to the same scene.
#include <gtest/gtest.h>

#include <string>

#include "scene/scene_test_util.h"
#include "tauwalk/scene/builtin_scenes.h"
#include "tauwalk/scene/scene_loader.h"

namespace tauwalk::scene {
namespace {

// SceneToJson rounds numbers to 1e-9; a value read back is within half of that.
constexpr double kWriteTolerance = 0.5e-9;
// Values that are already short decimals come back bit for bit.
constexpr double kExact = 0.0;

SceneDesc ReadBack(const std::string& text) {
  const Result<SceneDesc> scene = ParseScene(text, "written.json");
  EXPECT_TRUE(scene.ok()) << (scene.ok() ? "" : test_support::Describe(scene.errors())) << "\n" << text;
  return scene.ok() ? scene.value() : SceneDesc{};
}

SceneDesc EveryField() {
  SceneDesc scene;
  scene.name = "every \"field\"";
  ObstacleDesc crate;
  crate.id = "crate";
  crate.center = {5, 2};
  crate.size = {2, 1.5};
  crate.height = 1;
  crate.yaw_deg = -30;
  crate.planned = false;
  ObstacleDesc pillar;
  pillar.id = "pillar";
  pillar.shape = Shape::kCylinder;
  pillar.center = {12, -3};
  pillar.radius = 0.6;
  pillar.height = 3;
  pillar.planned = true;
  scene.obstacles = {crate, pillar};
  ActorDesc walker;
  walker.id = "w";
  walker.start = {0, 0};
  walker.goal = {20, 0};
  walker.height = 1.6;
  walker.speed = 1.1;
  walker.waypoints = {{5, -1}, {10, 1}};
  walker.facing = Vec2(0, 1);
  walker.start_time = 2.5;
  walker.goal_radius = 0.5;
  walker.leaves_at_goal = true;
  walker.body.leg_length = 0.85;
  walker.body.step_width = 0;
  scene.actors = {walker};
  return scene;
}

TEST(SceneToJson, StreetRoundTrips) {
  const SceneDesc street = StreetScene();
  test_support::ExpectSameScene(ReadBack(SceneToJson(street)), street, kExact);
}

TEST(SceneToJson, EveryFieldRoundTrips) {
  const SceneDesc scene = EveryField();
  test_support::ExpectSameScene(ReadBack(SceneToJson(scene)), scene, kExact);
}

TEST(SceneToJson, IsByteStable) {
  SceneDesc scene = EveryField();
  scene.obstacles[0].height = 0.1 + 0.2;             // noise below 1e-9
  scene.obstacles[0].center = {5, 2.0 + 1.0 / 3.0};  // a repeating decimal
  const std::string once = SceneToJson(scene);
  EXPECT_EQ(SceneToJson(scene), once);
  const SceneDesc read = ReadBack(once);
  test_support::ExpectSameScene(read, scene, kWriteTolerance);
  EXPECT_EQ(SceneToJson(read), once);
  EXPECT_NE(once.find("\"height\": 0.3,"), std::string::npos) << once;
  EXPECT_NE(once.find("\"center\": [5, 2.333333333]"), std::string::npos) << once;
}

TEST(SceneToJson, WritesKeysInDesignOrderWithTwoSpaceIndent) {
  const std::string expected = R"({
  "format": "tauwalk.scene/1",
  "name": "every \"field\"",
  "obstacles": [
    {
      "id": "crate",
      "shape": "box",
      "center": [5, 2],
      "size": [2, 1.5],
      "height": 1,
      "yaw_deg": -30,
      "planned": false
    },
    {
      "id": "pillar",
      "shape": "cylinder",
      "center": [12, -3],
      "radius": 0.6,
      "height": 3,
      "planned": true
    }
  ],
  "actors": [
    {
      "id": "w",
      "start": [0, 0],
      "goal": [20, 0],
      "height": 1.6,
      "speed": 1.1,
      "waypoints": [[5, -1], [10, 1]],
      "facing": [0, 1],
      "start_time": 2.5,
      "goal_radius": 0.5,
      "leaves_at_goal": true,
      "body": {
        "leg_length": 0.85,
        "step_width": 0
      }
    }
  ]
}
)";
  EXPECT_EQ(SceneToJson(EveryField()), expected);
}

TEST(SceneToJson, OmitsDefaultsButAlwaysWritesHeightAndSpeed) {
  SceneDesc scene;
  ObstacleDesc can;
  can.id = "can";
  can.shape = Shape::kCylinder;
  can.center = {9, 0.1};
  can.radius = 0.035;
  can.height = 0.12;
  can.yaw_deg = 40;  // not a cylinder field: never written
  scene.obstacles = {can};
  ActorDesc walker;
  walker.id = "walker";
  walker.goal = {25, 0};
  scene.actors = {walker};
  const std::string expected = R"({
  "format": "tauwalk.scene/1",
  "name": "",
  "obstacles": [
    {
      "id": "can",
      "shape": "cylinder",
      "center": [9, 0.1],
      "radius": 0.035,
      "height": 0.12
    }
  ],
  "actors": [
    {
      "id": "walker",
      "start": [0, 0],
      "goal": [25, 0],
      "height": 1.75,
      "speed": 1.35
    }
  ]
}
)";
  EXPECT_EQ(SceneToJson(scene), expected);
}

TEST(SceneToJson, WritesAnEmptyObstacleList) {
  SceneDesc scene;
  ActorDesc walker;
  walker.id = "walker";
  walker.goal = {1, 0};
  scene.actors = {walker};
  const std::string text = SceneToJson(scene);
  EXPECT_NE(text.find("\"obstacles\": [],"), std::string::npos) << text;
  EXPECT_TRUE(ReadBack(text).obstacles.empty());
}

TEST(SceneToJson, NeverWritesMinusZero) {
  SceneDesc scene = EveryField();
  scene.actors[0].goal = {20, -0.0};
  scene.actors[0].start = {-1e-12, 0};  // rounds to -0
  const std::string text = SceneToJson(scene);
  EXPECT_EQ(text.find("-0,"), std::string::npos) << text;
  EXPECT_EQ(text.find("-0]"), std::string::npos) << text;
}

}  // namespace
}  // namespace tauwalk::scene
