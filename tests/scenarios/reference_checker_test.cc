// Our metrics against the independent reference checker shared/tools/tracecheck.py, which
// recomputes crossings, fractions, adjusted steps and the 0.4 L rule from trace.json alone.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "scenarios/scenario_runner.h"
#include "support/external_data.h"
#include "tauwalk/io/trace_json.h"
#include "tauwalk/scene/builtin_scenes.h"
#include "tauwalk/scene/scene_loader.h"

namespace tauwalk::test_support {
namespace {

constexpr double kAgreement = 0.01;  // tracecheck samples the swing at 1/400 of its length

std::string RunCommand(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
  pclose(pipe);
  return out;
}

class ReferenceCheckerTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ReferenceCheckerTest, AgreesWithTracecheck) {
  const std::filesystem::path tool = test_support::ReferenceChecker("tracecheck.py");
  if (!std::filesystem::exists(tool)) GTEST_SKIP() << test_support::NoReferenceChecker(tool);
  const ScenarioRun r =
      GetParam() == "street" ? RunScene(scene::StreetScene()) : RunSceneFile(GetParam());
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("tauwalk_tracecheck_" + GetParam());
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "trace.json") << io::TraceToJson(*r.world, r.run, r.metrics);
  std::ofstream(dir / "scene.json") << scene::SceneToJson(r.scene);
  const std::string out =
      RunCommand("python3 " + tool.string() + " " + (dir / "trace.json").string() + " " +
                 (dir / "scene.json").string());
  std::filesystem::remove_all(dir);
  const nlohmann::json checked = nlohmann::json::parse(out, nullptr, false);
  ASSERT_FALSE(checked.is_discarded()) << out;
  ASSERT_EQ(checked.size(), r.metrics.actors.size());
  for (const nlohmann::json& actor : checked) {
    const std::string id = actor["id"];
    SCOPED_TRACE("actor " + id);
    EXPECT_TRUE(actor["wrong_decisions"].empty()) << actor["wrong_decisions"].dump();
    EXPECT_TRUE(actor["crossed_unsteppable"].empty()) << actor["crossed_unsteppable"].dump();
    const eval::ActorMetrics& ours = r.actor(id);
    ASSERT_EQ(actor["crossings"].size(), ours.crossings.size());
    for (const nlohmann::json& c : actor["crossings"]) {
      const eval::CrossingFigures* mine = r.crossing(id, c["obstacle"]);
      ASSERT_NE(mine, nullptr) << c["obstacle"];
      EXPECT_NEAR(c["lead_fraction"].get<double>(), mine->lead_fraction, kAgreement);
      if (c.contains("trail_fraction")) {
        EXPECT_NEAR(c["trail_fraction"].get<double>(), mine->trail_fraction, kAgreement);
      }
      EXPECT_EQ(c["adjusted_steps_before"].get<std::vector<int>>(), mine->adjusted_steps_before);
      // Both swings' apexes clear the top.
      EXPECT_GT(c["lead_apex_over_m"].get<double>(), 0.1);
      if (c.contains("trail_apex_over_m")) {
        EXPECT_GT(c["trail_apex_over_m"].get<double>(), 0.1);
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, ReferenceCheckerTest,
                         ::testing::Values("street", "can.json", "hose.json", "close_cans.json",
                                           "rail_body_scaled.json", "threshold.json"),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                           std::string name = param_info.param;
                           for (char& ch : name) {
                             if (ch == '.') ch = '_';
                           }
                           return name;
                         });

}  // namespace
}  // namespace tauwalk::test_support
