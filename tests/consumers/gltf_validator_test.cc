// Our .glb files as the Khronos glTF-Validator sees them: no errors
// (tools/consumers/validate_gltf.mjs exits non-zero on any error and prints the messages).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "consumers/consumer_runner.h"
#include "consumers/export_fixtures.h"
#include "tauwalk/animation/skeleton.h"
#include "tauwalk/body/body.h"
#include "tauwalk/io/gltf.h"
#include "tauwalk/world/world.h"

namespace tauwalk {
namespace {

namespace fs = std::filesystem;
using test_support::RunCommand;
using test_support::ScratchDir;

const fs::path kConsumersDir = TAUWALK_CONSUMERS_DIR;
const std::string kNode = TAUWALK_NODE_EXECUTABLE;

class GltfValidatorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // scripts/setup.sh installs both; a skip here means it has not been run on this machine.
    if (kNode.empty()) GTEST_SKIP() << "node not found when configuring: run scripts/setup.sh";
    if (!fs::exists(kConsumersDir / "node_modules" / "gltf-validator")) {
      GTEST_SKIP() << "tools/consumers/node_modules missing: run scripts/setup.sh (npm ci)";
    }
  }

  // Writes `bytes` and validates them; returns the validator's exit code and output.
  test_support::CommandResult Validate(const std::string& name,
                                            const std::vector<std::uint8_t>& bytes) {
    const fs::path file = scratch_.path() / (name + ".glb");
    EXPECT_TRUE(test_support::WriteFile(file, std::string(bytes.begin(), bytes.end())));
    return RunCommand({kNode, (kConsumersDir / "validate_gltf.mjs").string(), file.string()});
  }

  ScratchDir scratch_{"gltf_validator"};
};

TEST_F(GltfValidatorTest, KerbsideWithTwoWalkersHasNoErrors) {
  const world::World world(test_support::KerbsideScene());
  const std::vector<io::GltfActor> actors = {
      test_support::HandBuiltActor("walker", 40, 30.0, {0, 0}),
      test_support::HandBuiltActor("jogger", 25, 50.0, {2, -3})};
  auto bytes = io::WriteGlb(world, actors);
  ASSERT_TRUE(bytes.ok()) << bytes.errors()[0].ToString();
  const auto result = Validate("kerbside", bytes.value());
  EXPECT_EQ(result.exit_code, 0) << result.output;
  // Warnings do not fail the validator; we keep them at zero too (engines act on some of them).
  EXPECT_NE(result.output.find(" 0 errors, 0 warnings"), std::string::npos) << result.output;
}

TEST_F(GltfValidatorTest, FullSkeletonFromTheBodyHasNoErrors) {
  auto body = body::MakeBody(1.75, 1.35);
  ASSERT_TRUE(body.ok());
  io::GltfActor actor;
  actor.name = "walker";
  actor.skeleton = animation::MakeSkeleton(body.value());
  actor.clip = test_support::HandBuiltClip(actor.skeleton, 30, 60.0, {1, 1});
  auto bytes = io::WriteGlb(world::World(test_support::KerbsideScene()), {&actor, 1});
  ASSERT_TRUE(bytes.ok()) << bytes.errors()[0].ToString();
  const auto result = Validate("full_skeleton", bytes.value());
  EXPECT_EQ(result.exit_code, 0) << result.output;
}

TEST_F(GltfValidatorTest, EmptySceneHasNoErrors) {
  auto bytes = io::WriteGlb(world::World(scene::SceneDesc{}), {});
  ASSERT_TRUE(bytes.ok());
  const auto result = Validate("empty", bytes.value());
  EXPECT_EQ(result.exit_code, 0) << result.output;
}

// The harness itself: a damaged file must fail, or the tests above would prove nothing.
TEST_F(GltfValidatorTest, ReportsErrorsInADamagedFile) {
  auto bytes = io::WriteGlb(world::World(test_support::KerbsideScene()), {});
  ASSERT_TRUE(bytes.ok());
  std::vector<std::uint8_t> damaged = bytes.value();
  damaged.resize(damaged.size() - 16);  // cuts into the BIN chunk
  const auto result = Validate("damaged", damaged);
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_EQ(result.output.find(" 0 errors"), std::string::npos) << result.output;
}

}  // namespace
}  // namespace tauwalk
