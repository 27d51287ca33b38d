#include <gtest/gtest.h>

#include <string>

#include "cli/cli_runner.h"

namespace tauwalk::test_support {
namespace {

constexpr const char* kGoodScene = R"({
  "format": "tauwalk.scene/1",
  "name": "one-can",
  "obstacles": [
    {"id": "can", "shape": "cylinder", "center": [3, 0.05], "radius": 0.035, "height": 0.12}
  ],
  "actors": [
    {"id": "walker", "start": [0, 0], "goal": [6, 0]}
  ]
}
)";

// Three independent problems: a negative height, an unknown key, a speed out of range.
constexpr const char* kThreeProblems = R"({
  "format": "tauwalk.scene/1",
  "name": "three-problems",
  "obstacles": [
    {"id": "can", "shape": "cylinder", "center": [3, 0.05], "radius": 0.035, "height": -0.12},
    {"id": "post", "shape": "cylinder", "center": [5, 2], "radius": 0.08, "height": 3.5,
     "colour": "grey"}
  ],
  "actors": [
    {"id": "walker", "start": [0, 0], "goal": [6, 0], "speed": 9}
  ]
}
)";

using ValidateCommandTest = CliTest;

TEST_F(ValidateCommandTest, AcceptsGoodFile) {
  WriteFile(work() / "good.json", kGoodScene);
  const CliResult result = Tauwalk({"validate", "good.json"});
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.err, "");
  EXPECT_EQ(result.out.rfind("good.json: ok (1 obstacle", 0), 0u) << result.out;
  EXPECT_NE(result.out.find("1 actor"), std::string::npos) << result.out;
}

TEST_F(ValidateCommandTest, ListsEveryErrorAtOnce) {
  WriteFile(work() / "bad.json", kThreeProblems);
  const CliResult result = Tauwalk({"validate", "bad.json"});
  EXPECT_EQ(result.exit_code, 2);
  const auto errors = LinesStartingWith(result.err, "error:");
  ASSERT_EQ(errors.size(), 3u) << result.err;
  for (const std::string& error : errors) {
    EXPECT_EQ(error.rfind("error: bad.json: /", 0), 0u) << error;
  }
  EXPECT_NE(result.err.find("/obstacles/0/height"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("/obstacles/1/colour"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("/actors/0/speed"), std::string::npos) << result.err;
  EXPECT_EQ(result.out, "");
}

TEST_F(ValidateCommandTest, ChecksEveryFileGiven) {
  WriteFile(work() / "good.json", kGoodScene);
  WriteFile(work() / "bad.json", kThreeProblems);
  const CliResult result = Tauwalk({"validate", "bad.json", "good.json"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(LinesStartingWith(result.err, "error: bad.json").size(), 3u) << result.err;
  EXPECT_EQ(LinesStartingWith(result.out, "good.json: ok").size(), 1u) << result.out;
}

TEST_F(ValidateCommandTest, MissingFileIsBadInput) {
  const CliResult result = Tauwalk({"validate", "nowhere.json"});
  EXPECT_EQ(result.exit_code, 2);
  const auto errors = LinesStartingWith(result.err, "error:");
  ASSERT_EQ(errors.size(), 1u) << result.err;
  EXPECT_NE(errors[0].find("nowhere.json"), std::string::npos) << errors[0];
}

TEST_F(ValidateCommandTest, NoFileIsUsageError) { EXPECT_EQ(Tauwalk({"validate"}).exit_code, 2); }

}  // namespace
}  // namespace tauwalk::test_support
