#include "tauwalk/io/trace_json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/io_test_data.h"

namespace tauwalk::io {
namespace {

using test_support::Json;
using test_support::Keys;

class TraceJsonTest : public ::testing::Test {
 protected:
  TraceJsonTest()
      : world_(test_support::MakeTestScene()),
        run_(test_support::MakeTestRun(world_)),
        metrics_(test_support::MakeTestMetrics(world_)) {}

  std::string Text() const { return TraceToJson(world_, run_, metrics_); }
  Json Parsed() const { return Json::parse(Text()); }
  Json Walker() const { return Parsed()["actors"][0]; }

  world::World world_;
  record::RunRecord run_;
  eval::RunMetrics metrics_;
};

TEST_F(TraceJsonTest, WritesFormatSceneAndStep) {
  const Json trace = Parsed();
  EXPECT_EQ(Keys(trace), (std::vector<std::string>{"format", "scene", "dt_s", "actors"}));
  EXPECT_EQ(trace["format"], "tauwalk.trace/1");
  EXPECT_EQ(trace["scene"], "kerbside-test");
  EXPECT_EQ(trace["dt_s"].get<double>(), 0.016667);
  ASSERT_EQ(trace["actors"].size(), 2u);
  EXPECT_EQ(trace["actors"][0]["id"], "walker");
  EXPECT_EQ(trace["actors"][1]["id"], "stander");
}

TEST_F(TraceJsonTest, KeysComeInDocumentedOrder) {
  const Json walker = Walker();
  EXPECT_EQ(Keys(walker),
            (std::vector<std::string>{"id", "body", "reached_goal", "end_reason", "time_s", "goal",
                                      "route", "footsteps", "decisions", "crossings"}));
  EXPECT_EQ(Keys(walker["body"]),
            (std::vector<std::string>{"height", "eye_height", "leg_length", "foot_length",
                                      "shoulder_width", "step_length", "step_time", "step_width",
                                      "speed"}));
  EXPECT_EQ(
      Keys(walker["footsteps"][0]),
      (std::vector<std::string>{"foot", "lift_s", "land_s", "from", "to", "apex_m", "crossing"}));
  EXPECT_EQ(Keys(walker["decisions"][0]),
            (std::vector<std::string>{"obstacle", "t_s", "tau_s", "height_over_leg",
                                      "depth_over_step", "action", "reason"}));
  EXPECT_EQ(Keys(walker["crossings"][0]),
            (std::vector<std::string>{"obstacle", "lead", "lead_fraction", "trail_fraction",
                                      "lead_clearance_m", "trail_clearance_m", "lead_step",
                                      "trail_step"}));
}

TEST_F(TraceJsonTest, WritesBodyGoalAndStatus) {
  const Json walker = Walker();
  EXPECT_EQ(walker["body"]["height"].get<double>(), 1.75);
  EXPECT_EQ(walker["body"]["leg_length"].get<double>(), 0.9275);
  EXPECT_EQ(walker["body"]["step_time"].get<double>(), 0.537963);
  EXPECT_EQ(walker["body"]["speed"].get<double>(), 1.35);
  EXPECT_EQ(walker["reached_goal"], true);
  EXPECT_EQ(walker["goal"], Json::parse("[25.0, 0.0]"));
  const Json stander = Parsed()["actors"][1];
  EXPECT_EQ(stander["reached_goal"], false);
  EXPECT_EQ(stander["end_reason"], record::EndReasonName(record::EndReason::kTimeLimit));
  EXPECT_TRUE(stander["footsteps"].empty());
  EXPECT_TRUE(stander["crossings"].empty());
}

TEST_F(TraceJsonTest, WritesFootstepsInOrder) {
  const Json steps = Walker()["footsteps"];
  ASSERT_EQ(steps.size(), 4u);
  EXPECT_EQ(steps[0]["foot"], "left");
  EXPECT_EQ(steps[1]["foot"], "right");
  EXPECT_EQ(steps[0]["from"], Json::parse("[0.0, 0.05]"));
  EXPECT_EQ(steps[0]["to"], Json::parse("[0.72, 0.05]"));
  EXPECT_EQ(steps[0]["land_s"].get<double>(), 0.43);
  EXPECT_EQ(steps[1]["apex_m"].get<double>(), 0.2667);
  EXPECT_EQ(steps[0]["crossing"], false);
  EXPECT_EQ(steps[1]["crossing"], true);
}

TEST_F(TraceJsonTest, NamesDecisionObstaclesBySceneId) {
  const Json decisions = Walker()["decisions"];
  ASSERT_EQ(decisions.size(), 2u);
  EXPECT_EQ(decisions[0]["obstacle"], "post");
  EXPECT_EQ(decisions[0]["action"], "walk_around");
  EXPECT_EQ(decisions[1]["obstacle"], "can");
  EXPECT_EQ(decisions[1]["action"], "step_over");
  EXPECT_EQ(decisions[1]["t_s"].get<double>(), 4.123457);
  EXPECT_EQ(decisions[1]["height_over_leg"].get<double>(), 0.12938);
  EXPECT_EQ(decisions[1]["reason"], "0.13 L < 0.40 L");
}

TEST_F(TraceJsonTest, CrossingsComeFromMeasuredMetrics) {
  const Json crossings = Walker()["crossings"];
  ASSERT_EQ(crossings.size(), 2u);  // The record holds one planned crossing; metrics measured two.
  const Json can = crossings[0];
  EXPECT_EQ(can["obstacle"], "can");
  EXPECT_EQ(can["lead"], "right");  // footsteps[1].foot, not the record's planned kLeft.
  EXPECT_EQ(can["lead_fraction"].get<double>(), 0.801235);
  EXPECT_EQ(can["trail_fraction"].get<double>(), 0.345679);
  EXPECT_EQ(can["lead_clearance_m"].get<double>(), 0.1467);
  EXPECT_EQ(can["trail_clearance_m"].get<double>(), 0.1191);
  EXPECT_EQ(can["lead_step"], 1);
  EXPECT_EQ(can["trail_step"], 2);
}

TEST_F(TraceJsonTest, CrossingWithoutTrailSwingHasNullTrail) {
  const Json rail = Walker()["crossings"][1];
  EXPECT_EQ(rail["obstacle"], "rail");
  EXPECT_EQ(rail["lead"], "right");
  EXPECT_EQ(rail["lead_step"], 3);
  EXPECT_TRUE(rail["trail_step"].is_null());
  EXPECT_TRUE(rail["trail_fraction"].is_null());
  EXPECT_TRUE(rail["trail_clearance_m"].is_null());
}

TEST_F(TraceJsonTest, MatchesMetricsToActorsByName) {
  // metrics lists "stander" first; its contact-only figures must not land on "walker".
  EXPECT_EQ(Walker()["crossings"].size(), 2u);
  metrics_.actors.clear();
  EXPECT_TRUE(Walker()["crossings"].empty());
}

TEST_F(TraceJsonTest, NumbersAreRoundedToMicroUnits) {
  const std::string text = Text();
  EXPECT_NE(text.find("\"time_s\": 19.4,"), std::string::npos) << text;
  EXPECT_NE(text.find("\"land_s\": 1.93,"), std::string::npos) << text;
  EXPECT_NE(text.find("[2.88, -0.05]"), std::string::npos) << text;
  EXPECT_NE(text.find("\"dt_s\": 0.016667,"), std::string::npos) << text;
  EXPECT_EQ(text.find("0.0166666"), std::string::npos) << text;
}

TEST_F(TraceJsonTest, TinyNegativesAndNonFiniteNumbersStayValid) {
  run_.actors[0].footsteps[0].from = {-1e-9, 0.05};
  run_.actors[0].footsteps[0].apex_m = std::numeric_limits<double>::quiet_NaN();
  const std::string text = Text();
  EXPECT_NE(text.find("\"from\": [0.0, 0.05]"), std::string::npos) << text;
  EXPECT_EQ(text.find("-0.0,"), std::string::npos) << text;
  EXPECT_EQ(text.find("-0.0]"), std::string::npos) << text;
  const Json step = Json::parse(text)["actors"][0]["footsteps"][0];
  EXPECT_EQ(step["from"], Json::parse("[0.0, 0.05]"));
  EXPECT_TRUE(step["apex_m"].is_null());
}

TEST_F(TraceJsonTest, InvalidUtf8InNamesIsReplacedNotThrown) {
  run_.scene_name = "bad\xff name";
  std::string text;
  EXPECT_NO_THROW(text = Text());
  EXPECT_EQ(Json::parse(text)["scene"], "bad\xef\xbf\xbd name");
}

TEST_F(TraceJsonTest, IdenticalInputGivesIdenticalBytes) {
  const std::string first = Text();
  const std::string second =
      TraceToJson(world_, test_support::MakeTestRun(world_), test_support::MakeTestMetrics(world_));
  EXPECT_EQ(first, second);
  ASSERT_FALSE(first.empty());
  EXPECT_EQ(first.back(), '\n');
}

TEST_F(TraceJsonTest, WritesOneFootstepPerLine) {
  const std::string text = Text();
  EXPECT_NE(
      text.find("{\"foot\": \"left\", \"lift_s\": 0.0, \"land_s\": 0.43, \"from\": [0.0, 0.05], "
                "\"to\": [0.72, 0.05], \"apex_m\": 0.019, \"crossing\": false}"),
      std::string::npos)
      << text;
}

}  // namespace
}  // namespace tauwalk::io
