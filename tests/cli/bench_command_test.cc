#include <gtest/gtest.h>

#include <string>

#include "cli/cli_runner.h"

namespace tauwalk::cli::testing {
namespace {

using BenchCommandTest = CliTest;

// A small grid, briefly: the table has a row per system and the ratio of their times.
TEST_F(BenchCommandTest, TimesTauwalkAndDetourCrowdOnTheSameScene) {
  const CliResult result =
      Tauwalk({"bench", "grid-200-20-10", "--runs", "2", "--seconds", "0.5", "--markdown"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.err, "");
  EXPECT_NE(result.out.find("median of 2 runs"), std::string::npos) << result.out;
  const std::vector<std::string> rows = LinesStartingWith(result.out, "| grid-200-20-10 |");
  ASSERT_EQ(rows.size(), 2u) << result.out;
  EXPECT_NE(rows[0].find("| tauwalk |"), std::string::npos);
  EXPECT_NE(rows[1].find("| DetourCrowd |"), std::string::npos);
  // Every actor of the scene is judged by both.
  EXPECT_NE(rows[0].find("/200 |"), std::string::npos) << rows[0];
  EXPECT_NE(rows[1].find("/200 |"), std::string::npos) << rows[1];
  EXPECT_EQ(LinesStartingWith(result.out, "- grid-200-20-10: DetourCrowd takes ").size(), 1u)
      << result.out;
}

TEST_F(BenchCommandTest, RunsTauwalkAloneWhenAsked) {
  const CliResult result =
      Tauwalk({"bench", "grid-100-0", "--runs", "1", "--seconds", "0.2", "--no-detour"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(LinesStartingWith(result.out, "grid-100-0").size(), 1u) << result.out;
  EXPECT_EQ(result.out.find("DetourCrowd takes"), std::string::npos);
}

TEST_F(BenchCommandTest, AMisspelledGridIsBadInputBeforeAnythingRuns) {
  const CliResult result = Tauwalk({"bench", "grid-100-0", "grid-ten-5"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("error: grid-ten-5: expected grid-<actors>-<boxes>"),
            std::string::npos)
      << result.err;
  EXPECT_EQ(result.out, "");
}

TEST_F(BenchCommandTest, ASceneFileIsBenchedToo) {
  ASSERT_EQ(Tauwalk({"scene", "street"}).exit_code, 0);
  WriteFile(work() / "street.json", Tauwalk({"scene", "street"}).out);
  const CliResult result = Tauwalk({"bench", "street.json", "--runs", "1", "--seconds", "0.2"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(LinesStartingWith(result.out, "street.json            tauwalk ").size(), 1u)
      << result.out;
  EXPECT_EQ(LinesStartingWith(result.out, "street.json            DetourCrowd ").size(), 1u);
  EXPECT_EQ(LinesStartingWith(result.out, "street.json: DetourCrowd takes ").size(), 1u);
}

}  // namespace
}  // namespace tauwalk::cli::testing
