// `tauwalk experiments`: the table's shape and the plots, on the quick versions (seconds). The
// figures themselves are the crowd model's and are not checked here.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cli/cli_runner.h"

namespace tauwalk::test_support {
namespace {

using ExperimentsCommandTest = CliTest;

TEST_F(ExperimentsCommandTest, QuickBottleneckPrintsEachWidthAndTheSweepsCriteria) {
  const CliResult r = Tauwalk({"experiments", "--quick", "--only", "bottleneck"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("tauwalk experiments: quick", 0), 0u) << r.out;
  EXPECT_EQ(LinesStartingWith(r.out, "experiment ").size(), 1u) << r.out;  // The header.
  for (const char* width : {"0.8", "1", "1.2", "1.4", "1.6", "2", "2.5"}) {
    const std::string scene = std::string("bottleneck-") + width;
    EXPECT_EQ(LinesStartingWith(r.out, scene + " ").size(), 1u) << scene << "\n" << r.out;
    EXPECT_EQ(LinesStartingWith(r.out, scene + ": ").size(), 1u) << scene;  // Its timing line.
  }
  for (const char* criterion : {"J at 1.4 m >= floor", "mean abs(J - data) over the sweep",
                                "J grows with b", "everyone leaves the room"}) {
    EXPECT_NE(r.out.find(criterion), std::string::npos) << criterion;
  }
  EXPECT_EQ(LinesStartingWith(r.out, "total: ").size(), 1u);
  // Every judged row ends in a verdict.
  for (const std::string& row : LinesStartingWith(r.out, "bottleneck")) {
    if (row.find(" people, ") != std::string::npos) continue;  // A timing line.
    EXPECT_TRUE(row.ends_with("pass") || row.ends_with("FAIL")) << row;
  }
}

TEST_F(ExperimentsCommandTest, OneSceneInMarkdownWithItsOutputAndPlot) {
  const CliResult r =
      Tauwalk({"experiments", "--quick", "--only", "bottleneck-1.4", "--markdown", "-o", "out"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(LinesStartingWith(r.out, "| experiment | figure | tauwalk | people | verdict |").size(),
            1u)
      << r.out;
  EXPECT_EQ(LinesStartingWith(r.out, "| bottleneck-1.4 |").size(), 1u) << r.out;
  EXPECT_EQ(LinesStartingWith(r.out, "| bottleneck-1 |").size(), 0u) << r.out;
  const std::string metrics = ReadFile(work() / "out" / "bottleneck-1.4" / "metrics.json");
  EXPECT_NE(metrics.find("\"crowd\""), std::string::npos);
  EXPECT_NE(ReadFile(work() / "out" / "bottleneck-1.4" / "trajectories.csv").find("t,id,x,z,vx,vz"),
            std::string::npos);
  EXPECT_EQ(ReadFile(work() / "out" / "bottleneck-flow.svg").rfind("<svg", 0), 0u);
}

TEST_F(ExperimentsCommandTest, RimeaOnePrintsItsTimeBand) {
  const CliResult r = Tauwalk({"experiments", "--quick", "--only", "rimea-1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> rows = LinesStartingWith(r.out, "rimea-1 ");
  ASSERT_GE(rows.size(), 1u) << r.out;
  EXPECT_NE(rows[0].find("26-34"), std::string::npos) << rows[0];
}

TEST_F(ExperimentsCommandTest, AnUnknownExperimentIsBadInput) {
  const CliResult r = Tauwalk({"experiments", "--quick", "--only", "rimea-7"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("rimea-7"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace tauwalk::test_support
