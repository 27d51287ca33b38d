#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "cli/cli_runner.h"
#include "support/external_data.h"

namespace tauwalk::test_support {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

// The built-in street has one actor, "walker".
const std::set<std::string> kOutputFiles = {"metrics.json", "report.html",      "scene.glb",
                                            "scene.json",   "trajectories.csv", "trace.json",
                                            "walker.bvh"};

using RunCommandTest = CliTest;

TEST_F(RunCommandTest, WritesTraceMetricsAndScene) {
  const CliResult result = Tauwalk({"run", "-o", "out"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.err, "");
  EXPECT_EQ(Entries(work()), (std::set<std::string>{"out"}));
  EXPECT_EQ(Entries(work() / "out"), kOutputFiles);
  EXPECT_EQ(Json::parse(ReadFile(work() / "out" / "trace.json"))["format"], "tauwalk.trace/1");
  EXPECT_EQ(Json::parse(ReadFile(work() / "out" / "metrics.json"))["format"], "tauwalk.metrics/1");
  EXPECT_EQ(Json::parse(ReadFile(work() / "out" / "scene.json"))["format"], "tauwalk.scene/1");
  // The summary names the scene and tells where every file went, by full path.
  EXPECT_NE(result.out.find("street"), std::string::npos) << result.out;
  for (const std::string& name : kOutputFiles) {
    const std::string full = (fs::canonical(work()) / "out" / name).string();
    EXPECT_NE(result.out.find(full), std::string::npos) << full << "\n" << result.out;
  }
}

TEST_F(RunCommandTest, NoAnimationWritesTheLocomotionOnly) {
  const CliResult result = Tauwalk({"run", "-o", "out", "--no-animation", "--quiet"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(Entries(work() / "out"),
            (std::set<std::string>{"metrics.json", "report.html", "scene.json", "trace.json",
                                   "trajectories.csv"}));
  const Json metrics = Json::parse(ReadFile(work() / "out" / "metrics.json"));
  EXPECT_FALSE(metrics["actors"][0].contains("animation"));
  EXPECT_TRUE(metrics.contains("steerbench"));
}

TEST_F(RunCommandTest, WritesASelfContainedReport) {
  ASSERT_EQ(Tauwalk({"run", "-q", "-o", "out"}).exit_code, 0);
  const std::string html = ReadFile(work() / "out" / "report.html");
  const Json trace = Json::parse(ReadFile(work() / "out" / "trace.json"));
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  for (const char* banned : {"http://", "https://", "src=", "<link"}) {
    EXPECT_EQ(html.find(banned), std::string::npos) << banned;
  }
  EXPECT_NE(html.find("<h1>tauwalk run: street</h1>"), std::string::npos);
  // Every footstep of the trace has its mark, and the realism table is the one realism prints.
  std::size_t marks = 0;
  for (const char* mark : {"<path class=\"fl\"", "<path class=\"fr\""}) {
    for (std::size_t at = html.find(mark); at != std::string::npos; at = html.find(mark, at + 1)) {
      ++marks;
    }
  }
  EXPECT_EQ(marks, trace["actors"][0]["footsteps"].size());
  const CliResult realism = Tauwalk({"realism", "out"});
  ASSERT_EQ(realism.exit_code, 0) << realism.err;
  const std::string first_line = realism.out.substr(0, realism.out.find('\n'));
  EXPECT_NE(html.find(first_line), std::string::npos) << first_line;
  EXPECT_NE(html.find("SteerBench"), std::string::npos);
}

TEST_F(RunCommandTest, DefaultOutputFolderIsOut) {
  const CliResult result = Tauwalk({"run", "--quiet"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(Entries(work() / "out"), kOutputFiles);
}

TEST_F(RunCommandTest, WrittenSceneValidates) {
  ASSERT_EQ(Tauwalk({"run", "-q", "-o", "out"}).exit_code, 0);
  const CliResult result = Tauwalk({"validate", "out/scene.json"});
  EXPECT_EQ(result.exit_code, 0) << result.err;
}

TEST_F(RunCommandTest, TwoRunsGiveIdenticalFiles) {
  ASSERT_EQ(Tauwalk({"run", "-q", "-o", "first"}).exit_code, 0);
  ASSERT_EQ(Tauwalk({"run", "-q", "-o", "second"}).exit_code, 0);
  for (const std::string name : {"trace.json", "metrics.json", "scene.json", "report.html"}) {
    const std::string first = ReadFile(work() / "first" / name);
    EXPECT_FALSE(first.empty()) << name;
    EXPECT_EQ(first, ReadFile(work() / "second" / name)) << name;
  }
}

TEST_F(RunCommandTest, SceneFileRunsLikeTheBuiltInItWasPrintedFrom) {
  const CliResult scene = Tauwalk({"scene", "street"});
  ASSERT_EQ(scene.exit_code, 0) << scene.err;
  WriteFile(work() / "street.json", scene.out);
  ASSERT_EQ(Tauwalk({"run", "-q", "-o", "builtin"}).exit_code, 0);
  const CliResult from_file = Tauwalk({"run", "street.json", "-q", "-o", "file"});
  ASSERT_EQ(from_file.exit_code, 0) << from_file.err;
  EXPECT_EQ(ReadFile(work() / "builtin" / "trace.json"), ReadFile(work() / "file" / "trace.json"));
  EXPECT_EQ(ReadFile(work() / "builtin" / "metrics.json"),
            ReadFile(work() / "file" / "metrics.json"));
}

TEST_F(RunCommandTest, ReplacesEarlierOutputFully) {
  ASSERT_EQ(Tauwalk({"run", "-q", "-o", "out"}).exit_code, 0);
  WriteFile(work() / "out" / "stale.txt", "from before");
  ASSERT_EQ(Tauwalk({"run", "-q", "-o", "out"}).exit_code, 0);
  EXPECT_EQ(Entries(work() / "out"), kOutputFiles);
  EXPECT_EQ(Entries(work()), (std::set<std::string>{"out"}));
}

TEST_F(RunCommandTest, QuietPrintsNothing) {
  const CliResult result = Tauwalk({"run", "--quiet", "-o", "out"});
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.out, "");
  EXPECT_EQ(result.err, "");
}

// Off a terminal there is no bar (WritesTraceMetricsAndScene: stderr stays empty) unless asked for;
// then it goes to stderr through each stage, ends cleared, and stdout is as without it.
TEST_F(RunCommandTest, ProgressBarOnStderrWhenAskedFor) {
  const CliResult with_bar = Tauwalk({"run", "--progress", "-o", "a"});
  ASSERT_EQ(with_bar.exit_code, 0) << with_bar.err;
  EXPECT_NE(with_bar.err.find("\rsimulating [########################] 1/1 actors done"),
            std::string::npos)
      << with_bar.err;
  EXPECT_NE(with_bar.err.find("\ranimating  ["), std::string::npos) << with_bar.err;
  EXPECT_NE(with_bar.err.find("frames"), std::string::npos) << with_bar.err;
  ASSERT_GE(with_bar.err.size(), 4u);
  EXPECT_EQ(with_bar.err.substr(with_bar.err.size() - 4), "\r\x1b[K");
  const CliResult without = Tauwalk({"run", "-o", "b"});
  EXPECT_EQ(LinesStartingWith(with_bar.out, "street").size(),
            LinesStartingWith(without.out, "street").size());
  EXPECT_EQ(ReadFile(work() / "a" / "trace.json"), ReadFile(work() / "b" / "trace.json"));
}

TEST_F(RunCommandTest, BuiltInStreetReachesGoalWithoutContacts) {
  const CliResult result = Tauwalk({"run", "-q", "-o", "out"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const Json metrics = Json::parse(ReadFile(work() / "out" / "metrics.json"));
  EXPECT_EQ(metrics["contacts"], 0) << metrics.dump(1);
  EXPECT_EQ(metrics["actors_reached_goal"], metrics["actors"].size());
  EXPECT_GT(metrics["step_overs"].get<int>(), 0);
  EXPECT_GT(metrics["walk_arounds"].get<int>(), 0);
}

TEST_F(RunCommandTest, OptionsReachTheSimulation) {
  ASSERT_EQ(Tauwalk({"run", "-q", "-o", "out", "--dt", "0.01"}).exit_code, 0);
  EXPECT_EQ(Json::parse(ReadFile(work() / "out" / "trace.json"))["dt_s"].get<double>(), 0.01);
}

TEST_F(RunCommandTest, MissingSceneFileIsBadInput) {
  const CliResult result = Tauwalk({"run", "nowhere.json", "-o", "out"});
  EXPECT_EQ(result.exit_code, 2);
  const auto errors = LinesStartingWith(result.err, "error:");
  ASSERT_EQ(errors.size(), 1u) << result.err;
  EXPECT_NE(errors[0].find("nowhere.json"), std::string::npos);
  EXPECT_TRUE(Entries(work()).empty());
}

TEST_F(RunCommandTest, OutOfRangeOptionIsUsageErrorAndWritesNothing) {
  for (const std::string dt : {"5", "0", "-0.01", "nan", "inf", "fast"}) {
    const CliResult result = Tauwalk({"run", "-o", "out", "--dt", dt});
    EXPECT_EQ(result.exit_code, 2) << dt;
    EXPECT_NE(result.err, "") << dt;
  }
  EXPECT_EQ(Tauwalk({"run", "-o", "out", "--fov-deg", "400"}).exit_code, 2);
  EXPECT_EQ(Tauwalk({"run", "-o", "out", "--view-range", "-1"}).exit_code, 2);
  EXPECT_EQ(Tauwalk({"run", "-o", "out", "--max-time", "-1"}).exit_code, 2);
  EXPECT_TRUE(Entries(work()).empty());
}

TEST_F(RunCommandTest, UnwritableOutputIsRuntimeFailure) {
  WriteFile(work() / "file", "not a folder");
  const CliResult result = Tauwalk({"run", "-o", "file/out"});
  EXPECT_EQ(result.exit_code, 1);
  const auto errors = LinesStartingWith(result.err, "error:");
  ASSERT_EQ(errors.size(), 1u) << result.err;
  EXPECT_NE(errors[0].find("file/out"), std::string::npos) << errors[0];
  EXPECT_EQ(result.out, "");
  EXPECT_EQ(Entries(work()), (std::set<std::string>{"file"}));
  EXPECT_EQ(ReadFile(work() / "file"), "not a folder");
}

// Four walkers side by side on open ground, a few metres each: several actors, no SteerSuite.
constexpr const char* kLanesScene = R"({
  "format": "tauwalk.scene/1",
  "name": "lanes",
  "obstacles": [],
  "actors": [
    {"id": "ann", "start": [0, 0], "goal": [5, 0]},
    {"id": "bob", "start": [0, 2], "goal": [5, 2]},
    {"id": "cy", "start": [0, 4], "goal": [5, 4]},
    {"id": "dee", "start": [0, 6], "goal": [5, 6]}
  ]
})";

// The names of the nodes of a .glb's JSON chunk (a 12-byte header, then the chunk's length, type
// and text).
std::set<std::string> GlbNodeNames(const std::string& glb) {
  EXPECT_GE(glb.size(), 20u);
  if (glb.size() < 20) return {};
  std::uint32_t length = 0;
  std::memcpy(&length, glb.data() + 12, sizeof length);
  const Json gltf = Json::parse(glb.substr(20, length));
  std::set<std::string> names;
  for (const Json& node : gltf["nodes"]) names.insert(node.value("name", ""));
  return names;
}

TEST_F(RunCommandTest, AnimateListPosesAndExportsOnlyThoseActors) {
  WriteFile(work() / "lanes.json", kLanesScene);
  const CliResult result = Tauwalk({"run", "lanes.json", "-o", "out", "--animate", "bob, 2-3"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(Entries(work() / "out"),
            (std::set<std::string>{"bob.bvh", "cy.bvh", "dee.bvh", "metrics.json", "report.html",
                                   "scene.glb", "scene.json", "trace.json", "trajectories.csv"}));
  // Every actor walked and is in the trace and the figures; only the posed have posed figures.
  const Json trace = Json::parse(ReadFile(work() / "out" / "trace.json"));
  EXPECT_EQ(trace["actors"].size(), 4u);
  const Json metrics = Json::parse(ReadFile(work() / "out" / "metrics.json"));
  ASSERT_EQ(metrics["actors"].size(), 4u);
  EXPECT_FALSE(metrics["actors"][0].contains("animation"));
  for (int i = 1; i < 4; ++i) EXPECT_TRUE(metrics["actors"][i].contains("animation")) << i;
  const std::set<std::string> nodes = GlbNodeNames(ReadFile(work() / "out" / "scene.glb"));
  EXPECT_EQ(nodes.count("ann"), 0u);
  for (const char* posed : {"bob", "cy", "dee"}) EXPECT_EQ(nodes.count(posed), 1u) << posed;
  // The summary says which were posed.
  EXPECT_NE(result.out.find("posed: 3 of 4 actors (bob, cy, dee)"), std::string::npos)
      << result.out;
}

TEST_F(RunCommandTest, AnimatedActorsAreAsInAFullRun) {
  WriteFile(work() / "lanes.json", kLanesScene);
  ASSERT_EQ(Tauwalk({"run", "lanes.json", "-q", "-o", "all"}).exit_code, 0);
  ASSERT_EQ(Tauwalk({"run", "lanes.json", "-q", "-o", "one", "--animate", "cy"}).exit_code, 0);
  EXPECT_EQ(ReadFile(work() / "one" / "cy.bvh"), ReadFile(work() / "all" / "cy.bvh"));
  EXPECT_EQ(ReadFile(work() / "one" / "trace.json"), ReadFile(work() / "all" / "trace.json"));
  const Json all = Json::parse(ReadFile(work() / "all" / "metrics.json"));
  const Json one = Json::parse(ReadFile(work() / "one" / "metrics.json"));
  EXPECT_EQ(one["actors"][2]["animation"], all["actors"][2]["animation"]);
}

TEST_F(RunCommandTest, AnimateAllIsTheDefaultAndNoneIsNoAnimation) {
  ASSERT_EQ(Tauwalk({"run", "-q", "-o", "default"}).exit_code, 0);
  ASSERT_EQ(Tauwalk({"run", "-q", "-o", "all", "--animate", "all"}).exit_code, 0);
  ASSERT_EQ(Tauwalk({"run", "-q", "-o", "none", "--animate", "none"}).exit_code, 0);
  ASSERT_EQ(Tauwalk({"run", "-q", "-o", "no", "--no-animation"}).exit_code, 0);
  EXPECT_EQ(Entries(work() / "all"), kOutputFiles);
  EXPECT_EQ(Entries(work() / "none"), Entries(work() / "no"));
  for (const std::string& name : kOutputFiles) {
    EXPECT_EQ(ReadFile(work() / "all" / name), ReadFile(work() / "default" / name)) << name;
  }
  for (const std::string& name : Entries(work() / "no")) {
    EXPECT_EQ(ReadFile(work() / "none" / name), ReadFile(work() / "no" / name)) << name;
  }
}

TEST_F(RunCommandTest, BadAnimateListIsBadInputNamingTheEntryAndWritesNothing) {
  WriteFile(work() / "lanes.json", kLanesScene);
  fs::create_directories(work() / "out");
  WriteFile(work() / "out" / "earlier.txt", "from before");
  // The list, and the entry the error names.
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"4", "'4'"},
      {"1-9", "'1-9'"},
      {"3-1", "'3-1'"},
      {"zed", "'zed'"},
      {"0,,1", "empty"},
      {"", "empty"},
      {"all,1", "'all'"},
      {"bob,eve", "'eve'"},
      {"99999999999999999999999", "'99999999999999999999999'"}};
  for (const auto& [list, named] : bad) {
    const CliResult result = Tauwalk({"run", "lanes.json", "-o", "out", "--animate", list});
    EXPECT_EQ(result.exit_code, 2) << list;
    const auto errors = LinesStartingWith(result.err, "error:");
    ASSERT_EQ(errors.size(), 1u) << list << "\n" << result.err;
    EXPECT_NE(errors[0].find("--animate"), std::string::npos) << errors[0];
    EXPECT_NE(errors[0].find(named), std::string::npos) << errors[0];
    EXPECT_EQ(result.out, "") << list;
  }
  // Every bad entry of a list is reported, each on its line.
  const CliResult two = Tauwalk({"run", "lanes.json", "-o", "out", "--animate", "zed,7,cy"});
  EXPECT_EQ(two.exit_code, 2);
  EXPECT_EQ(LinesStartingWith(two.err, "error:").size(), 2u) << two.err;
  // --no-animation is --animate none: both at once is a usage error.
  EXPECT_EQ(
      Tauwalk({"run", "lanes.json", "-o", "out", "--no-animation", "--animate", "0"}).exit_code, 2);
  EXPECT_EQ(Entries(work()), (std::set<std::string>{"lanes.json", "out"}));
  EXPECT_EQ(Entries(work() / "out"), (std::set<std::string>{"earlier.txt"}));
}

// The reference checker (shared/tools/tracecheck.py) reads what the run wrote, and sees the same
// footsteps. Skipped where the checkers or Python are not present.
TEST_F(RunCommandTest, TracecheckReadsTheOutput) {
  const std::string tool = test_support::ReferenceChecker("tracecheck.py").string();
  const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  if (!fs::exists(tool)) GTEST_SKIP() << test_support::NoReferenceChecker(tool);
  ASSERT_EQ(Tauwalk({"run", "-q", "-o", "out"}).exit_code, 0);
  const CliResult check = Run(python, {tool, "out/trace.json", "out/scene.json"});
  ASSERT_EQ(check.exit_code, 0) << check.err;
  const Json report = Json::parse(check.out);
  const Json trace = Json::parse(ReadFile(work() / "out" / "trace.json"));
  ASSERT_EQ(report.size(), trace["actors"].size());
  for (std::size_t i = 0; i < report.size(); ++i) {
    EXPECT_EQ(report[i]["id"], trace["actors"][i]["id"]);
    EXPECT_EQ(report[i]["footsteps"], trace["actors"][i]["footsteps"].size());
    EXPECT_EQ(report[i]["crossings"].size(), trace["actors"][i]["crossings"].size());
  }
}

}  // namespace
}  // namespace tauwalk::test_support
