// SteerSuite's public test cases with up to 20 agents, run end to end: every actor reaches its
// goal, no collision with what cannot be stepped over, no two bodies overlapping. The scores go to
// the test log as a table row per case (case | actors | obstacle collisions | body overlaps | time
// | effort | length ratio | composite02, means over the actors).
#include <gtest/gtest.h>

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "support/external_data.h"
#include "tauwalk/eval/steerbench.h"
#include "tauwalk/scene/steersuite_loader.h"
#include "tauwalk/sim/simulation.h"
#include "tauwalk/world/world.h"

namespace tauwalk::test_support {
namespace {

const std::filesystem::path kSuite = test_support::SteerSuiteDir();

// Everything wrong with one case's run, in words; empty when every actor arrived untouched.
std::vector<std::string> RunCase(const char* name) {
  std::vector<std::string> problems;
  const std::filesystem::path file = kSuite / name;
  const Result<scene::SceneDesc> scene = scene::LoadSteerSuiteFile(file.string());
  if (!scene.ok()) return {scene.errors().front().ToString()};
  const world::World world(scene.value());
  const Result<record::RunRecord> run = sim::Simulate(scene.value(), world);
  if (!run.ok()) return {run.errors().front().ToString()};
  const eval::SteerBenchScores scores =
      eval::ScoreSteerBench(world, run.value(), eval::RoutesFromScene(scene.value()));
  for (std::size_t i = 0; i < run.value().actors.size(); ++i) {
    const record::ActorRecord& actor = run.value().actors[i];
    const eval::SteerBenchActorScore& score = scores.actors[i];
    if (!actor.reached_goal) {
      problems.push_back(actor.name + " " + record::EndReasonName(actor.end_reason) + " " +
                         actor.end_detail);
    }
    if (score.obstacle_collisions > 0) {
      problems.push_back(actor.name + " " + std::to_string(score.obstacle_collisions) +
                         " obstacle collisions");
    }
    if (score.actor_collisions > 0) {
      problems.push_back(actor.name + " " + std::to_string(score.actor_collisions) +
                         " body overlaps");
    }
  }
  const eval::SteerBenchMean& m = scores.mean;
  std::printf("| %s | %d | %.2f | %.2f | %.1f | %.1f | %.3f | %.1f |\n", name, m.actors,
              m.obstacle_collisions, m.actor_collisions, m.time_s, m.effort_j_per_kg,
              m.length_ratio, m.composite02);
  return problems;
}

std::string Join(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += l + "; ";
  return out;
}

std::string CaseName(const ::testing::TestParamInfo<const char*>& param) {
  std::string name = param.param;
  name = name.substr(0, name.size() - 4);
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

class SteerSuiteCaseTest : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(kSuite / GetParam()))
      GTEST_SKIP() << test_support::NoSteerSuiteCases();
  }
};

TEST_P(SteerSuiteCaseTest, EveryoneArrivesWithoutCollisions) {
  const std::vector<std::string> problems = RunCase(GetParam());
  EXPECT_TRUE(problems.empty()) << Join(problems);
}

INSTANTIATE_TEST_SUITE_P(
    UpToTwentyAgents, SteerSuiteCaseTest,
    ::testing::Values(
        "3-squeeze.xml", "3-way-confusion-1.xml", "3-way-confusion-2.xml",
        "4-way-confusion-obstacle.xml", "4-way-confusion.xml", "almost-Vortex.xml",
        "almost_vortex2.xml", "circle-20.xml", "concentric-circles-noise.xml",
        "concentric-circles.xml", "crossing-1.xml", "crossing-2.xml", "crossing-3.xml",
        "crossing-4.xml", "crossing-5.xml", "crossing-6.xml", "crossing-obstacle.xml",
        "crossing-trick.xml", "curves.xml", "cut-across-1.xml", "cut-across-2.xml",
        "doorway-one-way.xml", "double-squeeze.xml", "doorway-two-way.xml",
        "dragon_age/brc100d-1Agent.xml", "dragon_age/brc100d.xml", "fan-in.xml", "fan-out.xml",
        "frogger.xml", "fun.xml", "more/4-way-confusion-obstacle.xml", "more/4-way-confusion.xml",
        "more/circle-10.xml", "more/circle-15.xml", "more/circle-20.xml",
        "more/circle-obstacle-10.xml", "more/circle-obstacle-15.xml", "more/circle-obstacle-20.xml",
        "more/oncoming-1.xml", "more/oncoming-groups.xml", "more/testcase-0.xml", "oncoming-1.xml",
        "oncoming-2.xml", "oncoming-3.xml", "oncoming-4.xml", "oncoming-group-ref-alone.xml",
        "oncoming-groups.xml", "oncoming-obstacle.xml", "oncoming-trick.xml",
        "overtake-obstacle.xml", "overtake.xml", "plain-obstructed.xml", "plain-unobstructed.xml",
        "similar-direction.xml", "simple-1.xml", "simple-2.xml", "simple-3.xml",
        "simple-obstacle-1.xml", "simple-obstacle-2.xml", "simple-obstacle-example.xml",
        "simple-wall.xml", "simple_examplev2.xml", "squeeze.xml", "surprise-1.xml",
        "surprise-2.xml", "testing.xml", "wall-squeeze.xml"),
    CaseName);

}  // namespace
}  // namespace tauwalk::test_support
