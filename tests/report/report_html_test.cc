#include "tauwalk/report/report_html.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "io/io_test_data.h"
#include "support/obstacles.h"
#include "tauwalk/sim/simulation.h"

namespace tauwalk::report {
namespace {

// A realism row as the report shows it: only the texts and the status matter to it.
eval::RealismRow RealismRow(std::string figure, std::string measured, std::string reference,
                            eval::RealismStatus status, std::string source) {
  eval::RealismRow row;
  row.figure = std::move(figure);
  row.measured = std::move(measured);
  row.range.reference = std::move(reference);
  row.range.source = std::move(source);
  row.status = status;
  return row;
}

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
      : world_(test_support::MakeTestScene()),
        run_(test_support::MakeTestRun(world_)),
        metrics_(test_support::MakeTestMetrics(world_)) {
    run_.actors[0].route = {{0.0, 0.0}, {10.0, -0.5}, {25.0, 0.0}};
    run_.actors[0].stance_left = {0.0, -0.05};
    run_.actors[0].stance_right = {0.0, 0.05};
  }

  std::string Html(const ReportOptions& options = {}) const {
    return ReportToHtml(world_, run_, metrics_, nullptr, {}, options);
  }

  std::size_t FootstepCount() const {
    std::size_t n = 0;
    for (const record::ActorRecord& actor : run_.actors) n += actor.footsteps.size();
    return n;
  }

  world::World world_;
  record::RunRecord run_;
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

TEST_F(ReportHtmlTest, HasExactlyOneSvgMapAndTheChartsBesideIt) {
  const std::string html = Html();
  EXPECT_EQ(Count(html, "<svg class=\"map\""), 1u);
  // Every other picture is a side view or a time line, each closed.
  const std::size_t charts =
      Count(html, "<svg class=\"sideview\"") + Count(html, "<svg class=\"timeline\"");
  EXPECT_EQ(Count(html, "<svg"), 1u + charts);
  EXPECT_EQ(Count(html, "</svg>"), 1u + charts);
  EXPECT_EQ(Count(html, "<svg class=\"timeline\""), run_.actors.size());
}

TEST_F(ReportHtmlTest, OneFootprintPerFootstepLeftAndRightApart) {
  const std::string html = Html();
  std::size_t left = 0, right = 0;
  for (const record::ActorRecord& actor : run_.actors) {
    for (const record::Footstep& step : actor.footsteps)
      ++(step.foot == record::Foot::kLeft ? left : right);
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
  for (const record::ActorRecord& actor : run_.actors) decisions += actor.decisions.size();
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
  scene::SceneDesc scene = test_support::MakeTestScene();
  scene.obstacles.push_back(test_support::BoxObstacle("shop", {10.0, 6.0}, {12.0, 4.0}, 6.0));
  scene.obstacles.push_back(test_support::CylinderObstacle("bin", {20.0, 3.0}, 0.3, 1.0));
  const world::World world(scene);
  const std::string html =
      ReportToHtml(world, test_support::MakeTestRun(world), test_support::MakeTestMetrics(world));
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
  scene::SceneDesc scene = test_support::MakeTestScene();
  scene.obstacles[1].id = nasty;  // The can.
  const world::World world(scene);
  record::RunRecord run = test_support::MakeTestRun(world);
  run.scene_name = nasty;
  run.actors[0].name = nasty;
  eval::RunMetrics metrics = test_support::MakeTestMetrics(world);
  std::vector<eval::RealismTable> realism = {
      {nasty, 1, 2, {RealismRow(nasty, "1 m", "<2", eval::RealismStatus::kWithin, "&")}}};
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
  std::vector<eval::RealismTable> realism = {
      {"walker",
       1,
       1,
       {RealismRow("Walking speed", "1.33 m/s", "1.27–1.46 m/s", eval::RealismStatus::kWithin,
                   "§3")}}};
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
  std::vector<eval::RealismTable> realism = {
      {"walker",
       1,
       2,
       {RealismRow("Walking speed", "1.33 m/s", "1.27–1.46 m/s", eval::RealismStatus::kWithin,
                   "§3 Comfortable gait speed"),
        RealismRow("Cadence", "130.0 steps/min", "117 ± 9 steps/min",
                   eval::RealismStatus::kOutside, "§3 Self-selected")}},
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
  record::RunRecord run;
  run.scene_name = "crowd";
  run.dt_s = 1.0 / 60.0;
  const record::ActorRecord& model = run_.actors[0];
  for (int a = 0; a < kActors; ++a) {
    record::ActorRecord actor = model;
    actor.name = "agent" + std::to_string(a);
    actor.footsteps.clear();
    const double z = -50.0 + 0.1 * a;
    for (int s = 0; s < kSteps; ++s) {
      record::Footstep step;
      step.foot = s % 2 == 0 ? record::Foot::kLeft : record::Foot::kRight;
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
  // Labels, side views and time lines for the first 20 actors only.
  EXPECT_EQ(Count(html, "<g class=\"decision\">"), 20u * model.decisions.size());
  EXPECT_EQ(Count(html, "<svg class=\"timeline\""), 20u);
  EXPECT_EQ(Count(html, "<rect class=\"footfall f"), 20u * kSteps);
  EXPECT_NE(html.find("Time lines for the first 20 of 1000 actors"), std::string::npos);
}

TEST_F(ReportHtmlTest, MeasuredCrossingsTheRecordLacksGetTheirOwnView) {
  // The record crossed the can only; the metrics measured the can and the rail. The record's
  // swings (steps 0 and 1) pass nowhere near the can, which is drawn where it stands along them.
  const std::string html = Html();
  EXPECT_EQ(Count(html, "<svg class=\"sideview\""), 2u);
  EXPECT_EQ(Count(html, "Measured only"), 1u);
  EXPECT_NE(html.find("(not on the swing line)"), std::string::npos);
  // The rail's single swing: no trail path.
  EXPECT_EQ(Count(html, "class=\"lead-path\""), 2u);
  EXPECT_EQ(Count(html, "class=\"trail-path\""), 1u);
  EXPECT_NE(html.find("no second swing passed over it"), std::string::npos);
}

// The pieces of one kind of element: from each `open` to the next `close`, inclusive.
std::vector<std::string> Elements(const std::string& html, const std::string& open,
                                  const std::string& close) {
  std::vector<std::string> out;
  for (std::size_t at = html.find(open); at != std::string::npos; at = html.find(open, at + 1)) {
    const std::size_t end = html.find(close, at);
    if (end == std::string::npos) break;
    out.push_back(html.substr(at, end + close.size() - at));
  }
  return out;
}

// The value of attribute `name` in the first element of `element` that starts with `tag`.
double Attribute(const std::string& element, const std::string& tag, const std::string& name) {
  const std::size_t at = element.find(tag);
  if (at == std::string::npos) return -1e9;
  const std::size_t value = element.find(" " + name + "=\"", at);
  if (value == std::string::npos) return -1e9;
  return std::strtod(element.c_str() + value + name.size() + 3, nullptr);
}

// The points of the polyline of class `cls` in `element` (screen pixels, y down).
std::vector<std::pair<double, double>> Polyline(const std::string& element,
                                                const std::string& cls) {
  std::vector<std::pair<double, double>> points;
  const std::size_t at = element.find("<polyline class=\"" + cls + "\" points=\"");
  if (at == std::string::npos) return points;
  const char* p = element.c_str() + element.find("points=\"", at) + 8;
  while (*p != '"') {
    char* end = nullptr;
    const double x = std::strtod(p, &end);
    const double y = std::strtod(end + 1, &end);  // After the comma.
    points.emplace_back(x, y);
    p = *end == ' ' ? end + 1 : end;
  }
  return points;
}

// The (x, y) vertices of an SVG path written as M/L commands ("M1 2L3 4M5 6").
std::vector<std::pair<double, double>> PathPoints(const std::string& d) {
  std::vector<std::pair<double, double>> points;
  const char* p = d.c_str();
  while (*p == 'M' || *p == 'L') {
    char* end = nullptr;
    const double x = std::strtod(p + 1, &end);
    const double y = std::strtod(end, &end);
    points.emplace_back(x, y);
    p = end;
  }
  return points;
}

std::string TwoDecimals(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", x);
  return text;
}

// The test scene walked for real (no hand-made numbers): the walker steps over the can and the
// rail, and passes the post; the stander's lane, 5 m to the side, is clear.
class ReportDetailTest : public ::testing::Test {
 protected:
  ReportDetailTest() : scene_(test_support::MakeTestScene()), world_(scene_) {
    run_ = sim::Simulate(scene_, world_).value();
    metrics_ = eval::Evaluate(world_, run_);
  }

  std::string Html(const ReportOptions& options = {}) const {
    return ReportToHtml(world_, run_, metrics_, nullptr, {}, options);
  }
  const record::ActorRecord& Walker() const { return run_.actors[0]; }

  scene::SceneDesc scene_;
  world::World world_;
  record::RunRecord run_;
  eval::RunMetrics metrics_;
};

TEST_F(ReportDetailTest, OneSideViewPerCrossingWithBothFootPathsAndTheirFractions) {
  const std::vector<record::Crossing>& crossings = Walker().crossings;
  ASSERT_EQ(crossings.size(), 2u);  // The can and the rail.
  ASSERT_EQ(metrics_.actors[0].crossings.size(), crossings.size());
  const std::vector<std::string> views =
      Elements(Html(), "<div class=\"detail\">\n<svg class=\"sideview\"", "</div>\n</div>");
  ASSERT_EQ(views.size(), crossings.size());
  for (std::size_t i = 0; i < views.size(); ++i) {
    const record::Crossing& c = crossings[i];
    const world::Obstacle& o = world_.obstacle(c.obstacle);
    const std::string& view = views[i];
    EXPECT_EQ(Count(view, "class=\"lead-path\""), 1u) << view;
    EXPECT_EQ(Count(view, "class=\"trail-path\""), 1u);
    EXPECT_EQ(Count(view, "class=\"sv-obstacle\""), 1u);
    // Labelled with the obstacle, its height, H/L and the lead foot.
    EXPECT_NE(view.find(o.name + " · H " + TwoDecimals(o.height) + " m · H/L " +
                        TwoDecimals(o.height / Walker().body.leg_length)),
              std::string::npos)
        << view;
    EXPECT_NE(view.find(std::string("lead: ") + record::FootName(c.lead) + " foot"),
              std::string::npos);
    // The fractions written next to it, as recorded: 0.80 and 0.35 (the paper's).
    EXPECT_NE(view.find("step " + std::to_string(c.lead_step) + "): over it at " +
                        TwoDecimals(c.lead_fraction) + " of its swing"),
              std::string::npos);
    EXPECT_NE(view.find("step " + std::to_string(c.trail_step) + "): over it at " +
                        TwoDecimals(c.trail_fraction) + " of its swing"),
              std::string::npos);
    EXPECT_EQ(TwoDecimals(c.lead_fraction), "0.80");
    EXPECT_EQ(TwoDecimals(c.trail_fraction), "0.35");
  }
}

TEST_F(ReportDetailTest, FootPathsClearTheObstacleAndMeetTheGroundAtTheFootfalls) {
  const std::string html = Html();
  const std::vector<std::string> views = Elements(html, "<svg class=\"sideview\"", "</svg>");
  ASSERT_EQ(views.size(), 2u);
  for (const std::string& view : views) {
    const double left = Attribute(view, "<rect class=\"sv-obstacle\"", "x");
    const double right = left + Attribute(view, "<rect class=\"sv-obstacle\"", "width");
    const double top = Attribute(view, "<rect class=\"sv-obstacle\"", "y");
    const double ground = Attribute(view, "<line class=\"sv-ground\"", "y1");
    ASSERT_LT(top, ground) << view;  // y grows down the page.
    for (const char* path : {"lead-path", "trail-path"}) {
      const std::vector<std::pair<double, double>> points = Polyline(view, path);
      ASSERT_GT(points.size(), 10u) << path;
      // Lift-off and landing on the ground.
      EXPECT_DOUBLE_EQ(points.front().second, ground) << path;
      EXPECT_DOUBLE_EQ(points.back().second, ground) << path;
      // Over the obstacle (in x), the sole stays above its top: higher up the page.
      double highest_over = ground;
      double lowest_over = -1.0;
      for (const auto& [x, y] : points) {
        if (x < left || x > right) continue;
        highest_over = std::min(highest_over, y);
        lowest_over = std::max(lowest_over, y);
      }
      EXPECT_LT(highest_over, top) << path << "\n" << view;
      EXPECT_LT(lowest_over, top) << path << "\n" << view;
      EXPECT_GE(lowest_over, 0.0) << path << ": no point over the obstacle";
    }
  }
}

TEST_F(ReportDetailTest, AWalkWithoutCrossingsHasNoSideView) {
  // The stander alone: its lane has nothing in it.
  run_.actors.erase(run_.actors.begin());
  metrics_ = eval::Evaluate(world_, run_);
  ASSERT_TRUE(run_.actors[0].crossings.empty());
  const std::string html = Html();
  EXPECT_EQ(Count(html, "<svg class=\"sideview\""), 0u);
  EXPECT_EQ(Count(html, "class=\"lead-path\""), 0u);
  EXPECT_NE(html.find("<p>No crossings: stander.</p>"), std::string::npos);
  // Its time line is still there, with footfalls and no τ line.
  EXPECT_EQ(Count(html, "<svg class=\"timeline\""), 1u);
  EXPECT_EQ(Count(html, "<path class=\"tau\""), 0u);
}

TEST_F(ReportDetailTest, TimeLineHasATauLinePerObstacleMetATickPerFootfallAMarkPerDecision) {
  const std::vector<std::string> timelines = Elements(Html(), "<svg class=\"timeline\"", "</svg>");
  ASSERT_EQ(timelines.size(), run_.actors.size());
  for (std::size_t a = 0; a < run_.actors.size(); ++a) {
    const record::ActorRecord& actor = run_.actors[a];
    const std::string& timeline = timelines[a];
    std::set<std::uint32_t> met;
    for (const record::Decision& d : actor.decisions) met.insert(d.obstacle.index());
    for (const record::Crossing& c : actor.crossings) met.insert(c.obstacle.index());
    std::size_t left = 0, right = 0;
    for (const record::Footstep& s : actor.footsteps) ++(s.foot == record::Foot::kLeft ? left : right);
    EXPECT_EQ(Count(timeline, "<path class=\"tau\""), met.size()) << actor.name;
    EXPECT_EQ(Count(timeline, "<rect class=\"footfall fl\""), left) << actor.name;
    EXPECT_EQ(Count(timeline, "<rect class=\"footfall fr\""), right) << actor.name;
    EXPECT_EQ(Count(timeline, "<g class=\"decision-mark\">"), actor.decisions.size());
    // Each marker says the action and the perceived τ (its tooltip names the obstacle).
    for (const record::Decision& d : actor.decisions) {
      const std::string text =
          std::string(record::ActionName(d.action)) + ", τ " + TwoDecimals(d.tau_s) + " s";
      EXPECT_NE(timeline.find(">" + text + "</text></g>"), std::string::npos) << timeline;
      EXPECT_NE(timeline.find("<title>" + world_.obstacle(d.obstacle).name + ": " + text),
                std::string::npos);
    }
    // Axes with units.
    EXPECT_NE(timeline.find(">time [s]</text>"), std::string::npos);
    EXPECT_NE(timeline.find(">τ [s]</text>"), std::string::npos);
  }
  // The walker decided about the can and the rail and stepped over both.
  EXPECT_EQ(Count(timelines[0], "<path class=\"tau\""), 2u);
  EXPECT_EQ(Count(timelines[0], ">step_over, τ"), 2u);
}

TEST_F(ReportDetailTest, TauComputedFromTheRootMeetsTheTauPerceivedAtEachDecision) {
  // Each decision's dot is at the τ the actor perceived; the line is τ computed from the root keys
  // and the geometry. At constant speed toward the obstacle the two agree (perception.h).
  const std::string timeline = Elements(Html(), "<svg class=\"timeline\"", "</svg>")[0];
  const std::vector<std::string> lines = Elements(timeline, "<path class=\"tau\"", "</path>");
  const std::vector<std::string> marks = Elements(timeline, "<g class=\"decision-mark\">", "</g>");
  ASSERT_EQ(lines.size(), 2u);
  ASSERT_EQ(marks.size(), 2u);
  for (std::size_t i = 0; i < marks.size(); ++i) {
    const double cx = Attribute(marks[i], "<circle", "cx");
    const double cy = Attribute(marks[i], "<circle", "cy");
    const std::size_t d = lines[i].find(" d=\"") + 4;
    const std::vector<std::pair<double, double>> points =
        PathPoints(lines[i].substr(d, lines[i].find('"', d) - d));
    ASSERT_GT(points.size(), 2u);
    bool found = false;
    for (std::size_t k = 1; k < points.size(); ++k) {
      const auto [x0, y0] = points[k - 1];
      const auto [x1, y1] = points[k];
      if (cx < x0 || cx > x1 || x1 <= x0) continue;
      EXPECT_NEAR(y0 + (y1 - y0) * (cx - x0) / (x1 - x0), cy, 3.0) << lines[i];
      found = true;
      break;
    }
    EXPECT_TRUE(found) << "no part of the line at the decision " << marks[i];
  }
  // The lines end at τ = 0, on the baseline.
  const double zero = Attribute(timeline, "<line class=\"axis baseline\"", "y1");
  for (const std::string& line : lines) {
    const std::size_t d = line.find(" d=\"") + 4;
    const auto points = PathPoints(line.substr(d, line.find('"', d) - d));
    ASSERT_FALSE(points.empty());
    EXPECT_NEAR(points.back().second, zero, 0.05) << line;
  }
}

TEST_F(ReportDetailTest, DetailOnlyForTheFirstActorsWhenAsked) {
  // A step-over for the stander too, so that a side view left out would show.
  run_.actors[1].crossings = run_.actors[0].crossings;
  run_.actors[1].footsteps = run_.actors[0].footsteps;
  ReportOptions options;
  options.detailed_actors = 1;
  std::string html = Html(options);
  EXPECT_EQ(Count(html, "<svg class=\"timeline\""), 1u);
  EXPECT_EQ(Count(html, "<svg class=\"sideview\""), Walker().crossings.size());
  EXPECT_NE(html.find("<p>Side views for the first 1 of 2 actors.</p>"), std::string::npos);
  EXPECT_NE(html.find("<p>Time lines for the first 1 of 2 actors.</p>"), std::string::npos);
  options.detailed_actors = 0;
  html = Html(options);
  EXPECT_EQ(Count(html, "<svg class=\"timeline\""), 0u);
  EXPECT_EQ(Count(html, "<svg class=\"sideview\""), 0u);
  EXPECT_NE(html.find("for the first 0 of 2 actors"), std::string::npos);
  // Everyone by default: no note.
  html = Html();
  EXPECT_EQ(Count(html, "<svg class=\"timeline\""), 2u);
  EXPECT_EQ(Count(html, "<svg class=\"sideview\""), 2 * Walker().crossings.size());
  EXPECT_EQ(html.find("for the first"), std::string::npos);
}

TEST_F(ReportDetailTest, SameRunSameBytes) {
  const std::string a = Html();
  EXPECT_EQ(a, Html());
  EXPECT_EQ(Count(a, "<svg class=\"sideview\""), 2u);
}

}  // namespace
}  // namespace tauwalk::report
