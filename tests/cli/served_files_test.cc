#include "served_files.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

#include <unistd.h>

#include "support/files.h"

namespace tauwalk::cli {
namespace {

namespace fs = std::filesystem;

class ServedFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const fs::path dir = fs::temp_directory_path() /
                         ("tauwalk_served_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
    root_ = fs::canonical(dir);
    fs::create_directories(root_ / "run" / "sub");
    fs::create_directories(root_ / "viewer");
    test_support::WriteFile(root_ / "run" / "trace.json", "{}");
    test_support::WriteFile(root_ / "run" / "sub" / "a.bvh", "x");
    test_support::WriteFile(root_ / "viewer" / "index.html", "<p>");
    test_support::WriteFile(root_ / "secret.txt", "no");
    roots_ = {{"/run/", root_ / "run"}, {"/viewer/", root_ / "viewer"}};
  }
  std::optional<fs::path> Resolve(std::string_view path) const {
    return ResolveServedPath(path, roots_);
  }

  void TearDown() override {
    std::error_code ec;
    fs::remove_all(root_, ec);
  }

  fs::path root_;
  std::vector<ServedRoot> roots_;
};

TEST_F(ServedFilesTest, ServesTheFilesOfEachFolderUnderItsPrefix) {
  EXPECT_EQ(Resolve("/run/trace.json"), root_ / "run" / "trace.json");
  EXPECT_EQ(Resolve("/run/sub/a.bvh"), root_ / "run" / "sub" / "a.bvh");
  EXPECT_EQ(Resolve("/viewer/index.html"), root_ / "viewer" / "index.html");
}

TEST_F(ServedFilesTest, RefusesTraversalHoweverItIsWritten) {
  // The server decodes %2e and %2f before asking, so these are what encoded traversal becomes.
  for (const char* path : {"/run/../secret.txt", "/run/sub/../../secret.txt", "/run/./trace.json",
                           "/run//trace.json", "/run/sub\\..\\..\\secret.txt", "/viewer/../run/trace.json",
                           "/run/trace.json/", "/run/", "/run", "/secret.txt", "/", "",
                           "run/trace.json", "/RUN/trace.json"}) {
    EXPECT_EQ(Resolve(path), std::nullopt) << path;
  }
}

TEST_F(ServedFilesTest, RefusesAbsolutePathsAndControlCharacters) {
  const std::string absolute = "/run/" + (root_ / "secret.txt").string();  // "/run//tmp/..."
  EXPECT_EQ(Resolve(absolute), std::nullopt);
  EXPECT_EQ(Resolve(std::string("/run/trace.json\0.html", 21)), std::nullopt);
  EXPECT_EQ(Resolve("/run/trace.json\n"), std::nullopt);
}

TEST_F(ServedFilesTest, RefusesFoldersAndMissingFiles) {
  EXPECT_EQ(Resolve("/run/sub"), std::nullopt);
  EXPECT_EQ(Resolve("/run/missing.json"), std::nullopt);
}

TEST_F(ServedFilesTest, RefusesALinkThatLeadsOutOfItsFolder) {
  fs::create_symlink(root_ / "secret.txt", root_ / "run" / "link.txt");
  fs::create_directory_symlink(root_, root_ / "run" / "up");
  EXPECT_EQ(Resolve("/run/link.txt"), std::nullopt);
  EXPECT_EQ(Resolve("/run/up/secret.txt"), std::nullopt);
  // A link that stays inside is fine.
  fs::create_symlink(root_ / "run" / "trace.json", root_ / "run" / "same.json");
  EXPECT_EQ(Resolve("/run/same.json"), root_ / "run" / "trace.json");
}

TEST_F(ServedFilesTest, TheLongestPrefixWins) {
  fs::create_directories(root_ / "three");
  test_support::WriteFile(root_ / "three" / "three.module.js", "export {}");
  roots_.push_back({"/viewer/three/", root_ / "three"});
  EXPECT_EQ(Resolve("/viewer/three/three.module.js"), root_ / "three" / "three.module.js");
  EXPECT_EQ(Resolve("/viewer/index.html"), root_ / "viewer" / "index.html");
}

TEST(ContentTypeFor, NamesWhatTheViewerLoads) {
  EXPECT_EQ(ContentTypeFor("a/scene.glb"), "model/gltf-binary");
  EXPECT_EQ(ContentTypeFor("trace.json"), "application/json");
  EXPECT_EQ(ContentTypeFor("viewer.js"), "text/javascript; charset=utf-8");
  EXPECT_EQ(ContentTypeFor("index.html"), "text/html; charset=utf-8");
  EXPECT_EQ(ContentTypeFor("walker.bvh"), "text/plain; charset=utf-8");
  EXPECT_EQ(ContentTypeFor("noextension"), "application/octet-stream");
}

}  // namespace
}  // namespace tauwalk::cli
