// Our BVH files as Blender's importer sees them: one bone per ROOT/JOINT (End Sites are not bones)
// and an action spanning every frame (tools/consumers/blender_import_bvh.py checks and raises).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "consumers/consumer_runner.h"
#include "consumers/export_fixtures.h"
#include "tauwalk/animation/skeleton.h"
#include "tauwalk/body/body.h"
#include "tauwalk/io/bvh.h"

namespace tauwalk {
namespace {

namespace fs = std::filesystem;
using test_support::RunCommand;
using test_support::ScratchDir;

const fs::path kConsumersDir = TAUWALK_CONSUMERS_DIR;
const std::string kBlender = TAUWALK_BLENDER_EXECUTABLE;

class BlenderBvhTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // scripts/setup.sh installs it; a skip here means it has not been run on this machine.
    if (kBlender.empty())
      GTEST_SKIP() << "blender not found when configuring: run scripts/setup.sh";
  }

  // Imports `bvh` in a headless Blender, expecting `bones` bones and `frames` frames.
  test_support::CommandResult Import(const std::string& name, const std::string& bvh,
                                          std::size_t bones, std::size_t frames) {
    const fs::path file = scratch_.path() / (name + ".bvh");
    EXPECT_TRUE(test_support::WriteFile(file, bvh));
    return RunCommand({kBlender, "--background", "--factory-startup", "--python-exit-code", "1",
                       "--python", (kConsumersDir / "blender_import_bvh.py").string(), "--",
                       file.string(), std::to_string(bones), std::to_string(frames)});
  }

  ScratchDir scratch_{"blender_bvh"};
};

TEST_F(BlenderBvhTest, ImportsEveryJointAsABoneAndEveryFrame) {
  const io::GltfActor actor = test_support::HandBuiltActor("walker", 40, 30.0, {0, 0});
  const auto result = Import("walker", io::BvhToText(actor.skeleton, actor.clip),
                             actor.skeleton.joints.size(), actor.clip.frames.size());
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("15 bones, frames 1..40 (40)"), std::string::npos) << result.output;
}

TEST_F(BlenderBvhTest, ImportsTheFullSkeletonFromTheBody) {
  auto body = body::MakeBody(1.75, 1.35);
  ASSERT_TRUE(body.ok());
  const animation::Skeleton skeleton = animation::MakeSkeleton(body.value());
  const animation::Clip clip = test_support::HandBuiltClip(skeleton, 30, 60.0, {1, 1});
  const auto result =
      Import("full", io::BvhToText(skeleton, clip), skeleton.joints.size(), clip.frames.size());
  EXPECT_EQ(result.exit_code, 0) << result.output;
}

// The harness itself: a wrong expectation must fail (Blender exits 0 on a failed script unless told
// otherwise), or the test above would prove nothing.
TEST_F(BlenderBvhTest, FailsWhenTheBoneCountDiffers) {
  const io::GltfActor actor = test_support::HandBuiltActor("walker", 10, 30.0, {0, 0});
  const auto result = Import("wrong", io::BvhToText(actor.skeleton, actor.clip),
                             actor.skeleton.joints.size() + 1, actor.clip.frames.size());
  EXPECT_NE(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("expected 16 bones, got 15"), std::string::npos) << result.output;
}

}  // namespace
}  // namespace tauwalk
