// The crowd experiments' scenes (scene/experiment_scenes.h) and the measurement lines and areas of
// tauwalk.scene/1: valid, deterministic, round-tripped, and bad measurements reported in place.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "scene/scene_test_util.h"
#include "tauwalk/scene/experiment_scenes.h"
#include "tauwalk/scene/scene_loader.h"

namespace tauwalk::scene {
namespace {

using test_support::ExpectOneError;

SceneDesc Named(const std::string& name) {
  std::optional<SceneDesc> scene = ExperimentScene(name);
  EXPECT_TRUE(scene.has_value()) << name;
  return scene.value_or(SceneDesc{});
}

TEST(ExperimentScenes, EveryStandardSceneValidatesAndRoundTrips) {
  for (const std::string& name : StandardExperimentNames()) {
    SCOPED_TRACE(name);
    const SceneDesc scene = Named(name);
    EXPECT_EQ(scene.name, name);
    const Status valid = ValidateScene(scene, name);
    EXPECT_TRUE(valid.ok()) << (valid.ok() ? "" : test_support::Describe(valid.errors()));
    EXPECT_FALSE(scene.measurements.empty());
    for (const ObstacleDesc& wall : scene.obstacles) EXPECT_EQ(wall.planned, true) << wall.id;
    for (const ActorDesc& actor : scene.actors) EXPECT_TRUE(actor.leaves_at_goal) << actor.id;
    const Result<SceneDesc> back = ParseScene(SceneToJson(scene), name);
    ASSERT_TRUE(back.ok()) << test_support::Describe(back.errors());
    test_support::ExpectSameScene(back.value(), scene, 0.5e-9);
  }
}

TEST(ExperimentScenes, SameNameSameBytes) {
  EXPECT_EQ(SceneToJson(Named("bottleneck-1.4")), SceneToJson(Named("bottleneck-1.40")));
  EXPECT_EQ(SceneToJson(Named("rimea-9")), SceneToJson(Named("rimea-9")));
}

TEST(ExperimentScenes, BottleneckHasEnoughPeopleAtMostThreePerSquareMetre) {
  for (const double b : {0.8, 1.4, 2.5}) {
    BottleneckSpec spec;
    spec.width_m = b;
    const SceneDesc scene = BottleneckScene(spec);
    const int people = static_cast<int>(scene.actors.size());
    EXPECT_GE(people, 180);
    EXPECT_GE(people, 115.0 * b);
    // The room's depth from its back wall (the one box 0.3 m along x at the far end).
    double back = 0.0;
    for (const ActorDesc& a : scene.actors) back = std::min(back, a.start.x());
    EXPECT_LE(people / (8.0 * -back), 3.0 + 1e-9) << b;
    ASSERT_EQ(scene.measurements.lines.size(), 1u);
    EXPECT_NEAR((scene.measurements.lines[0].to - scene.measurements.lines[0].from).norm(), b,
                1e-12);
  }
}

TEST(ExperimentScenes, SpeedsAndHeightsSpreadWithinTheirClips) {
  const SceneDesc scene = Named("bottleneck-1");
  double lo = 9.0, hi = 0.0, sum = 0.0;
  for (const ActorDesc& a : scene.actors) {
    lo = std::min(lo, a.speed);
    hi = std::max(hi, a.speed);
    sum += a.speed;
    EXPECT_GE(a.height, 1.5);
    EXPECT_LE(a.height, 1.95);
  }
  EXPECT_GE(lo, 0.8);
  EXPECT_LE(hi, 1.8);
  EXPECT_GT(hi - lo, 0.5);  // A spread, not one speed.
  // 180 draws of SD 0.26: the mean within 4 standard errors (0.08) of Weidmann's.
  EXPECT_NEAR(sum / static_cast<double>(scene.actors.size()), 1.34, 0.08);
}

TEST(ExperimentScenes, CorridorStartsAtTheSetDensity) {
  for (const double rho : {0.5, 2.0, 4.0}) {
    CorridorSpec spec;
    spec.density = rho;
    EXPECT_NEAR(static_cast<double>(CorridorScene(spec).actors.size()), rho * 4.0 * 20.0, 1.0) << rho;
  }
  CorridorSpec two;
  two.two_way = true;
  two.fill_m = 15.0;
  const SceneDesc scene = CorridorScene(two);
  int going_back = 0;
  for (const ActorDesc& a : scene.actors) going_back += a.goal.x() < a.start.x() ? 1 : 0;
  EXPECT_EQ(2 * going_back, static_cast<int>(scene.actors.size()));
}

TEST(ExperimentScenes, RimeaVariantsBelongToTheirTest) {
  RimeaSpec spec;
  spec.test = 9;
  spec.variant = RimeaVariant::kShort;
  EXPECT_FALSE(RimeaScene(spec).has_value());
  spec.test = 7;
  spec.variant = RimeaVariant::kDefault;
  EXPECT_FALSE(RimeaScene(spec).has_value());
  EXPECT_EQ(Named("rimea-9").measurements.lines.size(), 4u);
  EXPECT_EQ(Named("rimea-9-two-exits").measurements.lines.size(), 2u);
  EXPECT_EQ(Named("rimea-6").actors.size(), 20u);
  EXPECT_EQ(Named("rimea-15-long").actors.size(), 500u);
}

TEST(ExperimentScenes, CornerCorridorsAreClosedBehindTheirStarts) {
  // Open behind the people, RiMEA 6's and 15's corridors had a shorter way to the goals out of the
  // start and round the outside of the inner walls, and the routes took it.
  const auto walled = [](const SceneDesc& scene, const Vec2& p) {
    for (const ObstacleDesc& o : scene.obstacles) {
      if (std::abs(p.x() - o.center.x()) <= 0.5 * o.size.x() &&
          std::abs(p.y() - o.center.y()) <= 0.5 * o.size.y()) {
        return true;
      }
    }
    return false;
  };
  for (const char* name : {"rimea-6", "rimea-15"}) {
    const SceneDesc scene = Named(name);
    double widest = 0.0;  // The corridor's width: its people start between z = 0 and it.
    for (const ActorDesc& a : scene.actors) widest = std::max(widest, a.start.y());
    for (double z = 0.0; z <= widest; z += 0.1) {
      EXPECT_TRUE(walled(scene, Vec2(-0.15, z))) << name << " open behind its start at z = " << z;
    }
  }
}

TEST(ExperimentScenes, OtherNamesAreNotExperiments) {
  for (const char* name : {"bottleneck-", "bottleneck-0.1", "bottleneck-1e0", "bottleneck-inf",
                           "corridor-1way-9", "corridor-3way-1", "rimea-2", "rimea-9-x"}) {
    EXPECT_FALSE(ExperimentScene(name).has_value()) << name;
  }
}


std::string WithMeasurements(std::string_view measurements) {
  std::string text = test_support::SceneJson("");
  text.insert(text.size() - 1, std::string(", \"measurements\": ") + std::string(measurements));
  return text;
}

TEST(SceneMeasurements, AreReadAndWrittenBack) {
  const Result<SceneDesc> scene = ParseScene(
      WithMeasurements(R"({"lines": [{"id": "door", "from": [0, -0.5], "to": [0, 0.5]}],
                          "areas": [{"id": "front", "center": [-0.5, 0], "size": [1, 2]}]})"),
      "t.json");
  ASSERT_TRUE(scene.ok()) << test_support::Describe(scene.errors());
  ASSERT_EQ(scene->measurements.lines.size(), 1u);
  EXPECT_EQ(scene->measurements.lines[0].id, "door");
  EXPECT_EQ(scene->measurements.lines[0].to, Vec2(0, 0.5));
  ASSERT_EQ(scene->measurements.areas.size(), 1u);
  EXPECT_EQ(scene->measurements.areas[0].size, Vec2(1, 2));
  const std::string text = SceneToJson(scene.value());
  EXPECT_NE(text.find("\"measurements\": {"), std::string::npos) << text;
  const Result<SceneDesc> back = ParseScene(text, "back.json");
  ASSERT_TRUE(back.ok());
  test_support::ExpectSameScene(back.value(), scene.value(), 0.0);
}

TEST(SceneMeasurements, NoneWrittenWhenNoneNamed) {
  const Result<SceneDesc> scene = ParseScene(test_support::SceneJson(""), "t.json");
  ASSERT_TRUE(scene.ok());
  EXPECT_EQ(SceneToJson(scene.value()).find("measurements"), std::string::npos);
}

TEST(SceneMeasurements, BadOnesAreReportedWithTheirPath) {
  ExpectOneError(WithMeasurements(R"({"line": []})"), ErrorCode::kSchema, "/measurements/line",
                 {"unknown key \"line\"", "lines, areas"});
  ExpectOneError(WithMeasurements(R"({"lines": [{"id": "a", "from": [0, 0]}]})"),
                 ErrorCode::kSchema, "/measurements/lines/0/to", {"missing required key \"to\""});
  ExpectOneError(WithMeasurements(R"({"lines": [{"id": "a", "from": [1, 2], "to": [1, 2]}]})"),
                 ErrorCode::kInvalidValue, "/measurements/lines/0/to", {"length > 0"});
  ExpectOneError(
      WithMeasurements(R"({"areas": [{"id": "a", "center": [0, 0], "size": [0, 2]}]})"),
      ErrorCode::kInvalidValue, "/measurements/areas/0/size", {"> 0"});
  ExpectOneError(
      WithMeasurements(R"({"areas": [{"id": "a", "center": [0, 0], "size": [1, 1], "yaw": 3}]})"),
      ErrorCode::kSchema, "/measurements/areas/0/yaw", {"unknown key", "id, center, size"});
  ExpectOneError(WithMeasurements(R"({"lines": [{"id": "a", "from": [0, 0], "to": [1, 0]}],
                                      "areas": [{"id": "a", "center": [0, 0], "size": [1, 1]}]})"),
                 ErrorCode::kInvalidValue, "/measurements/areas/0/id",
                 {"unique measurement id", "/measurements/lines/0"});
  ExpectOneError(WithMeasurements(R"([1])"), ErrorCode::kSchema, "/measurements",
                 {"\"lines\" and \"areas\""});
}

}  // namespace
}  // namespace tauwalk::scene
