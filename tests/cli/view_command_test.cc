#include <gtest/gtest.h>

#include <string>

#include "cli/cli_runner.h"

namespace tauwalk::test_support {
namespace {

// The server itself, and the page in a real browser, are tested by tests/consumers' browser tests;
// these are the refusals before anything listens.
using ViewCommandTest = CliTest;

TEST_F(ViewCommandTest, AMissingFolderIsBadInput) {
  const CliResult result = Tauwalk({"view", "nowhere"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.out, "");
  EXPECT_NE(result.err.find("error: nowhere: not a folder"), std::string::npos) << result.err;
}

TEST_F(ViewCommandTest, ARunWithoutAnimationHasNothingToPlay) {
  ASSERT_EQ(Tauwalk({"run", "-q", "--no-animation", "-o", "out"}).exit_code, 0);
  const CliResult result = Tauwalk({"view", "out"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("error: out: no scene.glb"), std::string::npos) << result.err;
}

TEST_F(ViewCommandTest, AViewerFolderWithoutThePageIsAFailure) {
  ASSERT_EQ(Tauwalk({"run", "-q", "-o", "out"}).exit_code, 0);
  const CliResult result = Tauwalk({"view", "out", "--viewer-dir", "."});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("no viewer there"), std::string::npos) << result.err;
}

TEST_F(ViewCommandTest, APortOutOfRangeIsAUsageError) {
  const CliResult result = Tauwalk({"view", "out", "--port", "70000"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("--port"), std::string::npos) << result.err;
}

}  // namespace
}  // namespace tauwalk::test_support
