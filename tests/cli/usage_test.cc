#include <gtest/gtest.h>

#include <string>

#include "cli/cli_runner.h"

namespace tauwalk::test_support {
namespace {

using UsageTest = CliTest;

TEST_F(UsageTest, VersionPrintsVersion) {
  const CliResult result = Tauwalk({"--version"});
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_EQ(result.out.rfind("tauwalk ", 0), 0u) << result.out;
}

TEST_F(UsageTest, HelpExitsZero) {
  const CliResult result = Tauwalk({"--help"});
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_NE(result.out.find("run"), std::string::npos);
  EXPECT_NE(result.out.find("validate"), std::string::npos);
}

TEST_F(UsageTest, NoCommandIsUsageError) {
  const CliResult result = Tauwalk({});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(LinesStartingWith(result.err, "error:").size(), 1u) << result.err;
  EXPECT_EQ(result.out, "");
}

TEST_F(UsageTest, UnknownCommandOrOptionIsUsageError) {
  EXPECT_EQ(Tauwalk({"fly"}).exit_code, 2);
  EXPECT_EQ(Tauwalk({"run", "--colour", "red"}).exit_code, 2);
  EXPECT_EQ(Tauwalk({"run", "a.json", "b.json"}).exit_code, 2);
  EXPECT_TRUE(Entries(work()).empty());
}

}  // namespace
}  // namespace tauwalk::test_support
