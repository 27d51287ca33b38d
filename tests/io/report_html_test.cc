#include "tauwalk/io/report_html.h"

#include <gtest/gtest.h>

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "io/io_test_data.h"
#include "support/obstacles.h"

namespace tauwalk::io {
namespace {

// How often `needle` occurs in `text`.
std::size_t Count(std::string_view text, std::string_view needle) {
  std::size_t n = 0;
  for (std::size_t at = text.find(needle); at != std::string_view::npos;
       at = text.find(needle, at + needle.size())) {
    ++n;
  }
  return n;
}

// The start tag of the map element whose <title> begins with `title` ("" when there is none).
std::string ElementWithTitle(const std::string& html, const std::string& title) {
  const std::size_t at = html.find("<title>" + title);
  if (at == std::string::npos) return {};
  const std::size_t open = html.rfind('<', at - 1);
  return html.substr(open, at - open);
}

class ReportHtmlTest : public ::testing::Test {
 protected:
  ReportHtmlTest()
      : world_(testing::MakeTestScene()),
        run_(testing::MakeTestRun(world_)),
        metrics_(testing::MakeTestMetrics(world_)) {
    run_.actors[0].route = {{0.0, 0.0}, {10.0, -0.5}, {25.0, 0.0}};
    run_.actors[0].stance_left = {0.0, -0.05};
    run_.actors[0].stance_right = {0.0, 0.05};
  }

  std::string Html(const ReportOptions& options = {}) const {
    return ReportToHtml(world_, run_, metrics_, nullptr, {}, options);
  }

  std::size_t FootstepCount() const {
    std::size_t n = 0;
    for (const sim::ActorRecord& actor : run_.actors) n += actor.footsteps.size();
    return n;
  }

  world::World world_;
  sim::RunRecord run_;
  eval::RunMetrics metrics_;
};

TEST_F(ReportHtmlTest, IsSelfContained) {
  const std::string html = Html();
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  for (const char* banned : {"http://", "https://", "src=", "<link", "href=", "<script", "url("}) {
    EXPECT_EQ(html.find(banned), std::string::npos) << banned;
  }
  EXPECT_NE(html.find("<meta charset=\"utf-8\">"), std::string::npos);
}

TEST_F(ReportHtmlTest, TitleBlockNamesSceneActorsGoalsAndDuration) {
  const std::string html = Html();
  EXPECT_NE(html.find("<h1>tauwalk run: kerbside-test</h1>"), std::string::npos);
  EXPECT_NE(html.find("2 actors"), std::string::npos);
  EXPECT_NE(html.find("1 of 2 reached the goal"), std::string::npos);
  EXPECT_NE(html.find("run 60.00 s"), std::string::npos);  // The stander timed out at 60 s.
}

TEST_F(ReportHtmlTest, HasExactlyOneSvgMap) {
  const std::string html = Html();
  EXPECT_EQ(Count(html, "<svg"), 1u);
  EXPECT_EQ(Count(html, "</svg>"), 1u);
  EXPECT_EQ(Count(html, "<svg class=\"map\""), 1u);
}

TEST_F(ReportHtmlTest, OneFootprintPerFootstepLeftAndRightApart) {
  const std::string html = Html();
  std::size_t left = 0, right = 0;
  for (const sim::ActorRecord& actor : run_.actors) {
    for (const sim::Footstep& step : actor.footsteps)
      ++(step.foot == sim::Foot::kLeft ? left : right);
  }
  ASSERT_GT(left, 0u);
  ASSERT_GT(right, 0u);
  EXPECT_EQ(Count(html, "<path class=\"fl\""), left);
  EXPECT_EQ(Count(html, "<path class=\"fr\""), right);
  EXPECT_EQ(left + right, FootstepCount());
  // Drawn apart: filled and outlined.
  EXPECT_NE(html.find(".fl{fill:currentColor}"), std::string::npos);
  EXPECT_NE(html.find(".fr{fill:#fff;stroke:currentColor"), std::string::npos);
}

TEST_F(ReportHtmlTest, FootprintSitsAtTheLandingPointAndPointsAlongItsYaw) {
  // One footstep landing at (2, 1) facing +X, foot 0.4 m: heel corners 0.19 m behind, the ball
  // 0.1 m ahead, the toe tip 0.21 m ahead; the walker's left (-Z) is up the page (smaller y).
  run_.actors[0].footsteps.resize(1);
  run_.actors[0].footsteps[0].to = {2.0, 1.0};
  run_.actors[0].footsteps[0].to_yaw = 0.0;
  run_.actors[0].body.foot_length = 0.4;
  EXPECT_NE(Html().find("<path class=\"fl\" d=\"M181 95l29-3 11 8-11 8-29-3z\"/>"),
            std::string::npos);
  // Turned by +90°: facing -Z, up the page; the toe tip is 0.21 m up from the centre.
  run_.actors[0].footsteps[0].to_yaw = kPi / 2.0;
  EXPECT_NE(Html().find("<path class=\"fl\" d=\"M195 119l-3-29 8-11 8 11-3 29z\"/>"),
            std::string::npos);
}

TEST_F(ReportHtmlTest, OneRoutePolylinePerActor) {
  const std::string html = Html();
  EXPECT_EQ(Count(html, "<polyline class=\"route\""), run_.actors.size());
  EXPECT_NE(html.find("points=\"0,0 1000,-50 2500,0\""), std::string::npos);
}

TEST_F(ReportHtmlTest, OneLabelPerDecision) {
  const std::string html = Html();
  std::size_t decisions = 0;
  for (const sim::ActorRecord& actor : run_.actors) decisions += actor.decisions.size();
  ASSERT_EQ(decisions, 2u);
  EXPECT_EQ(Count(html, "<g class=\"decision\">"), decisions);
  // Name, action, τ and H/L with two decimals.
  EXPECT_NE(html.find("can: step over, τ 1.00 s, H/L 0.13"), std::string::npos) << html;
  EXPECT_NE(html.find("post: walk around, τ 2.90 s, H/L 3.77"), std::string::npos);
}

TEST_F(ReportHtmlTest, LabelsOnlyTheFirstActorsWhenAsked) {
  run_.actors[1].decisions = run_.actors[0].decisions;
  ReportOptions options;
  options.labelled_actors = 1;
  const std::string html = Html(options);
  EXPECT_EQ(Count(html, "<g class=\"decision\">"), run_.actors[0].decisions.size());
  EXPECT_NE(html.find("labelled for the first 1 of 2 actors"), std::string::npos);
}

TEST_F(ReportHtmlTest, ColoursObstaclesByWhatWasDoneWithThem) {
  const std::string html = Html();
  // The can: a step-over decision and a measured crossing; the rail: a measured crossing only.
  EXPECT_EQ(ElementWithTitle(html, "can:").rfind("<circle class=\"ob step\"", 0), 0u) << html;
  EXPECT_EQ(ElementWithTitle(html, "rail:").rfind("<rect class=\"ob step\"", 0), 0u);
  EXPECT_EQ(ElementWithTitle(html, "post:").rfind("<circle class=\"ob around\"", 0), 0u);
  // A legend names every class.
  for (const char* entry :
       {"stepped over", "walked around", "planned around by the route", "untouched or other"}) {
    EXPECT_NE(html.find(entry), std::string::npos) << entry;
  }
}

TEST_F(ReportHtmlTest, PlannedAndUntouchedObstacles) {
  scene::SceneDesc scene = testing::MakeTestScene();
  scene.obstacles.push_back(test_support::BoxObstacle("shop", {10.0, 6.0}, {12.0, 4.0}, 6.0));
  scene.obstacles.push_back(test_support::CylinderObstacle("bin", {20.0, 3.0}, 0.3, 1.0));
  const world::World world(scene);
  const std::string html =
      ReportToHtml(world, testing::MakeTestRun(world), testing::MakeTestMetrics(world));
  EXPECT_EQ(ElementWithTitle(html, "shop:").rfind("<rect class=\"ob planned\"", 0), 0u) << html;
  EXPECT_EQ(ElementWithTitle(html, "bin:").rfind("<circle class=\"ob other\"", 0), 0u);
}

TEST_F(ReportHtmlTest, YawedBoxIsRotatedCounterClockwiseOnThePage) {
  // The rail's yaw is +20°: +X turns toward -Z, up the page, which SVG's clockwise rotate writes
  // as -20.
  const std::string element = ElementWithTitle(Html(), "rail:");
  EXPECT_NE(element.find("transform=\"translate(1400 0) rotate(-20.000)\""), std::string::npos)
      << element;
  EXPECT_NE(element.find("width=\"6.00\" height=\"200.00\""), std::string::npos) << element;
}

TEST_F(ReportHtmlTest, EscapesNamesFromTheScene) {
  const std::string nasty = "a<b&\"c\"";
  scene::SceneDesc scene = testing::MakeTestScene();
  scene.obstacles[1].id = nasty;  // The can.
  const world::World world(scene);
  sim::RunRecord run = testing::MakeTestRun(world);
  run.scene_name = nasty;
  run.actors[0].name = nasty;
  eval::RunMetrics metrics = testing::MakeTestMetrics(world);
  std::vector<ReportRealismTable> realism = {{nasty, 1, 2, {{nasty, "1 m", "<2", "within", "&"}}}};
  const std::string html = ReportToHtml(world, run, metrics, nullptr, realism);
  EXPECT_EQ(html.find(nasty), std::string::npos);
  EXPECT_EQ(html.find("<2"), std::string::npos);
  EXPECT_NE(html.find("a&lt;b&amp;&quot;c&quot;"), std::string::npos);
  EXPECT_NE(html.find("<h1>tauwalk run: a&lt;b&amp;&quot;c&quot;</h1>"), std::string::npos);
  EXPECT_NE(html.find("<title>a&lt;b&amp;&quot;c&quot;: 0.12 m high"), std::string::npos);
}

TEST_F(ReportHtmlTest, SameInputSameBytes) {
  eval::SteerBenchScores scores;
  scores.mean.actors = 2;
  std::vector<ReportRealismTable> realism = {
      {"walker", 1, 1, {{"Walking speed", "1.33 m/s", "1.27–1.46 m/s", "within", "§3"}}}};
  const std::string a = ReportToHtml(world_, run_, metrics_, &scores, realism);
  const std::string b = ReportToHtml(world_, run_, metrics_, &scores, realism);
  EXPECT_EQ(a, b);
  EXPECT_FALSE(a.empty());
}

TEST_F(ReportHtmlTest, RealismTablesAndSteerBenchScores) {
  eval::SteerBenchScores scores;
  scores.mean.actors = 2;
  scores.mean.composite02 = 123.456;
  scores.mean.collisions = 0.5;
  scores.mean.time_s = 19.4;
  scores.mean.effort_j_per_kg = 61.23;
  scores.mean.length_ratio = 1.0234;
  std::vector<ReportRealismTable> realism = {
      {"walker",
       1,
       2,
       {{"Walking speed", "1.33 m/s", "1.27–1.46 m/s", "within", "§3 Comfortable gait speed"},
        {"Cadence", "130.0 steps/min", "117 ± 9 steps/min", "outside", "§3 Self-selected"}}},
      {"stander", 0, 0, {}}};
  ReportOptions options;
  options.detailed_realism_actors = 1;
  const std::string html = ReportToHtml(world_, run_, metrics_, &scores, realism, options);
  EXPECT_NE(html.find("<td class=\"n\">123.5</td><td class=\"n\">0.50</td><td class=\"n\">19.40"
                      "</td><td class=\"n\">61.2</td><td class=\"n\">1.023</td>"),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("walker: 1 of 2 figures within the human reference range"),
            std::string::npos);
  EXPECT_NE(html.find("<td class=\"outside\">outside</td>"), std::string::npos);
  EXPECT_NE(html.find("<td>1.27–1.46 m/s</td>"), std::string::npos);
  // The second actor only as a tally line.
  EXPECT_NE(html.find("<tr><td>stander</td><td class=\"n\">0</td><td class=\"n\">0</td></tr>"),
            std::string::npos);
  // No scores, no realism: no sections.
  const std::string bare = Html();
  EXPECT_EQ(bare.find("SteerBench"), std::string::npos);
  EXPECT_EQ(bare.find("Realism"), std::string::npos);
}

TEST_F(ReportHtmlTest, ThousandActorsStayUnderFiveMegabytes) {
  // 1000 actors of 170 footsteps, a route and two decisions each: a SteerSuite hallway's walks
  // (hallway-two-way's 200 actors take 170 steps each on average) for a thousand.
  constexpr int kActors = 1000, kSteps = 170;
  sim::RunRecord run;
  run.scene_name = "crowd";
  run.dt_s = 1.0 / 60.0;
  const sim::ActorRecord& model = run_.actors[0];
  for (int a = 0; a < kActors; ++a) {
    sim::ActorRecord actor = model;
    actor.name = "agent" + std::to_string(a);
    actor.footsteps.clear();
    const double z = -50.0 + 0.1 * a;
    for (int s = 0; s < kSteps; ++s) {
      sim::Footstep step;
      step.foot = s % 2 == 0 ? sim::Foot::kLeft : sim::Foot::kRight;
      step.to = {-60.0 + 0.7 * s + 0.001 * a, z + (s % 2 == 0 ? -0.05 : 0.05)};
      step.to_yaw = 0.01 * a;
      actor.footsteps.push_back(step);
    }
    actor.route = {{-60.0, z}, {0.0, z + 1.0}, {60.0, z}};
    run.actors.push_back(actor);
  }
  const std::string html = ReportToHtml(world_, run, metrics_);
  EXPECT_LT(html.size(), 5u * 1000u * 1000u);
  RecordProperty("bytes", static_cast<int>(html.size()));
  // Footprints for whole actors within the budget, the walked path for the others: all are shown.
  const std::size_t marked = ReportOptions().max_footprints / kSteps;
  EXPECT_EQ(Count(html, "<path class=\"fl\"") + Count(html, "<path class=\"fr\""), marked * kSteps);
  EXPECT_EQ(Count(html, "<path class=\"walked\""), kActors - marked);
  EXPECT_EQ(Count(html, "<polyline class=\"route\""), static_cast<std::size_t>(kActors));
  EXPECT_NE(html.find("Footprints for the first " + std::to_string(marked) + " of 1000 actors"),
            std::string::npos);
  // Labels for the first 20 actors only.
  EXPECT_EQ(Count(html, "<g class=\"decision\">"), 20u * model.decisions.size());
}

}  // namespace
}  // namespace tauwalk::io
