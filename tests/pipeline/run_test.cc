#include "tauwalk/pipeline/run.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <system_error>
#include <vector>

#include "support/files.h"
#include "support/temp_dir_test.h"
#include "tauwalk/io/metrics_json.h"
#include "tauwalk/scene/scene_loader.h"

namespace tauwalk::pipeline {
namespace {

namespace fs = std::filesystem;
using test_support::Entries;
using test_support::ReadFile;

using PipelineRunTest = test_support::TempDirTest;

std::string ScenePath(const char* name) {
  return std::string(TAUWALK_SOURCE_DIR) + "/scenes/" + name;
}

// The scene of one can on the way, run with `options`.
Result<RunResult> RunCan(const RunOptions& options) {
  return pipeline::Run(scene::LoadSceneFile(ScenePath("can.json")).value(), options);
}

// What the README's Library section shows: a scene file to an output folder in a few lines.
TEST_F(PipelineRunTest, RunsASceneFileToAnOutputFolder) {
  const Result<scene::SceneDesc> scene = scene::LoadSceneFile(ScenePath("can.json"));
  ASSERT_TRUE(scene.ok());
  RunOptions options;
  options.output_dir = (root_ / "out").string();
  const Result<RunResult> run = pipeline::Run(scene.value(), options);
  ASSERT_TRUE(run.ok()) << run.errors().front().ToString();

  EXPECT_EQ(Entries(root_ / "out"),
            (std::set<std::string>{"trace.json", "metrics.json", "scene.json", "report.html",
                                   "trajectories.csv", "walker.bvh", "scene.glb"}));
  ASSERT_EQ(run->files.size(), 7u);
  for (const OutputFileInfo& file : run->files) {
    EXPECT_EQ(fs::path(file.path), fs::absolute(root_ / "out" / file.name).lexically_normal());
    EXPECT_EQ(fs::file_size(file.path), file.bytes) << file.name;
  }
  // The typed results are those of the files.
  ASSERT_EQ(run->record.actors.size(), 1u);
  EXPECT_TRUE(run->metrics.actors[0].reached_goal);
  EXPECT_EQ(run->metrics.step_overs, 1);
  ASSERT_EQ(run->animation.size(), 1u);
  EXPECT_TRUE(run->animation[0].has_value());
  EXPECT_GT(run->frames, 0u);
  EXPECT_EQ(run->steerbench.mean.actors, 1);
  ASSERT_EQ(run->realism.size(), 1u);
  EXPECT_EQ(run->realism[0].actor, "walker");
  EXPECT_GT(run->realism[0].judged, 0);
  const nlohmann::json metrics = nlohmann::json::parse(ReadFile(root_ / "out" / "metrics.json"));
  EXPECT_EQ(metrics["format"], "tauwalk.metrics/1");
  EXPECT_EQ(metrics["step_overs"], 1);
  EXPECT_TRUE(metrics["actors"][0].contains("animation"));
}

// The judgement made during the run and the one made from metrics.json read back agree row by
// row, as `tauwalk realism DIR` relies on.
TEST_F(PipelineRunTest, RealismFromTheFilesIsTheRunsRealism) {
  const Result<scene::SceneDesc> scene = scene::LoadSceneFile(ScenePath("can.json"));
  ASSERT_TRUE(scene.ok());
  RunOptions options;
  options.output_dir = (root_ / "out").string();
  const Result<RunResult> run = pipeline::Run(scene.value(), options);
  ASSERT_TRUE(run.ok());
  const std::string path = (root_ / "out" / "metrics.json").string();
  const Result<io::MetricsDocument> doc = io::MetricsFromJson(ReadFile(path), path);
  ASSERT_TRUE(doc.ok()) << doc.errors().front().ToString();
  const std::vector<eval::RealismTable> again = eval::JudgeRealism(
      doc->metrics, doc->animation, {run->record.actors[0].body.height});
  ASSERT_EQ(again.size(), 1u);
  ASSERT_EQ(again[0].rows.size(), run->realism[0].rows.size());
  for (std::size_t i = 0; i < again[0].rows.size(); ++i) {
    EXPECT_EQ(again[0].rows[i].measured, run->realism[0].rows[i].measured)
        << again[0].rows[i].figure;
    EXPECT_EQ(again[0].rows[i].status, run->realism[0].rows[i].status) << again[0].rows[i].figure;
  }
}

TEST_F(PipelineRunTest, ReportsEachStageInOrder) {
  RunOptions options;
  options.output_dir = (root_ / "out").string();
  std::vector<RunStage> stages;
  const Result<RunResult> run =
      pipeline::Run(scene::LoadSceneFile(ScenePath("can.json")).value(), options,
          [&stages](const RunProgress& p) {
            if (stages.empty() || stages.back() != p.stage) stages.push_back(p.stage);
          });
  ASSERT_TRUE(run.ok());
  EXPECT_EQ(stages,
            (std::vector<RunStage>{RunStage::kSimulating, RunStage::kAnimating, RunStage::kWriting}));
}

TEST_F(PipelineRunTest, NoActorPosedWritesNoBvhAndNoGlb) {
  RunOptions options;
  options.output_dir = (root_ / "out").string();
  options.posed = {false};
  const Result<RunResult> run = RunCan(options);
  ASSERT_TRUE(run.ok());
  EXPECT_EQ(Entries(root_ / "out"),
            (std::set<std::string>{"trace.json", "metrics.json", "scene.json", "report.html",
                                   "trajectories.csv"}));
  EXPECT_TRUE(run->animation.empty());
  EXPECT_EQ(run->frames, 0u);
}

TEST_F(PipelineRunTest, BadOptionsAreErrorsAndWriteNothing) {
  RunOptions options;
  options.output_dir = (root_ / "out").string();
  options.posed = {true, false};  // The scene has one actor.
  options.pose.fps = 0.0;
  const Result<RunResult> run = RunCan(options);
  ASSERT_FALSE(run.ok());
  std::set<std::string> paths;
  for (const Error& e : run.errors()) {
    EXPECT_EQ(e.code, ErrorCode::kInvalidValue);
    paths.insert(e.path);
  }
  EXPECT_EQ(paths, (std::set<std::string>{"posed", "pose.fps"}));
  EXPECT_FALSE(fs::exists(root_ / "out"));
}

TEST_F(PipelineRunTest, UnwritableFolderIsAnIoErrorNamingIt) {
  const fs::path file = root_ / "a_file";
  ASSERT_TRUE(test_support::WriteFile(file, "not a folder"));
  RunOptions options;
  options.output_dir = file.string();
  const Result<RunResult> run = RunCan(options);
  ASSERT_FALSE(run.ok());
  EXPECT_EQ(run.errors().front().code, ErrorCode::kIo);
  EXPECT_EQ(run.errors().front().file, file.string());
  EXPECT_EQ(ReadFile(file), "not a folder");
}

TEST(BvhFileNameTest, ReplacesUnsafeCharactersAndKeepsNamesUnique) {
  std::vector<std::string> taken = {"trace.json"};
  EXPECT_EQ(BvhFileName("walker", taken), "walker.bvh");
  EXPECT_EQ(BvhFileName("walker", taken), "walker_2.bvh");
  EXPECT_EQ(BvhFileName("a/b c", taken), "a_b_c.bvh");
  EXPECT_EQ(BvhFileName(".hidden", taken), "actor.hidden.bvh");
  EXPECT_EQ(BvhFileName("", taken), "actor.bvh");
}

}  // namespace
}  // namespace tauwalk::pipeline
