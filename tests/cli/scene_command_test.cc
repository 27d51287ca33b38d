#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "cli/cli_runner.h"

namespace tauwalk::test_support {
namespace {

using SceneCommandTest = CliTest;

TEST_F(SceneCommandTest, StreetParsesBackWithValidate) {
  const CliResult scene = Tauwalk({"scene", "street"});
  ASSERT_EQ(scene.exit_code, 0) << scene.err;
  EXPECT_EQ(scene.err, "");
  const nlohmann::json json = nlohmann::json::parse(scene.out);
  EXPECT_EQ(json["format"], "tauwalk.scene/1");
  EXPECT_FALSE(json["obstacles"].empty());
  WriteFile(work() / "street.json", scene.out);
  const CliResult validate = Tauwalk({"validate", "street.json"});
  EXPECT_EQ(validate.exit_code, 0) << validate.err;
  EXPECT_EQ(validate.out.rfind("street.json: ok (", 0), 0u) << validate.out;
}

TEST_F(SceneCommandTest, ACrowdGridIsWrittenAsTheSameValidSceneEachTime) {
  const CliResult scene = Tauwalk({"scene", "grid-12-3-2-w20-s7"});
  ASSERT_EQ(scene.exit_code, 0) << scene.err;
  const nlohmann::json json = nlohmann::json::parse(scene.out);
  EXPECT_EQ(json["name"], "grid-12-3-2-w20-s7");
  EXPECT_EQ(json["actors"].size(), 12u);
  EXPECT_EQ(json["obstacles"].size(), 5u);  // Three boxes and two low things.
  // The same name gives the same file.
  EXPECT_EQ(Tauwalk({"scene", "grid-12-3-2-w20-s7"}).out, scene.out);
  WriteFile(work() / "grid.json", scene.out);
  const CliResult validate = Tauwalk({"validate", "grid.json"});
  EXPECT_EQ(validate.exit_code, 0) << validate.err;
}

TEST_F(SceneCommandTest, EveryExperimentIsAValidSceneWithItsMeasurements) {
  for (const char* name : {"bottleneck-1.4", "corridor-1way-2", "corridor-2way-1", "rimea-1",
                           "rimea-6", "rimea-9", "rimea-9-two-exits", "rimea-12", "rimea-15",
                           "rimea-15-short", "rimea-15-long"}) {
    SCOPED_TRACE(name);
    const CliResult scene = Tauwalk({"scene", name});
    ASSERT_EQ(scene.exit_code, 0) << scene.err;
    const nlohmann::json json = nlohmann::json::parse(scene.out);
    EXPECT_EQ(json["name"], name);
    EXPECT_FALSE(json["measurements"]["lines"].empty());
    WriteFile(work() / "experiment.json", scene.out);
    const CliResult validate = Tauwalk({"validate", "experiment.json"});
    EXPECT_EQ(validate.exit_code, 0) << validate.err;
  }
}

TEST_F(SceneCommandTest, UnknownNameIsUsageError) {
  const CliResult result = Tauwalk({"scene", "moon"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.out, "");
  EXPECT_NE(result.err.find("no built-in scene 'moon'"), std::string::npos) << result.err;
}

}  // namespace
}  // namespace tauwalk::test_support
