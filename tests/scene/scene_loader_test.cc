// ParseScene and LoadSceneFile: one test per rejection rule, each asserting the path and that the
// message says what was expected; then syntax errors, many errors at once, defaults and files.
#include "tauwalk/scene/scene_loader.h"

#include <gtest/gtest.h>

#include <cctype>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "scene/scene_test_util.h"

namespace tauwalk::scene {
namespace {

using test_support::ExpectOneError;
using test_support::kSource;
using test_support::kWalker;
using test_support::ParseErrors;
using test_support::SceneJson;

constexpr std::string_view kCan =
    R"({"id": "can", "shape": "cylinder", "center": [9, 0.1], "radius": 0.035, "height": 0.12})";

std::string ScenePath(const std::string& name) {
  return std::string(TAUWALK_SOURCE_DIR) + "/scenes/" + name;
}

// --- Accepting ----------------------------------------------------------------------------------

TEST(ParseScene, AcceptsTheDesignExample) {
  const std::string text = R"({
    "format": "tauwalk.scene/1",
    "name": "kerbside",
    "obstacles": [
      {"id": "shop",  "shape": "box", "center": [10, 6], "size": [12, 4], "height": 6, "yaw_deg": 0},
      {"id": "post",  "shape": "cylinder", "center": [6, 1.2], "radius": 0.08, "height": 3.5},
      {"id": "can",   "shape": "cylinder", "center": [9, 0.1], "radius": 0.035, "height": 0.12},
      {"id": "rail",  "shape": "box", "center": [14, 0], "size": [0.06, 2.0], "height": 0.3, "yaw_deg": 20}
    ],
    "actors": [
      {"id": "walker", "start": [0, 0], "goal": [25, 0], "height": 1.75, "speed": 1.35}
    ]
  })";
  const Result<SceneDesc> scene = ParseScene(text, "kerbside.json");
  ASSERT_TRUE(scene.ok()) << test_support::Describe(scene.errors());
  EXPECT_EQ(scene->name, "kerbside");
  ASSERT_EQ(scene->obstacles.size(), 4u);
  const ObstacleDesc& rail = scene->obstacles[3];
  EXPECT_EQ(rail.id, "rail");
  EXPECT_EQ(rail.shape, Shape::kBox);
  EXPECT_EQ(rail.center, Vec2(14, 0));
  EXPECT_EQ(rail.size, Vec2(0.06, 2.0));
  EXPECT_EQ(rail.height, 0.3);
  EXPECT_EQ(rail.yaw_deg, 20.0);
  EXPECT_EQ(scene->obstacles[1].shape, Shape::kCylinder);
  EXPECT_EQ(scene->obstacles[1].radius, 0.08);
  ASSERT_EQ(scene->actors.size(), 1u);
  EXPECT_EQ(scene->actors[0].goal, Vec2(25, 0));
}

TEST(ParseScene, AppliesDefaults) {
  const std::string text = R"({"format": "tauwalk.scene/1",
    "obstacles": [{"id": "shop", "shape": "box", "center": [10, 6], "size": [12, 4], "height": 6},
                  {"id": "can", "shape": "cylinder", "center": [9, 0.1], "radius": 0.035,
                   "height": 0.12}],
    "actors": [{"id": "walker", "start": [0, 0], "goal": [25, 0]}]})";
  const Result<SceneDesc> scene = ParseScene(text, std::string(kSource));
  ASSERT_TRUE(scene.ok()) << test_support::Describe(scene.errors());
  EXPECT_EQ(scene->name, "");
  const ObstacleDesc& shop = scene->obstacles[0];
  EXPECT_EQ(shop.yaw_deg, 0.0);
  EXPECT_FALSE(shop.planned.has_value());
  EXPECT_TRUE(IsPlanned(shop));                  // 12 m x 4 m: a building
  EXPECT_FALSE(IsPlanned(scene->obstacles[1]));  // a can
  const ActorDesc& walker = scene->actors[0];
  EXPECT_EQ(walker.height, 1.75);
  EXPECT_EQ(walker.speed, 1.35);
  EXPECT_TRUE(walker.waypoints.empty());
  EXPECT_FALSE(walker.facing.has_value());
  EXPECT_EQ(walker.start_time, 0.0);
  EXPECT_FALSE(walker.body.eye_height.has_value());
  EXPECT_FALSE(walker.body.step_width.has_value());
}

TEST(ParseScene, NoObstaclesIsAScene) {
  const Result<SceneDesc> scene = ParseScene(
      R"({"format": "tauwalk.scene/1", "actors": [{"id": "a", "start": [0, 0], "goal": [1, 0]}]})",
      std::string(kSource));
  ASSERT_TRUE(scene.ok()) << test_support::Describe(scene.errors());
  EXPECT_TRUE(scene->obstacles.empty());
}

TEST(ParseScene, ReadsEveryOptionalField) {
  const std::string text = SceneJson(
      R"({"id": "crate", "shape": "box", "center": [5, 2], "size": [2, 2], "height": 1,
          "yaw_deg": -30, "planned": false})",
      R"({"id": "w", "start": [0, 0], "goal": [20, 0], "height": 1.6, "speed": 1.1,
          "waypoints": [[5, -1], [10, 1]], "facing": [0, 1], "start_time": 2.5,
          "goal_radius": 0.5, "leaves_at_goal": true, "body": {"eye_height": 1.5, "leg_length": 0.85, "foot_length": 0.25,
                   "shoulder_width": 0.4, "step_length": 0.7, "step_time": 0.55,
                   "step_width": 0}})");
  const Result<SceneDesc> scene = ParseScene(text, std::string(kSource));
  ASSERT_TRUE(scene.ok()) << test_support::Describe(scene.errors());
  const ObstacleDesc& crate = scene->obstacles[0];
  EXPECT_EQ(crate.yaw_deg, -30.0);
  ASSERT_TRUE(crate.planned.has_value());
  EXPECT_FALSE(*crate.planned);
  EXPECT_FALSE(IsPlanned(crate));
  const ActorDesc& w = scene->actors[0];
  EXPECT_EQ(w.height, 1.6);
  EXPECT_EQ(w.speed, 1.1);
  ASSERT_EQ(w.waypoints.size(), 2u);
  EXPECT_EQ(w.waypoints[1], Vec2(10, 1));
  ASSERT_TRUE(w.facing.has_value());
  EXPECT_EQ(*w.facing, Vec2(0, 1));
  EXPECT_EQ(w.start_time, 2.5);
  EXPECT_EQ(w.goal_radius, 0.5);
  EXPECT_TRUE(w.leaves_at_goal);
  EXPECT_EQ(w.body.eye_height, 1.5);
  EXPECT_EQ(w.body.leg_length, 0.85);
  EXPECT_EQ(w.body.foot_length, 0.25);
  EXPECT_EQ(w.body.shoulder_width, 0.4);
  EXPECT_EQ(w.body.step_length, 0.7);
  EXPECT_EQ(w.body.step_time, 0.55);
  EXPECT_EQ(w.body.step_width, 0.0);  // 0 is allowed: feet on one line
}

// --- Unknown keys -------------------------------------------------------------------------------

TEST(ParseScene, RejectsUnknownTopLevelKey) {
  ExpectOneError(
      R"({"format": "tauwalk.scene/1", "actor": [], "actors": [)" + std::string(kWalker) + "]}",
      ErrorCode::kSchema, "/actor",
      {R"(unknown key "actor" (expected one of: format, name, obstacles, actors, measurements))"});
}

TEST(ParseScene, RejectsUnknownObstacleKey) {
  ExpectOneError(SceneJson(R"({"id": "rail", "shape": "box", "center": [14, 0],
                               "size": [0.06, 2], "height": 0.3, "colour": "red"})"),
                 ErrorCode::kSchema, "/obstacles/0/colour",
                 {R"(unknown key "colour" (expected one of: id, shape, center, size, height, )"
                  R"(yaw_deg, planned))"});
}

TEST(ParseScene, RejectsRadiusOnABox) {
  ExpectOneError(SceneJson(R"({"id": "b", "shape": "box", "center": [14, 0], "size": [1, 1],
                               "radius": 0.5, "height": 0.3})"),
                 ErrorCode::kSchema, "/obstacles/0/radius", {R"(unknown key "radius")", "size"});
}

TEST(ParseScene, RejectsSizeAndYawOnACylinder) {
  const std::vector<Error> errors =
      ParseErrors(SceneJson(R"({"id": "c", "shape": "cylinder", "center": [14, 0],
                                "size": [1, 1], "radius": 0.5, "height": 0.3, "yaw_deg": 10})"));
  ASSERT_EQ(errors.size(), 2u) << test_support::Describe(errors);
  EXPECT_EQ(errors[0].path, "/obstacles/0/size");
  EXPECT_EQ(errors[0].message,
            R"(unknown key "size" (expected one of: id, shape, center, radius, height, planned))");
  EXPECT_EQ(errors[1].path, "/obstacles/0/yaw_deg");
  EXPECT_EQ(errors[1].code, ErrorCode::kSchema);
}

TEST(ParseScene, RejectsUnknownActorKey) {
  ExpectOneError(SceneJson("", R"({"id": "w", "start": [0, 0], "goal": [1, 0], "sped": 1.2})"),
                 ErrorCode::kSchema, "/actors/0/sped",
                 {R"(unknown key "sped")",
                  "id, start, goal, height, speed, waypoints, facing, "
                  "start_time, goal_radius, leaves_at_goal, body"});
}

TEST(ParseScene, RejectsUnknownBodyKey) {
  ExpectOneError(SceneJson("", R"({"id": "w", "start": [0, 0], "goal": [1, 0],
                                   "body": {"arm_length": 0.7}})"),
                 ErrorCode::kSchema, "/actors/0/body/arm_length",
                 {R"(unknown key "arm_length")",
                  "eye_height, leg_length, foot_length, shoulder_width, step_length, step_time, "
                  "step_width"});
}

TEST(ParseScene, EscapesKeysInPaths) {
  ExpectOneError(SceneJson("", R"({"id": "w", "start": [0, 0], "goal": [1, 0], "a/b~c": 1})"),
                 ErrorCode::kSchema, "/actors/0/a~1b~0c", {R"(unknown key "a/b~c")"});
}

TEST(ParseScene, RejectsARepeatedKey) {
  ExpectOneError(SceneJson(R"({"id": "can", "shape": "cylinder", "center": [9, 0.1],
                               "radius": 0.035, "height": 0.12, "height": 0.5})"),
                 ErrorCode::kSchema, "/obstacles/0/height",
                 {R"(key "height" appears more than once)", "expected each key at most once"});
}

// --- Missing keys -------------------------------------------------------------------------------

TEST(ParseScene, RejectsMissingFormat) {
  ExpectOneError(R"({"actors": [)" + std::string(kWalker) + "]}", ErrorCode::kSchema, "/format",
                 {R"(missing required key "format")", R"(expected the string "tauwalk.scene/1")"});
}

TEST(ParseScene, RejectsMissingActors) {
  ExpectOneError(R"({"format": "tauwalk.scene/1", "obstacles": []})", ErrorCode::kSchema, "/actors",
                 {R"(missing required key "actors")", "expected an array of actor"});
}

TEST(ParseScene, RejectsAnEmptyActorList) {
  ExpectOneError(R"({"format": "tauwalk.scene/1", "actors": []})", ErrorCode::kInvalidScene,
                 "/actors", {"expected at least one actor, got none"});
}

TEST(ParseScene, RejectsMissingObstacleKeys) {
  const std::vector<Error> errors = ParseErrors(SceneJson(R"({"shape": "box", "center": [1, 5]})"));
  ASSERT_EQ(errors.size(), 3u) << test_support::Describe(errors);
  EXPECT_EQ(errors[0].path, "/obstacles/0/id");
  EXPECT_EQ(errors[0].message, R"(missing required key "id" (expected a non-empty string))");
  EXPECT_EQ(errors[1].path, "/obstacles/0/size");
  EXPECT_EQ(errors[1].message,
            R"(missing required key "size" (expected [x extent, z extent] (2 numbers > 0)))");
  EXPECT_EQ(errors[2].path, "/obstacles/0/height");
  EXPECT_EQ(errors[2].message, R"(missing required key "height" (expected a number > 0))");
  for (const Error& error : errors) EXPECT_EQ(error.code, ErrorCode::kSchema);
}

TEST(ParseScene, RejectsMissingShape) {
  ExpectOneError(SceneJson(R"({"id": "x", "center": [1, 5], "size": [1, 1], "height": 1})"),
                 ErrorCode::kSchema, "/obstacles/0/shape",
                 {R"(missing required key "shape" (expected "box" or "cylinder"))"});
}

TEST(ParseScene, RejectsMissingCylinderRadius) {
  ExpectOneError(SceneJson(R"({"id": "c", "shape": "cylinder", "center": [1, 5], "height": 1})"),
                 ErrorCode::kSchema, "/obstacles/0/radius",
                 {R"(missing required key "radius" (expected a number > 0))"});
}

TEST(ParseScene, RejectsMissingActorKeys) {
  const std::vector<Error> errors = ParseErrors(SceneJson("", R"({"speed": 1.2})"));
  ASSERT_EQ(errors.size(), 3u) << test_support::Describe(errors);
  EXPECT_EQ(errors[0].path, "/actors/0/id");
  EXPECT_EQ(errors[1].path, "/actors/0/start");
  EXPECT_EQ(errors[1].message, R"(missing required key "start" (expected [x, z] (2 numbers)))");
  EXPECT_EQ(errors[2].path, "/actors/0/goal");
}

// --- Wrong types --------------------------------------------------------------------------------

TEST(ParseScene, RejectsAStringWhereANumberIsExpected) {
  ExpectOneError(SceneJson(R"({"id": "can", "shape": "cylinder", "center": [9, 0.1],
                               "radius": 0.035, "height": "0.12"})"),
                 ErrorCode::kSchema, "/obstacles/0/height",
                 {R"(expected a number > 0, got string "0.12")"});
}

TEST(ParseScene, RejectsABooleanWhereANumberIsExpected) {
  ExpectOneError(SceneJson("", R"({"id": "w", "start": [0, 0], "goal": [1, 0], "speed": true})"),
                 ErrorCode::kSchema, "/actors/0/speed",
                 {"expected a number in [0.3, 2.5], got true"});
}

TEST(ParseScene, RejectsAPointOfThreeNumbers) {
  ExpectOneError(SceneJson("", R"({"id": "w", "start": [0, 0, 0], "goal": [1, 0]})"),
                 ErrorCode::kSchema, "/actors/0/start",
                 {"expected [x, z] (2 numbers), got array [0, 0, 0]"});
}

TEST(ParseScene, RejectsAPointWithAString) {
  ExpectOneError(SceneJson(R"({"id": "c", "shape": "cylinder", "center": [9, "0.1"],
                               "radius": 0.035, "height": 0.12})"),
                 ErrorCode::kSchema, "/obstacles/0/center",
                 {R"(expected [x, z] (2 numbers), got array [9, "0.1"])"});
}

TEST(ParseScene, RejectsANumberWhereAPointIsExpected) {
  ExpectOneError(SceneJson("", R"({"id": "w", "start": [0, 0], "goal": 25})"), ErrorCode::kSchema,
                 "/actors/0/goal", {"expected [x, z] (2 numbers), got number 25"});
}

TEST(ParseScene, RejectsABadWaypoint) {
  ExpectOneError(
      SceneJson("", R"({"id": "w", "start": [0, 0], "goal": [9, 0], "waypoints": [[1, 0], [2]]})"),
      ErrorCode::kSchema, "/actors/0/waypoints/1", {"expected [x, z] (2 numbers), got array [2]"});
}

TEST(ParseScene, RejectsWaypointsThatAreNotAList) {
  ExpectOneError(SceneJson("", R"({"id": "w", "start": [0, 0], "goal": [9, 0], "waypoints": 3})"),
                 ErrorCode::kSchema, "/actors/0/waypoints",
                 {"expected an array of [x, z] points, got number 3"});
}

TEST(ParseScene, RejectsABodyThatIsNotAnObject) {
  ExpectOneError(SceneJson("", R"({"id": "w", "start": [0, 0], "goal": [9, 0], "body": [1]})"),
                 ErrorCode::kSchema, "/actors/0/body",
                 {"expected an object of body overrides (eye_height, "});
}

TEST(ParseScene, RejectsANonBooleanPlanned) {
  ExpectOneError(SceneJson(R"({"id": "c", "shape": "cylinder", "center": [9, 0.1],
                               "radius": 0.035, "height": 0.12, "planned": "yes"})"),
                 ErrorCode::kSchema, "/obstacles/0/planned",
                 {R"(expected true or false, got string "yes")"});
}

TEST(ParseScene, RejectsANonStringId) {
  ExpectOneError(SceneJson("", R"({"id": 7, "start": [0, 0], "goal": [9, 0]})"), ErrorCode::kSchema,
                 "/actors/0/id", {"expected a non-empty string, got number 7"});
}

TEST(ParseScene, RejectsAnUnknownShape) {
  // The footprint keys of either shape are accepted then: the shape is the one thing to fix.
  ExpectOneError(SceneJson(R"({"id": "s", "shape": "sphere", "center": [9, 0.1], "radius": 0.3,
                               "height": 0.6})"),
                 ErrorCode::kInvalidValue, "/obstacles/0/shape",
                 {R"(expected "box" or "cylinder", got string "sphere")"});
}

TEST(ParseScene, RejectsObstaclesThatAreNotAList) {
  ExpectOneError(R"({"format": "tauwalk.scene/1", "obstacles": {"id": "x"}, "actors": [)" +
                     std::string(kWalker) + "]}",
                 ErrorCode::kSchema, "/obstacles",
                 {R"(expected an array of obstacle objects, got object {"id": "x"})"});
}

TEST(ParseScene, RejectsAnObstacleThatIsNotAnObject) {
  ExpectOneError(SceneJson(std::string(kCan) + R"(, "lamp")"), ErrorCode::kSchema, "/obstacles/1",
                 {R"(expected an obstacle object, got string "lamp")"});
}

TEST(ParseScene, RejectsAnActorThatIsNotAnObject) {
  ExpectOneError(SceneJson("", "null"), ErrorCode::kSchema, "/actors/0",
                 {"expected an actor object, got null"});
}

TEST(ParseScene, RejectsADocumentThatIsNotAnObject) {
  ExpectOneError("[1, 2]", ErrorCode::kSchema, "",
                 {R"(expected a JSON object with "format": "tauwalk.scene/1", got array [1, 2])"});
}

TEST(ParseScene, RejectsAnotherFormat) {
  ExpectOneError(R"({"format": "tauwalk.scene/2", "actors": [)" + std::string(kWalker) + "]}",
                 ErrorCode::kUnsupported, "/format",
                 {R"(expected the string "tauwalk.scene/1", got string "tauwalk.scene/2")"});
}

TEST(ParseScene, QuotesLongValuesShortly) {
  const std::vector<Error> errors =
      ParseErrors(SceneJson("", R"({"id": "w", "start": [0, 0], "goal": [9, 0],
                       "height": [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18]})"));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_LT(errors[0].message.size(), 120u) << errors[0].message;
  EXPECT_NE(errors[0].message.find("got array [1, 2, 3"), std::string::npos);
  EXPECT_NE(errors[0].message.find("..."), std::string::npos);
}

// --- Values -------------------------------------------------------------------------------------

TEST(ParseScene, RejectsANegativeHeight) {
  ExpectOneError(SceneJson(R"({"id": "can", "shape": "cylinder", "center": [9, 0.1],
                               "radius": 0.035, "height": -0.2})"),
                 ErrorCode::kInvalidValue, "/obstacles/0/height",
                 {"expected a number > 0, got -0.2"});
}

TEST(ParseScene, RejectsAZeroRadius) {
  ExpectOneError(SceneJson(R"({"id": "can", "shape": "cylinder", "center": [9, 0.1],
                               "radius": 0, "height": 0.12})"),
                 ErrorCode::kInvalidValue, "/obstacles/0/radius", {"expected a number > 0, got 0"});
}

TEST(ParseScene, RejectsANonPositiveSize) {
  ExpectOneError(SceneJson(R"({"id": "b", "shape": "box", "center": [9, 3], "size": [2, -1],
                               "height": 1})"),
                 ErrorCode::kInvalidValue, "/obstacles/0/size",
                 {"expected [x extent, z extent] (2 numbers > 0), got [2, -1]"});
}

TEST(ParseScene, RejectsANumberTooLargeForADouble) {
  // nlohmann-json refuses 1e999 (out_of_range.406) rather than reading inf; it must still be
  // reported as a value at its path, with the other errors, quoting the file.
  ExpectOneError(SceneJson(R"({"id": "can", "shape": "cylinder", "center": [9, 0.1],
                               "radius": 0.035, "height": 1e999})"),
                 ErrorCode::kInvalidValue, "/obstacles/0/height",
                 {"expected a finite number > 0, got 1e999"});
}

TEST(ParseScene, RejectsANonFiniteCoordinate) {
  ExpectOneError(SceneJson("", R"({"id": "w", "start": [-1E400, 0], "goal": [9, 0]})"),
                 ErrorCode::kInvalidValue, "/actors/0/start",
                 {"expected [x, z] (2 finite numbers), got [-1E400, 0]"});
}

TEST(ParseScene, RejectsANonFiniteYaw) {
  ExpectOneError(SceneJson(R"({"id": "b", "shape": "box", "center": [9, 3], "size": [2, 1],
                               "height": 1, "yaw_deg": 2e308})"),
                 ErrorCode::kInvalidValue, "/obstacles/0/yaw_deg",
                 {"expected a finite number, got 2e308"});
}

TEST(ParseScene, QuotesAnOverflowingLiteralInATypeError) {
  ExpectOneError(SceneJson("", R"({"id": 1e999, "start": [0, 0], "goal": [9, 0]})"),
                 ErrorCode::kSchema, "/actors/0/id",
                 {"expected a non-empty string, got number 1e999"});
}

TEST(ParseScene, RejectsAnActorHeightOutOfRange) {
  ExpectOneError(SceneJson("", R"({"id": "w", "start": [0, 0], "goal": [9, 0], "height": 3})"),
                 ErrorCode::kInvalidValue, "/actors/0/height",
                 {"expected a number in [0.5, 2.5], got 3"});
  ExpectOneError(SceneJson("", R"({"id": "w", "start": [0, 0], "goal": [9, 0], "height": 0.4})"),
                 ErrorCode::kInvalidValue, "/actors/0/height",
                 {"expected a number in [0.5, 2.5], got 0.4"});
}

TEST(ParseScene, AcceptsActorRangeEnds) {
  const Result<SceneDesc> scene = ParseScene(
      SceneJson("", R"({"id": "a", "start": [0, 0], "goal": [9, 0], "height": 0.5, "speed": 2.5},
                       {"id": "b", "start": [0, 1], "goal": [9, 1], "height": 2.5, "speed": 0.3})"),
      std::string(kSource));
  EXPECT_TRUE(scene.ok()) << test_support::Describe(scene.errors());
}

TEST(ParseScene, RejectsAnActorSpeedOutOfRange) {
  ExpectOneError(SceneJson("", R"({"id": "w", "start": [0, 0], "goal": [9, 0], "speed": 0.2})"),
                 ErrorCode::kInvalidValue, "/actors/0/speed",
                 {"expected a number in [0.3, 2.5], got 0.2"});
}

TEST(ParseScene, RejectsANegativeStartTime) {
  ExpectOneError(SceneJson("", R"({"id": "w", "start": [0, 0], "goal": [9, 0], "start_time": -1})"),
                 ErrorCode::kInvalidValue, "/actors/0/start_time",
                 {"expected a number >= 0, got -1"});
}

TEST(ParseScene, RejectsAGoalRadiusOutOfRange) {
  ExpectOneError(SceneJson("", R"({"id": "w", "start": [0, 0], "goal": [9, 0], "goal_radius": 0})"),
                 ErrorCode::kInvalidValue, "/actors/0/goal_radius", {"[0.01, 5]", "got 0"});
}

TEST(ParseScene, RejectsAZeroFacing) {
  ExpectOneError(SceneJson("", R"({"id": "w", "start": [0, 0], "goal": [9, 0], "facing": [0, 0]})"),
                 ErrorCode::kInvalidValue, "/actors/0/facing",
                 {"expected [dx, dz] (2 numbers, not both 0), got [0, 0]"});
}

TEST(ParseScene, RejectsANonPositiveBodyFigure) {
  ExpectOneError(SceneJson("", R"({"id": "w", "start": [0, 0], "goal": [9, 0],
                                   "body": {"leg_length": 0}})"),
                 ErrorCode::kInvalidValue, "/actors/0/body/leg_length",
                 {"expected a number > 0, got 0"});
  ExpectOneError(SceneJson("", R"({"id": "w", "start": [0, 0], "goal": [9, 0],
                                   "body": {"step_width": -0.1}})"),
                 ErrorCode::kInvalidValue, "/actors/0/body/step_width",
                 {"expected a number >= 0, got -0.1"});
}

TEST(ParseScene, RejectsAnEmptyId) {
  ExpectOneError(SceneJson("", R"({"id": "", "start": [0, 0], "goal": [9, 0]})"),
                 ErrorCode::kInvalidValue, "/actors/0/id",
                 {R"(expected a non-empty string, got "")"});
}

TEST(ParseScene, RejectsARepeatedObstacleId) {
  ExpectOneError(SceneJson(std::string(kCan) + ", " +
                           R"({"id": "can", "shape": "cylinder", "center": [12, 0.1],
                               "radius": 0.035, "height": 0.12})"),
                 ErrorCode::kInvalidValue, "/obstacles/1/id",
                 {R"(expected a unique obstacle id, got "can", already used by /obstacles/0)"});
}

TEST(ParseScene, RejectsARepeatedActorId) {
  ExpectOneError(SceneJson("", std::string(kWalker) + ", " +
                                   R"({"id": "walker", "start": [0, 2], "goal": [25, 2]})"),
                 ErrorCode::kInvalidValue, "/actors/1/id",
                 {R"(expected a unique actor id, got "walker", already used by /actors/0)"});
}

TEST(ParseScene, AllowsAnObstacleAndAnActorToShareAnId) {
  const Result<SceneDesc> scene = ParseScene(
      SceneJson(R"({"id": "walker", "shape": "cylinder", "center": [12, 3], "radius": 0.1,
                    "height": 1})"),
      std::string(kSource));
  EXPECT_TRUE(scene.ok()) << test_support::Describe(scene.errors());
}

// --- Footprints ---------------------------------------------------------------------------------

TEST(ParseScene, RejectsAStartInsideABox) {
  ExpectOneError(SceneJson(R"({"id": "rail", "shape": "box", "center": [3, 0], "size": [0.5, 2],
                               "height": 0.3})",
                           R"({"id": "w", "start": [3, 0.5], "goal": [9, 0]})"),
                 ErrorCode::kInvalidScene, "/actors/0/start",
                 {R"(start [3, 0.5] is inside obstacle "rail")",
                  "expected a point outside every obstacle footprint"});
}

TEST(ParseScene, RejectsAGoalInsideACylinder) {
  ExpectOneError(SceneJson(kCan, R"({"id": "w", "start": [0, 0], "goal": [9.02, 0.1]})"),
                 ErrorCode::kInvalidScene, "/actors/0/goal",
                 {R"(goal [9.02, 0.1] is inside obstacle "can")", "expected a point outside"});
}

TEST(ParseScene, RejectsAWaypointInsideAnObstacle) {
  ExpectOneError(SceneJson(kCan, R"({"id": "w", "start": [0, 0], "goal": [20, 0],
                                     "waypoints": [[5, 0], [9, 0.1]]})"),
                 ErrorCode::kInvalidScene, "/actors/0/waypoints/1",
                 {R"(waypoint [9, 0.1] is inside obstacle "can")", "expected a point outside"});
}

TEST(ParseScene, CountsTheFootprintBoundaryAsInside) {
  // Box x in [2, 4]: x = 4 is on the edge.
  ExpectOneError(SceneJson(R"({"id": "b", "shape": "box", "center": [3, 0], "size": [2, 2],
                               "height": 1})",
                           R"({"id": "w", "start": [4, 0], "goal": [9, 0]})"),
                 ErrorCode::kInvalidScene, "/actors/0/start", {R"(inside obstacle "b")"});
}

TEST(ParseScene, RotatesBoxFootprintsByTheirYaw) {
  // A 4 m x 0.2 m box turned by +45 deg: a positive yaw turns +X toward -Z, so its long side runs
  // from [-1.41, 1.41] to [1.41, -1.41]. [1, -1] is on it, [1, 1] is not.
  const std::string box =
      R"({"id": "plank", "shape": "box", "center": [0, 0], "size": [4, 0.2], "height": 0.1,
          "yaw_deg": 45})";
  ExpectOneError(SceneJson(box, R"({"id": "w", "start": [1, -1], "goal": [9, 0]})"),
                 ErrorCode::kInvalidScene, "/actors/0/start", {R"(inside obstacle "plank")"});
  const Result<SceneDesc> clear = ParseScene(
      SceneJson(box, R"({"id": "w", "start": [1, 1], "goal": [9, 0]})"), std::string(kSource));
  EXPECT_TRUE(clear.ok()) << test_support::Describe(clear.errors());
}

// --- Malformed JSON -----------------------------------------------------------------------------

TEST(ParseScene, ReportsTheLineAndColumnOfASyntaxError) {
  const std::string text =
      "{\n"
      "  \"format\": \"tauwalk.scene/1\",\n"
      "  \"actors\": [{\"id\": \"w\" \"start\": [0, 0]}]\n"
      "}\n";
  const std::vector<Error> errors = ParseErrors(text);
  ASSERT_EQ(errors.size(), 1u) << test_support::Describe(errors);
  EXPECT_EQ(errors[0].code, ErrorCode::kSyntax);
  EXPECT_EQ(errors[0].file, kSource);
  EXPECT_EQ(errors[0].path, "");
  // Line 3, the '"' of "start" (the comma before it is missing).
  EXPECT_NE(errors[0].message.find("line 3, column 25"), std::string::npos) << errors[0].message;
  EXPECT_NE(errors[0].message.find("expected '}'"), std::string::npos) << errors[0].message;
}

TEST(ParseScene, CountsSyntaxErrorColumnsInCharacters) {
  // "é" is two bytes; the error (a missing comma) is at the 24th character of line 1.
  const std::vector<Error> errors = ParseErrors("{\"name\": \"caf\xC3\xA9 street\" \"format\": 1}");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].message.find("line 1, column 24"), std::string::npos) << errors[0].message;
}

TEST(ParseScene, PointsAtTheStartOfAnUnexpectedToken) {
  // nlohmann's byte position is the end of the token it could not use; the column is its start.
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"a": 1 2})", "line 1, column 9"},              // a number
      {R"({"a": [1, true true]})", "line 1, column 16"},  // a literal
      {R"({"a": 1 "bb"})", "line 1, column 9"},           // a string
      {"\xEF\xBB\xBF{\"a\" 1}", "line 1, column 6"},      // a byte order mark is not a column
  };
  for (const auto& [text, where] : cases) {
    const Result<SceneDesc> result = ParseScene(text, std::string(kSource));
    ASSERT_FALSE(result.ok()) << text;
    ASSERT_EQ(result.errors().size(), 1u) << text;
    EXPECT_EQ(result.errors()[0].code, ErrorCode::kSyntax) << text;
    EXPECT_NE(result.errors()[0].message.find(where), std::string::npos)
        << text << ": " << result.errors()[0].message;
  }
}

TEST(ParseScene, ReportsUnexpectedEndOfInput) {
  const std::vector<Error> errors = ParseErrors("{\n  \"format\": \"tauwalk.scene/1\",\n");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].code, ErrorCode::kSyntax);
  EXPECT_NE(errors[0].message.find("line 3, column 1"), std::string::npos) << errors[0].message;
  EXPECT_NE(errors[0].message.find("end of input"), std::string::npos) << errors[0].message;
}

TEST(ParseScene, ReportsEmptyText) {
  const std::vector<Error> errors = ParseErrors("");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].code, ErrorCode::kSyntax);
  EXPECT_NE(errors[0].message.find("line 1, column 1"), std::string::npos) << errors[0].message;
}

TEST(ParseScene, ReportsTrailingText) {
  const std::vector<Error> errors = ParseErrors(SceneJson(kCan) + "\n{\"again\": 1}");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].code, ErrorCode::kSyntax);
  EXPECT_NE(errors[0].message.find("line 2, column 1"), std::string::npos) << errors[0].message;
}

TEST(ParseScene, ReportsASyntaxErrorAfterAnOverflowingNumberAtItsOwnColumn) {
  // The overflowing literal is set aside without moving anything after it.
  const std::vector<Error> errors = ParseErrors("{\"a\": 1e999, \"b\": x}");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].code, ErrorCode::kSyntax);
  EXPECT_NE(errors[0].message.find("line 1, column 19"), std::string::npos) << errors[0].message;
}

// --- Many errors --------------------------------------------------------------------------------

TEST(ParseScene, ReportsEveryErrorInDocumentOrder) {
  // Type errors (found while reading) and value errors (found by ValidateScene afterwards) come
  // back interleaved as they appear in the file; missing keys where their object closes.
  const std::string text = R"({
    "format": "tauwalk.scene/1",
    "colour": "grey",
    "actors": [
      {"id": "w", "start": [3, 0], "goal": [9, 0], "speed": 9},
      {"id": "w", "start": [0, 4], "goal": "there"}
    ],
    "obstacles": [
      {"id": "rail", "shape": "box", "center": [3, 0], "size": [0.5, 2], "height": -0.3},
      {"id": "post", "shape": "cylinder", "center": [6, 2], "radius": 0.08, "height": 3,
       "size": [1, 1]},
      {"shape": "cylinder", "center": [1e999, 2], "radius": "thin", "height": 1}
    ]
  })";
  const std::vector<Error> errors = ParseErrors(text);
  const std::vector<std::pair<std::string, ErrorCode>> expected = {
      {"/colour", ErrorCode::kSchema},
      {"/actors/0/start", ErrorCode::kInvalidScene},  // inside "rail", which comes later
      {"/actors/0/speed", ErrorCode::kInvalidValue},
      {"/actors/1/id", ErrorCode::kInvalidValue},
      {"/actors/1/goal", ErrorCode::kSchema},
      {"/obstacles/0/height", ErrorCode::kInvalidValue},
      {"/obstacles/1/size", ErrorCode::kSchema},
      {"/obstacles/2/center", ErrorCode::kInvalidValue},
      {"/obstacles/2/radius", ErrorCode::kSchema},
      {"/obstacles/2/id", ErrorCode::kSchema},
  };
  ASSERT_EQ(errors.size(), expected.size()) << test_support::Describe(errors);
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(errors[i].path, expected[i].first) << i << test_support::Describe(errors);
    EXPECT_EQ(errors[i].code, expected[i].second) << errors[i].ToString();
    EXPECT_EQ(errors[i].file, kSource);
  }
  // Same input, same errors.
  const std::vector<Error> again = ParseErrors(text);
  ASSERT_EQ(again.size(), errors.size());
  for (std::size_t i = 0; i < errors.size(); ++i) EXPECT_EQ(again[i].message, errors[i].message);
}

TEST(ParseScene, DoesNotPileErrorsOnAValueThatCouldNotBeRead) {
  // A height of the wrong type is one error, not also "expected > 0, got 0" from the placeholder;
  // a footprint that could not be read is not used to test starts.
  const std::vector<Error> errors = ParseErrors(SceneJson(
      R"({"id": "b", "shape": "box", "center": [0, 0], "size": "big", "height": "tall"})"));
  ASSERT_EQ(errors.size(), 2u) << test_support::Describe(errors);
  EXPECT_EQ(errors[0].path, "/obstacles/0/size");
  EXPECT_EQ(errors[1].path, "/obstacles/0/height");
}

TEST(ParseScene, NamesTheSourceInEveryError) {
  const Result<SceneDesc> result = ParseScene("{}", "scenes/my street.json");
  ASSERT_FALSE(result.ok());
  ASSERT_EQ(result.errors().size(), 2u);
  EXPECT_EQ(result.errors()[0].file, "scenes/my street.json");
  EXPECT_EQ(result.errors()[0].ToString(),
            R"(scenes/my street.json: /format: missing required key "format" (expected the )"
            R"(string "tauwalk.scene/1"))");
}

// --- Files --------------------------------------------------------------------------------------

TEST(LoadSceneFile, ReportsAMissingFile) {
  const std::string path = ScenePath("no_such_scene.json");
  const Result<SceneDesc> result = LoadSceneFile(path);
  ASSERT_FALSE(result.ok());
  ASSERT_EQ(result.errors().size(), 1u);
  const Error& error = result.errors()[0];
  EXPECT_EQ(error.code, ErrorCode::kIo);
  EXPECT_EQ(error.file, path);
  EXPECT_EQ(error.path, "");
  EXPECT_NE(error.message.find(path), std::string::npos) << error.message;
  EXPECT_NE(error.message.find("No such file or directory"), std::string::npos) << error.message;
}

TEST(LoadSceneFile, ReportsADirectory) {
  const Result<SceneDesc> result = LoadSceneFile(std::string(TAUWALK_SOURCE_DIR) + "/scenes");
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.errors()[0].code, ErrorCode::kIo);
  EXPECT_NE(result.errors()[0].message.find("directory"), std::string::npos)
      << result.errors()[0].message;
}

struct BadFile {
  const char* name;
  ErrorCode code;
  const char* path;
  const char* fragment;
};

void PrintTo(const BadFile& bad, std::ostream* os) { *os << bad.name; }

// bad_start_inside_box.json -> BadStartInsideBox
std::string BadFileTestName(const ::testing::TestParamInfo<BadFile>& param_info) {
  std::string name;
  bool capital = true;
  for (const char* c = param_info.param.name; *c != '\0' && *c != '.'; ++c) {
    if (*c == '_') {
      capital = true;
    } else {
      name += capital ? static_cast<char>(std::toupper(static_cast<unsigned char>(*c))) : *c;
      capital = false;
    }
  }
  return name;
}

class BadSceneFile : public ::testing::TestWithParam<BadFile> {};

// The bad_*.json files the CLI tests use: each has exactly one problem.
TEST_P(BadSceneFile, ReportsExactlyOneError) {
  const BadFile& bad = GetParam();
  const std::string path = ScenePath(bad.name);
  const Result<SceneDesc> result = LoadSceneFile(path);
  ASSERT_FALSE(result.ok());
  ASSERT_EQ(result.errors().size(), 1u) << test_support::Describe(result.errors());
  const Error& error = result.errors()[0];
  EXPECT_EQ(error.code, bad.code) << error.ToString();
  EXPECT_EQ(error.file, path);
  EXPECT_EQ(error.path, bad.path);
  EXPECT_NE(error.message.find(bad.fragment), std::string::npos) << error.message;
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, BadSceneFile,
    ::testing::Values(
        BadFile{"bad_malformed.json", ErrorCode::kSyntax, "", "line 8, column 38"},
        BadFile{"bad_negative_height.json", ErrorCode::kInvalidValue, "/obstacles/1/height",
                "expected a number > 0, got -0.2"},
        BadFile{"bad_unknown_key.json", ErrorCode::kSchema, "/obstacles/1/colour",
                "unknown key \"colour\" (expected one of: id, shape, center, size, height, "
                "yaw_deg, planned)"},
        BadFile{"bad_start_inside_box.json", ErrorCode::kInvalidScene, "/actors/0/start",
                "start [0, 0] is inside obstacle \"van\""}),
    BadFileTestName);

}  // namespace
}  // namespace tauwalk::scene
