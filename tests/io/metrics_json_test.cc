#include "tauwalk/io/metrics_json.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "io/io_test_data.h"
#include "tauwalk/eval/steerbench.h"

namespace tauwalk::io {
namespace {

using test_support::Json;
using test_support::Keys;

class MetricsJsonTest : public ::testing::Test {
 protected:
  MetricsJsonTest()
      : world_(test_support::MakeTestScene()), metrics_(test_support::MakeTestMetrics(world_)) {}

  std::string Text() const { return MetricsToJson(metrics_); }
  Json Parsed() const { return Json::parse(Text()); }
  // MakeTestMetrics lists "stander" first, "walker" second.
  Json Walker() const { return Parsed()["actors"][1]; }

  world::World world_;
  eval::RunMetrics metrics_;
};

TEST_F(MetricsJsonTest, WritesTotalsAndSummaries) {
  const Json metrics = Parsed();
  EXPECT_EQ(Keys(metrics),
            (std::vector<std::string>{"format", "actors_reached_goal", "step_overs", "walk_arounds",
                                      "contacts", "crossing_fractions", "clearances_m", "actors"}));
  EXPECT_EQ(metrics["format"], "tauwalk.metrics/1");
  EXPECT_EQ(metrics["actors_reached_goal"], 1);
  EXPECT_EQ(metrics["step_overs"], 1);
  EXPECT_EQ(metrics["walk_arounds"], 1);
  EXPECT_EQ(metrics["contacts"], 1);
  const Json lead = metrics["crossing_fractions"]["lead"];
  EXPECT_EQ(Keys(lead), (std::vector<std::string>{"count", "mean", "min", "max"}));
  EXPECT_EQ(lead["count"], 2);
  EXPECT_EQ(lead["mean"].get<double>(), 0.795617);
  EXPECT_EQ(lead["min"].get<double>(), 0.79);
  EXPECT_EQ(lead["max"].get<double>(), 0.801235);
  EXPECT_EQ(metrics["clearances_m"]["trail"]["mean"].get<double>(), 0.1191);
}

TEST_F(MetricsJsonTest, WritesPerActorFiguresInOrder) {
  const Json walker = Walker();
  EXPECT_EQ(Keys(walker),
            (std::vector<std::string>{
                "id", "reached_goal", "time_s", "goal_distance_m", "gait", "step_overs",
                "walk_arounds", "crossings", "crossing_fractions", "clearances_m",
                "normal_swing_min_clearance_m", "walk_around_min_side_clearance_m", "contacts"}));
  EXPECT_EQ(walker["id"], "walker");
  EXPECT_EQ(walker["time_s"].get<double>(), 19.4);
  EXPECT_EQ(walker["goal_distance_m"].get<double>(), 0.012346);
  EXPECT_EQ(walker["normal_swing_min_clearance_m"].get<double>(), 0.019);
  EXPECT_EQ(walker["walk_around_min_side_clearance_m"].get<double>(), 0.3012);
  EXPECT_EQ(walker["crossing_fractions"]["trail"]["count"], 1);
}

TEST_F(MetricsJsonTest, WritesEveryGaitFigure) {
  const Json gait = Walker()["gait"];
  EXPECT_EQ(Keys(gait),
            (std::vector<std::string>{
                "steps", "distance_m", "walking_time_s", "speed_mps", "cadence_steps_per_min",
                "step_length_median_m", "step_length_min_m", "step_length_max_m",
                "step_width_median_m", "stance_fraction", "double_support_fraction"}));
  EXPECT_EQ(gait["steps"], 4);
  EXPECT_EQ(gait["speed_mps"].get<double>(), 1.492228);
  EXPECT_EQ(gait["cadence_steps_per_min"].get<double>(), 124.352332);
  EXPECT_EQ(gait["step_length_min_m"].get<double>(), 0.72);
  EXPECT_EQ(gait["step_length_max_m"].get<double>(), 0.72);
}

TEST_F(MetricsJsonTest, WritesCrossingsByObstacleName) {
  const Json crossings = Walker()["crossings"];
  ASSERT_EQ(crossings.size(), 2u);
  const Json can = crossings[0];
  EXPECT_EQ(Keys(can),
            (std::vector<std::string>{"obstacle", "obstacle_height_m", "lead_step", "trail_step",
                                      "lead_fraction", "trail_fraction", "lead_clearance_m",
                                      "trail_clearance_m", "adjusted_steps_before"}));
  EXPECT_EQ(can["obstacle"], "can");
  EXPECT_EQ(can["obstacle_height_m"].get<double>(), 0.12);
  EXPECT_EQ(can["lead_fraction"].get<double>(), 0.801235);
  EXPECT_EQ(can["adjusted_steps_before"], Json::parse("[0, 1]"));
}

TEST_F(MetricsJsonTest, CrossingWithoutTrailSwingHasNullTrail) {
  const Json rail = Walker()["crossings"][1];
  EXPECT_EQ(rail["lead_step"], 3);
  EXPECT_TRUE(rail["trail_step"].is_null());
  EXPECT_TRUE(rail["trail_fraction"].is_null());
  EXPECT_TRUE(rail["trail_clearance_m"].is_null());
  EXPECT_EQ(rail["adjusted_steps_before"], Json::array());
}

TEST_F(MetricsJsonTest, WritesContacts) {
  const Json stander = Parsed()["actors"][0];
  ASSERT_EQ(stander["contacts"].size(), 1u);
  const Json contact = stander["contacts"][0];
  EXPECT_EQ(Keys(contact), (std::vector<std::string>{"obstacle", "kind", "t_s", "depth_m"}));
  EXPECT_EQ(contact["obstacle"], "post");
  EXPECT_EQ(contact["kind"], eval::ContactKindName(eval::ContactKind::kBody));
  EXPECT_EQ(contact["depth_m"].get<double>(), 0.033333);
}

TEST_F(MetricsJsonTest, IdenticalInputGivesIdenticalBytes) {
  const std::string first = Text();
  EXPECT_EQ(first, MetricsToJson(test_support::MakeTestMetrics(world_)));
  ASSERT_FALSE(first.empty());
  EXPECT_EQ(first.back(), '\n');
}

// Animation figures as MeasureAnimation would give them, made up so each one is recognisable.
eval::AnimationMetrics MakeAnimation() {
  eval::AnimationMetrics a;
  a.frames = 1165;
  a.fps = 60.0;
  a.contacts_left = 14;
  a.contacts_right = 13;
  a.skate_mm = {27, 0.31234567, 0.0, 0.9};
  a.normal_steps = 19;
  a.knee_swing_peak_deg = 64.1234567;
  a.knee_loading_peak_deg = 17.5;
  a.knee_min_deg = 1.25;
  a.knee_speed_max_deg_per_s = 410.0;
  a.hip_flexion_max_deg = 27.0;
  a.hip_angle_min_deg = -9.5;
  a.ankle_toe_off_plantarflexion_deg = 22.0;
  a.stance_fraction = 0.61;
  a.double_support_fraction = 0.22;
  a.min_toe_clearance_m = 0.0191;
  a.crossings = {{"can", 0.12, 0.16, std::nullopt}};
  a.lead_clearance_m = {1, 0.16, 0.16, 0.16};
  a.joints_inside = {{"post", "LeftHand_end", 120, 2.0, 0.004}};
  return a;
}

TEST_F(MetricsJsonTest, WithoutAnimationFiguresThereIsNoAnimationBlock) {
  EXPECT_FALSE(Walker().contains("animation"));
  EXPECT_EQ(Text(), MetricsToJson(metrics_, {}));
}

TEST_F(MetricsJsonTest, WritesAnimationFiguresPerActor) {
  // Only the first actor ("stander") has animation figures.
  const Json parsed = Json::parse(MetricsToJson(metrics_, {MakeAnimation()}));
  EXPECT_FALSE(parsed["actors"][1].contains("animation"));
  const Json stander = parsed["actors"][0];
  EXPECT_EQ(Keys(stander).back(), "animation");
  const Json a = stander["animation"];
  EXPECT_EQ(Keys(a),
            (std::vector<std::string>{
                "frames", "fps", "contacts", "skate_mm", "normal_steps", "knee", "hip",
                "ankle_toe_off_plantarflexion_deg", "stance_fraction", "double_support_fraction",
                "min_toe_clearance_m", "crossings", "clearances_m", "joints_inside"}));
  EXPECT_EQ(a["frames"], 1165);
  EXPECT_EQ(a["contacts"], Json::parse(R"({"left": 14, "right": 13})"));
  EXPECT_EQ(Keys(a["skate_mm"]), (std::vector<std::string>{"count", "mean", "min", "max"}));
  EXPECT_EQ(a["skate_mm"]["mean"].get<double>(), 0.312346);  // rounded to 1e-6
  EXPECT_EQ(Keys(a["knee"]), (std::vector<std::string>{"swing_peak_deg", "loading_peak_deg",
                                                       "min_deg", "speed_max_deg_per_s"}));
  EXPECT_EQ(a["knee"]["swing_peak_deg"].get<double>(), 64.123457);
  EXPECT_EQ(Keys(a["hip"]), (std::vector<std::string>{"flexion_max_deg", "angle_min_deg"}));
  EXPECT_EQ(a["hip"]["angle_min_deg"].get<double>(), -9.5);
  EXPECT_EQ(a["min_toe_clearance_m"].get<double>(), 0.0191);
  ASSERT_EQ(a["crossings"].size(), 1u);
  const Json can = a["crossings"][0];
  EXPECT_EQ(Keys(can), (std::vector<std::string>{"obstacle", "obstacle_height_m",
                                                 "lead_clearance_m", "trail_clearance_m"}));
  EXPECT_EQ(can["lead_clearance_m"].get<double>(), 0.16);
  EXPECT_TRUE(can["trail_clearance_m"].is_null());
  EXPECT_EQ(a["clearances_m"]["lead"]["count"], 1);
  EXPECT_EQ(a["clearances_m"]["trail"]["count"], 0);
  ASSERT_EQ(a["joints_inside"].size(), 1u);
  EXPECT_EQ(Keys(a["joints_inside"][0]),
            (std::vector<std::string>{"obstacle", "joint", "frame", "t_s", "depth_m"}));
  EXPECT_EQ(a["joints_inside"][0]["joint"], "LeftHand_end");
}

TEST_F(MetricsJsonTest, AnimationFiguresGiveIdenticalBytes) {
  EXPECT_EQ(MetricsToJson(metrics_, {MakeAnimation(), MakeAnimation()}),
            MetricsToJson(test_support::MakeTestMetrics(world_), {MakeAnimation(), MakeAnimation()}));
}

// SteerBench scores as ScoreSteerBench would give them, made up so each one is recognisable.
eval::SteerBenchScores MakeSteerBench() {
  eval::SteerBenchScores s;
  s.max_height_over_leg = 0.4;
  eval::SteerBenchActorScore walker;
  walker.id = "walker";
  walker.body_radius_m = 0.226625;
  walker.obstacle_collisions = 1;
  walker.actor_collisions = 0;
  walker.time_s = 19.4;
  walker.distance_m = 25.1234567;
  walker.reference = eval::ReferencePath::kStraightLine;
  walker.reference_length_m = 25.0;
  walker.length_ratio = 1.00493827;
  walker.effort_j_per_kg = 88.5;
  walker.kinetic_energy_sum = 353.2;
  walker.acceleration_sum = 41.0;
  walker.total_acceleration_mps = 2.05;
  walker.speed_change_mps = 1.5;
  walker.degrees_turned_deg = 12.5;
  walker.composite02 = 463.6;
  walker.collision_events = {{eval::SteerBenchCollisionKind::kObstacle, "post", 4.3, 0.0266}};
  s.actors = {walker};
  s.mean.actors = 1;
  s.mean.collisions = 1.0;
  s.mean.obstacle_collisions = 1.0;
  s.mean.time_s = 19.4;
  s.mean.composite02 = 463.6;
  return s;
}

TEST_F(MetricsJsonTest, WithoutSteerBenchScoresThereIsNoSteerBenchBlock) {
  EXPECT_FALSE(Parsed().contains("steerbench"));
  EXPECT_EQ(Text(), MetricsToJson(metrics_, {}, nullptr));
}

TEST_F(MetricsJsonTest, WritesSteerBenchBlockAfterActors) {
  const eval::SteerBenchScores scores = MakeSteerBench();
  const Json parsed = Json::parse(MetricsToJson(metrics_, {}, &scores));
  EXPECT_EQ(Keys(parsed).back(), "steerbench");
  const Json sb = parsed["steerbench"];
  EXPECT_EQ(Keys(sb),
            (std::vector<std::string>{"sample_rate_hz", "obstacle_min_height_over_leg", "counted",
                                      "composite02_weights", "mean", "actors"}));
  EXPECT_EQ(sb["sample_rate_hz"].get<double>(), 20.0);
  EXPECT_EQ(sb["obstacle_min_height_over_leg"].get<double>(), 0.4);
  // Says what the collisions count, and that what can be stepped over is not among it.
  const std::string counted = sb["counted"].get<std::string>();
  EXPECT_NE(counted.find("cannot step over"), std::string::npos);
  EXPECT_NE(counted.find("can step over are not counted"), std::string::npos);
  EXPECT_EQ(sb["composite02_weights"],
            Json::parse(R"({"collisions": 50.0, "time_s": 1.0, "kinetic_energy_sum": 1.0,
                            "acceleration_sum": 1.0})"));
  const Json mean = sb["mean"];
  EXPECT_EQ(Keys(mean), (std::vector<std::string>{
                            "actors", "collisions", "obstacle_collisions", "actor_collisions",
                            "time_s", "distance_m", "length_ratio", "effort_j_per_kg",
                            "kinetic_energy_sum", "acceleration_sum", "total_acceleration_mps",
                            "speed_change_mps", "degrees_turned_deg", "composite02"}));
  EXPECT_EQ(mean["actors"], 1);
  EXPECT_EQ(mean["composite02"].get<double>(), 463.6);
  ASSERT_EQ(sb["actors"].size(), 1u);
  const Json walker = sb["actors"][0];
  EXPECT_EQ(
      Keys(walker),
      (std::vector<std::string>{
          "id", "body_radius_m", "collisions", "obstacle_collisions", "actor_collisions", "time_s",
          "distance_m", "reference", "reference_length_m", "length_ratio", "effort_j_per_kg",
          "kinetic_energy_sum", "acceleration_sum", "total_acceleration_mps", "speed_change_mps",
          "degrees_turned_deg", "composite02", "collision_events"}));
  EXPECT_EQ(walker["id"], "walker");
  EXPECT_EQ(walker["collisions"], 1);
  EXPECT_EQ(walker["reference"], "straight_line");
  EXPECT_EQ(walker["distance_m"].get<double>(), 25.123457);  // rounded to 1e-6
  ASSERT_EQ(walker["collision_events"].size(), 1u);
  const Json event = walker["collision_events"][0];
  EXPECT_EQ(Keys(event), (std::vector<std::string>{"kind", "with", "t_s", "depth_m"}));
  EXPECT_EQ(event["kind"], "obstacle");
  EXPECT_EQ(event["with"], "post");
}

TEST_F(MetricsJsonTest, SteerBenchScoresOfARecordGiveIdenticalBytes) {
  // Scored from the hand-made run itself, twice.
  const record::RunRecord run = test_support::MakeTestRun(world_);
  const eval::SteerBenchScores a = eval::ScoreSteerBench(world_, run);
  const eval::SteerBenchScores b = eval::ScoreSteerBench(world_, run);
  const std::string text = MetricsToJson(metrics_, {}, &a);
  EXPECT_EQ(text, MetricsToJson(metrics_, {}, &b));
  EXPECT_EQ(Json::parse(text)["steerbench"]["actors"].size(), run.actors.size());
}

TEST_F(MetricsJsonTest, EmptyRunIsValid) {
  const Json metrics = Json::parse(MetricsToJson(eval::RunMetrics{}));
  EXPECT_EQ(metrics["actors"], Json::array());
  EXPECT_EQ(metrics["crossing_fractions"]["lead"]["count"], 0);
}

// Read back, the figures write the same bytes again: the reader takes every field the writer wrote.
TEST_F(MetricsJsonTest, ReadBackWritesTheSameBytes) {
  eval::AnimationMetrics posed;
  posed.frames = 120;
  posed.fps = 60.0;
  posed.knee_swing_peak_deg = 63.25;
  posed.hip_angle_min_deg = -9.5;
  posed.skate_mm = {4, 0.2, 0.0, 0.6};
  posed.crossings.push_back({"can", 0.12, 0.16, std::nullopt});
  posed.joints_inside.push_back({"can", "LeftToeBase_end", 30, 0.5, 0.01});
  const std::vector<std::optional<eval::AnimationMetrics>> animation = {std::nullopt, posed};
  const std::string text = MetricsToJson(metrics_, animation);
  const Result<MetricsDocument> doc = MetricsFromJson(text, "metrics.json");
  ASSERT_TRUE(doc.ok()) << doc.errors().front().ToString();
  EXPECT_EQ(MetricsToJson(doc->metrics, doc->animation), text);
  EXPECT_FALSE(doc->animation[0].has_value());
  EXPECT_TRUE(doc->animation[1].has_value());
}

TEST_F(MetricsJsonTest, ReaderNamesTheFileAndThePathOfWhatIsWrong) {
  Json json = Parsed();
  json["actors"][1]["gait"].erase("speed_mps");
  json["actors"][0]["reached_goal"] = "yes";
  const Result<MetricsDocument> doc = MetricsFromJson(json.dump(), "out/metrics.json");
  ASSERT_FALSE(doc.ok());
  ASSERT_EQ(doc.errors().size(), 2u);
  EXPECT_EQ(doc.errors()[0].ToString(),
            "out/metrics.json: /actors/0/reached_goal: expected true or false");
  EXPECT_EQ(doc.errors()[1].ToString(),
            "out/metrics.json: /actors/1/gait/speed_mps: expected a key \"speed_mps\"");
  EXPECT_EQ(MetricsFromJson("{", "m.json").errors()[0].code, ErrorCode::kSyntax);
  EXPECT_EQ(MetricsFromJson(R"({"format": "other", "actors": []})", "m.json").errors()[0].code,
            ErrorCode::kSchema);
}

}  // namespace
}  // namespace tauwalk::io
