// `tauwalk realism DIR` on a real run folder: the table lists every figure with a status, in plain
// text and in Markdown. The measured numbers are not checked here (pose synthesis is being tuned;
// the measuring code is tested on hand-built clips in tests/eval/animation_metrics_test.cc).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/cli_runner.h"
#include "support/external_data.h"

namespace tauwalk::test_support {
namespace {

// Every row the table promises, as printed in its first column.
const std::vector<std::string> kRows = {
    "Walking speed",
    "Cadence",
    "Step length / body height",
    "Stance (footsteps)",
    "Double support (footsteps)",
    "Stance (posed contacts)",
    "Double support (posed contacts)",
    "Minimum toe clearance in normal swing",
    "Lead crossing fraction",
    "Trail crossing fraction",
    "Lead toe clearance over obstacles (posed)",
    "Trail toe clearance over obstacles (posed)",
    "Hip peak flexion",
    "Hip peak extension",
    "Knee flexion in loading",
    "Knee peak flexion in swing",
    "Knee least flexion (hyperextension)",
    "Ankle plantarflexion at toe-off",
    "Foot skate per contact, max",
    "Joints inside obstacles",
};

bool IsStatus(const std::string& cell) {
  return cell == "within" || cell == "outside" || cell == "n/a";
}

// The cells of a Markdown table row "| a | b | c |".
std::vector<std::string> Cells(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 1;
  for (std::size_t bar = line.find('|', start); bar != std::string::npos;
       bar = line.find('|', start)) {
    std::string cell = line.substr(start, bar - start);
    const std::size_t first = cell.find_first_not_of(' ');
    const std::size_t last = cell.find_last_not_of(' ');
    cells.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
    start = bar + 1;
  }
  return cells;
}

class RealismCommandTest : public CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    const CliResult run = Tauwalk({"run", "-q", "-o", "out"});
    ASSERT_EQ(run.exit_code, 0) << run.err;
  }
};

TEST_F(RealismCommandTest, PlainTableListsEveryFigureWithAStatus) {
  const CliResult result = Tauwalk({"realism", "out"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.err, "");
  EXPECT_EQ(LinesStartingWith(result.out, "walker: ").size(), 1u) << result.out;
  EXPECT_EQ(LinesStartingWith(result.out, "  figure").size(), 1u) << result.out;
  for (const std::string& row : kRows) {
    const std::vector<std::string> lines = LinesStartingWith(result.out, "  " + row + "  ");
    ASSERT_EQ(lines.size(), 1u) << row << "\n" << result.out;
    // A status column, then the source after it.
    std::size_t source = std::string::npos;
    for (const std::string word : {"  within  ", "  outside  ", "  n/a  "}) {
      const std::size_t at = lines[0].find(word);
      if (at != std::string::npos) source = lines[0].find_first_not_of(' ', at + word.size());
    }
    EXPECT_NE(source, std::string::npos) << lines[0];
  }
}

TEST_F(RealismCommandTest, MarkdownTableListsEveryFigureWithAStatus) {
  const CliResult result = Tauwalk({"realism", "out", "--markdown"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(LinesStartingWith(result.out, "### walker").size(), 1u) << result.out;
  const std::vector<std::string> header = LinesStartingWith(result.out, "| figure |");
  ASSERT_EQ(header.size(), 1u) << result.out;
  EXPECT_EQ(Cells(header[0]), (std::vector<std::string>{"figure", "measured", "human reference",
                                                        "status", "source"}));
  for (const std::string& row : kRows) {
    const std::vector<std::string> lines = LinesStartingWith(result.out, "| " + row + " |");
    ASSERT_EQ(lines.size(), 1u) << row << "\n" << result.out;
    const std::vector<std::string> cells = Cells(lines[0]);
    ASSERT_EQ(cells.size(), 5u) << lines[0];
    EXPECT_TRUE(IsStatus(cells[3])) << lines[0];
    EXPECT_FALSE(cells[2].empty()) << lines[0];
    EXPECT_FALSE(cells[4].empty()) << lines[0];
  }
}

TEST_F(RealismCommandTest, BuiltInStreetHasAnimationFiguresToJudge) {
  // With an animation block every posed row is measured, so none of them is n/a.
  const CliResult result = Tauwalk({"realism", "out", "--markdown"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  for (const std::string& row : kRows) {
    const std::vector<std::string> lines = LinesStartingWith(result.out, "| " + row + " |");
    ASSERT_EQ(lines.size(), 1u) << row;
    EXPECT_NE(Cells(lines[0])[3], "n/a") << lines[0];
  }
}

TEST_F(RealismCommandTest, RunSummaryHasARealismLine) {
  const CliResult result = Tauwalk({"run", "-o", "again"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(LinesStartingWith(result.out, "realism").size(), 1u) << result.out;
  const std::vector<std::string> line = LinesStartingWith(result.out, "  walker: ");
  ASSERT_EQ(line.size(), 1u) << result.out;
  EXPECT_NE(line[0].find("figures within the human reference range"), std::string::npos);
}

// The reference checker (shared/tools/bvhcheck.py) measures contacts and skate on the BVH the run
// wrote, by its own forward kinematics; metrics.json's animation figures agree up to the BVH's
// number rounding. Skipped where the checker or Python is not present.
TEST_F(RealismCommandTest, AnimationFiguresAgreeWithBvhcheck) {
  namespace fs = std::filesystem;
  const std::string tool = test_support::ReferenceChecker("bvhcheck.py").string();
  const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  if (!fs::exists(tool)) GTEST_SKIP() << test_support::NoReferenceChecker(tool);
  const CliResult check = Run(python, {tool, "out/walker.bvh", "out/scene.json"});
  ASSERT_EQ(check.exit_code, 0) << check.err;
  const nlohmann::json report = nlohmann::json::parse(check.out);
  const nlohmann::json metrics = nlohmann::json::parse(ReadFile(work() / "out" / "metrics.json"));
  const nlohmann::json animation = metrics["actors"][0]["animation"];
  // A contact may gain or lose a frame at its ends through rounding, not split or vanish.
  EXPECT_NEAR(animation["contacts"]["left"].get<double>(), report["contacts"]["Left"].get<double>(),
              1.0);
  EXPECT_NEAR(animation["contacts"]["right"].get<double>(),
              report["contacts"]["Right"].get<double>(), 1.0);
  constexpr double kSkateToleranceMm = 0.05;
  EXPECT_NEAR(animation["skate_mm"]["max"].get<double>(), report["skate_mm_max"].get<double>(),
              kSkateToleranceMm);
  EXPECT_NEAR(animation["skate_mm"]["mean"].get<double>(), report["skate_mm_mean"].get<double>(),
              kSkateToleranceMm);
}

TEST_F(RealismCommandTest, MissingFolderIsBadInput) {
  const CliResult result = Tauwalk({"realism", "nowhere"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.out, "");
  const std::vector<std::string> errors = LinesStartingWith(result.err, "error:");
  ASSERT_EQ(errors.size(), 1u) << result.err;
  EXPECT_NE(errors[0].find("nowhere"), std::string::npos) << errors[0];
}

TEST_F(RealismCommandTest, FolderWithoutMetricsIsBadInput) {
  std::filesystem::create_directory(work() / "empty");
  const CliResult result = Tauwalk({"realism", "empty"});
  EXPECT_EQ(result.exit_code, 2);
  const std::vector<std::string> errors = LinesStartingWith(result.err, "error:");
  ASSERT_EQ(errors.size(), 1u) << result.err;
  EXPECT_NE(errors[0].find("metrics.json"), std::string::npos) << errors[0];
}

TEST_F(RealismCommandTest, BrokenMetricsIsBadInput) {
  WriteFile(work() / "out" / "metrics.json", "{\"format\": \"tauwalk.metrics/1\", ");
  EXPECT_EQ(Tauwalk({"realism", "out"}).exit_code, 2);
  WriteFile(work() / "out" / "metrics.json", "{\"format\": \"something/else\", \"actors\": []}");
  const CliResult result = Tauwalk({"realism", "out"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("tauwalk.metrics/1"), std::string::npos) << result.err;
}

TEST_F(RealismCommandTest, MissingFolderArgumentIsUsageError) {
  EXPECT_EQ(Tauwalk({"realism"}).exit_code, 2);
}

}  // namespace
}  // namespace tauwalk::test_support
