// Every bad scene shipped in scenes/ is refused before anything is written: exit 2, one `error:`
// line naming the file (and the JSON path, except for malformed JSON), and an earlier output
// untouched.
#include <gtest/gtest.h>

#include <ostream>
#include <string>

#include "cli/cli_runner.h"

namespace tauwalk::test_support {
namespace {

namespace fs = std::filesystem;

struct BadScene {
  std::string file;          // In scenes/.
  std::string path_mention;  // Part of the JSON path the error must name; empty: no path.
};

// Names the case in test output by its file.
void PrintTo(const BadScene& scene, std::ostream* os) { *os << scene.file; }

std::string SceneFile(const BadScene& scene) {
  return std::string(TAUWALK_SOURCE_DIR) + "/scenes/" + scene.file;
}

class BadSceneTest : public CliTest, public ::testing::WithParamInterface<BadScene> {};

TEST_P(BadSceneTest, RunRefusesItAndLeavesEarlierOutputUntouched) {
  const std::string file = SceneFile(GetParam());
  ASSERT_TRUE(fs::exists(file)) << file;
  fs::create_directories(work() / "out");
  WriteFile(work() / "out" / "marker.txt", "an earlier run\n");

  const CliResult result = Tauwalk({"run", file, "-o", "out"});

  EXPECT_EQ(result.exit_code, 2) << result.err;
  const auto errors = LinesStartingWith(result.err, "error:");
  ASSERT_EQ(errors.size(), 1u) << result.err;
  EXPECT_NE(errors[0].find(file), std::string::npos) << errors[0];
  if (!GetParam().path_mention.empty()) {
    EXPECT_NE(errors[0].find(file + ": /"), std::string::npos) << errors[0];
    EXPECT_NE(errors[0].find(GetParam().path_mention), std::string::npos) << errors[0];
  }
  EXPECT_EQ(result.out, "");
  // The folder is as it was, and nothing (no temporary folder) was left beside it.
  EXPECT_EQ(Entries(work()), (std::set<std::string>{"out"}));
  EXPECT_EQ(Entries(work() / "out"), (std::set<std::string>{"marker.txt"}));
  EXPECT_EQ(ReadFile(work() / "out" / "marker.txt"), "an earlier run\n");
}

TEST_P(BadSceneTest, ValidateReportsIt) {
  const std::string file = SceneFile(GetParam());
  const CliResult result = Tauwalk({"validate", file});
  EXPECT_EQ(result.exit_code, 2) << result.err;
  const auto errors = LinesStartingWith(result.err, "error:");
  ASSERT_EQ(errors.size(), 1u) << result.err;
  EXPECT_NE(errors[0].find(file), std::string::npos) << errors[0];
  EXPECT_EQ(result.out, "");
}

// "bad_malformed.json" -> "bad_malformed".
std::string ParamName(const ::testing::TestParamInfo<BadScene>& param) {
  return param.param.file.substr(0, param.param.file.find('.'));
}

INSTANTIATE_TEST_SUITE_P(Scenes, BadSceneTest,
                         ::testing::Values(BadScene{"bad_malformed.json", ""},
                                           BadScene{"bad_negative_height.json", "/height"},
                                           BadScene{"bad_unknown_key.json", "/"},
                                           BadScene{"bad_start_inside_box.json", "/actors/"}),
                         ParamName);

}  // namespace
}  // namespace tauwalk::test_support
