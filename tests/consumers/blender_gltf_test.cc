// Our .glb files as Blender's glTF importer sees them: every actor an armature with one bone per
// joint and an action, a body mesh deformed by it, and the root where the clip puts it at the last
// frame (tools/consumers/blender_import_glb.py checks and raises).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "consumers/consumer_runner.h"
#include "consumers/export_fixtures.h"
#include "tauwalk/io/gltf.h"
#include "tauwalk/world/world.h"

namespace tauwalk {
namespace {

namespace fs = std::filesystem;
using test_support::RunCommand;
using test_support::ScratchDir;

const fs::path kConsumersDir = TAUWALK_CONSUMERS_DIR;
const std::string kBlender = TAUWALK_BLENDER_EXECUTABLE;

// "NAME:BONES:X,Y,Z" for blender_import_glb.py: the root's position at the last frame.
std::string Expectation(const io::GltfActor& actor) {
  const Vec3& p = actor.clip.frames.back().root_position;
  char position[96];
  std::snprintf(position, sizeof(position), "%.6f,%.6f,%.6f", p.x(), p.y(), p.z());
  return actor.name + ":" + std::to_string(actor.skeleton.joints.size()) + ":" + position;
}

TEST(BlenderGltfTest, ImportsEveryActorAsAnAnimatedArmatureWithItsBody) {
  // scripts/setup.sh installs it; a skip here means it has not been run on this machine.
  if (kBlender.empty()) GTEST_SKIP() << "blender not found when configuring: run scripts/setup.sh";
  const std::vector<io::GltfActor> actors = {
      test_support::HandBuiltActor("walker", 40, 30.0, {0, 0}),
      test_support::HandBuiltActor("jogger", 25, 50.0, {2, -3})};
  auto bytes = io::WriteGlb(world::World(test_support::KerbsideScene()), actors);
  ASSERT_TRUE(bytes.ok()) << bytes.errors()[0].ToString();
  const ScratchDir scratch("blender_gltf");
  const fs::path file = scratch.path() / "kerbside.glb";
  ASSERT_TRUE(test_support::WriteFile(file, std::string(bytes->begin(), bytes->end())));
  const auto result =
      RunCommand({kBlender, "--background", "--factory-startup", "--python-exit-code", "1",
                  "--python", (kConsumersDir / "blender_import_glb.py").string(), "--",
                  file.string(), Expectation(actors[0]), Expectation(actors[1])});
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("blender_import_glb: jogger: 15 bones"), std::string::npos)
      << result.output;
}

}  // namespace
}  // namespace tauwalk
