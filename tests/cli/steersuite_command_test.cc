// `tauwalk validate` and `tauwalk run` on SteerSuite test cases (.xml): the shared public cases and
// our own low-obstacle variants in scenes/steersuite.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/cli_runner.h"
#include "support/external_data.h"

namespace tauwalk::test_support {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

fs::path SharedCase(const std::string& name) { return test_support::SteerSuiteCase(name); }

std::string OurCase(const std::string& name) {
  return std::string(TAUWALK_SOURCE_DIR) + "/scenes/steersuite/" + name;
}

using SteerSuiteCommandTest = CliTest;

TEST_F(SteerSuiteCommandTest, ValidateAcceptsASharedCase) {
  const fs::path file = SharedCase("simple-obstacle-2.xml");
  if (!fs::exists(file)) GTEST_SKIP() << test_support::NoSteerSuiteCases();
  const CliResult result = Tauwalk({"validate", file.string()});
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.err, "");
  EXPECT_EQ(result.out, file.string() + ": ok (1 obstacle, 1 actor)\n");
}

TEST_F(SteerSuiteCommandTest, ValidateNamesTheUnsupportedGoalAndItsLine) {
  const fs::path file = SharedCase("EXAMPLE.xml");
  if (!fs::exists(file)) GTEST_SKIP() << test_support::NoSteerSuiteCases();
  const CliResult result = Tauwalk({"validate", file.string()});
  EXPECT_EQ(result.exit_code, 2);
  const auto errors = LinesStartingWith(result.err, "error: " + file.string() + ": line ");
  ASSERT_EQ(errors.size(), 3u) << result.err;
  EXPECT_NE(errors[0].find("line 142: <fleeDynamicTarget>: goal type <fleeDynamicTarget> is not "
                           "supported"),
            std::string::npos)
      << errors[0];
  EXPECT_EQ(result.out, "");
}

TEST_F(SteerSuiteCommandTest, ValidateReportsMalformedXml) {
  WriteFile(work() / "broken.xml", "<SteerBenchTestCase>\n  <header>\n  </heder>\n");
  const CliResult result = Tauwalk({"validate", "broken.xml"});
  EXPECT_EQ(result.exit_code, 2);
  const auto errors = LinesStartingWith(result.err, "error: broken.xml: line ");
  ASSERT_EQ(errors.size(), 1u) << result.err;
  EXPECT_NE(errors[0].find("malformed XML"), std::string::npos) << errors[0];
}

TEST_F(SteerSuiteCommandTest, ValidateAcceptsOurLowVariants) {
  const CliResult result =
      Tauwalk({"validate", OurCase("simple-obstacle-2-low.xml"), OurCase("curves-low.xml")});
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(LinesStartingWith(result.out, OurCase("")).size(), 2u) << result.out;
}

TEST_F(SteerSuiteCommandTest, RunStepsOverTheLowObstacles) {
  const CliResult result =
      Tauwalk({"run", OurCase("simple-obstacle-2-low.xml"), "-q", "-o", "out"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.err, "");
  EXPECT_TRUE(fs::exists(work() / "out" / "agent_0.bvh"));
  const Json metrics = Json::parse(ReadFile(work() / "out" / "metrics.json"));
  EXPECT_EQ(metrics["actors_reached_goal"], 1) << metrics.dump(1);
  EXPECT_EQ(metrics["step_overs"], 2) << metrics.dump(1);  // the kerb and the rail
  EXPECT_EQ(metrics["contacts"], 0) << metrics.dump(1);

  // The scene as run is the SteerSuite case in tauwalk's own format, and validates as such.
  const Json scene = Json::parse(ReadFile(work() / "out" / "scene.json"));
  EXPECT_EQ(scene["name"], "simple-obstacle-2-low");
  EXPECT_EQ(scene["obstacles"].size(), 3u);
  const CliResult again = Tauwalk({"validate", "out/scene.json"});
  EXPECT_EQ(again.exit_code, 0) << again.err;
}

}  // namespace
}  // namespace tauwalk::test_support
