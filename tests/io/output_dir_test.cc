#include "tauwalk/io/output_dir.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <set>
#include <string>

#include "support/files.h"
#include "support/temp_dir_test.h"

namespace tauwalk::io {
namespace {

namespace fs = std::filesystem;

using test_support::Entries;
using test_support::ReadFile;
using test_support::WriteFile;

// A fresh folder per test, removed afterwards, and an earlier output in it.
class OutputDirTest : public test_support::TempDirTest {
 protected:
  // An earlier output: trace.json and a marker file.
  fs::path MakeEarlierOutput() {
    const fs::path out = root_ / "out";
    fs::create_directories(out);
    WriteFile(out / "trace.json", "old trace");
    WriteFile(out / "marker.txt", "earlier run");
    return out;
  }

  void ExpectEarlierOutputUntouched() {
    const fs::path out = root_ / "out";
    EXPECT_EQ(Entries(out), (std::set<std::string>{"marker.txt", "trace.json"}));
    EXPECT_EQ(ReadFile(out / "trace.json"), "old trace");
    EXPECT_EQ(ReadFile(out / "marker.txt"), "earlier run");
  }
};

const std::vector<OutputFile> kFiles = {{"trace.json", "{\"a\": 1}\n"}, {"metrics.json", "{}\n"}};

TEST_F(OutputDirTest, CreatesFolderAndItsParents) {
  const fs::path out = root_ / "a" / "b" / "out";
  const Status status = WriteOutputDir(out.string(), kFiles);
  ASSERT_TRUE(status.ok()) << status.errors().front().ToString();
  EXPECT_EQ(Entries(out), (std::set<std::string>{"metrics.json", "trace.json"}));
  EXPECT_EQ(ReadFile(out / "trace.json"), "{\"a\": 1}\n");
  EXPECT_EQ(ReadFile(out / "metrics.json"), "{}\n");
  EXPECT_EQ(Entries(root_ / "a" / "b"), (std::set<std::string>{"out"}));
}

TEST_F(OutputDirTest, WritesExactBytes) {
  const std::string bytes("line\r\n\0binary\xff", 14);
  ASSERT_TRUE(WriteOutputDir((root_ / "out").string(), {{"blob.bin", bytes}}).ok());
  EXPECT_EQ(ReadFile(root_ / "out" / "blob.bin"), bytes);
}

TEST_F(OutputDirTest, ReplacesEarlierOutputFully) {
  MakeEarlierOutput();
  ASSERT_TRUE(WriteOutputDir((root_ / "out").string(), kFiles).ok());
  EXPECT_EQ(Entries(root_ / "out"), (std::set<std::string>{"metrics.json", "trace.json"}));
  EXPECT_EQ(ReadFile(root_ / "out" / "trace.json"), "{\"a\": 1}\n");
  EXPECT_EQ(Entries(root_), (std::set<std::string>{"out"}));  // No backup or temp folder left.
}

TEST_F(OutputDirTest, AcceptsTrailingSlashAndRelativePath) {
  const fs::path cwd = fs::current_path();
  fs::current_path(root_);
  const Status status = WriteOutputDir("out/", kFiles);
  fs::current_path(cwd);
  ASSERT_TRUE(status.ok()) << status.errors().front().ToString();
  EXPECT_EQ(Entries(root_), (std::set<std::string>{"out"}));
  EXPECT_EQ(Entries(root_ / "out"), (std::set<std::string>{"metrics.json", "trace.json"}));
}

TEST_F(OutputDirTest, FailedWriteLeavesEarlierOutputAndNoTempFolder) {
  MakeEarlierOutput();
  // Passes the name check but no file system takes it (NAME_MAX is 255): the write fails after the
  // temporary folder exists and the first file is in it.
  const std::vector<OutputFile> files = {{"trace.json", "new"}, {std::string(300, 'x'), "new"}};
  const Status status = WriteOutputDir((root_ / "out").string(), files);
  ASSERT_FALSE(status.ok());
  const Error& error = status.errors().front();
  EXPECT_EQ(error.code, ErrorCode::kIo);
  EXPECT_EQ(error.file, (root_ / "out").string());
  EXPECT_NE(error.message.find("xxxx"), std::string::npos) << error.message;
  EXPECT_NE(error.message.find("too long"), std::string::npos) << error.message;  // OS reason
  ExpectEarlierOutputUntouched();
  EXPECT_EQ(Entries(root_), (std::set<std::string>{"out"}));
}

TEST_F(OutputDirTest, RejectsNameWithSlashAndWritesNothing) {
  MakeEarlierOutput();
  const Status status = WriteOutputDir((root_ / "out").string(), {{"sub/trace.json", "new"}});
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.errors().front().message.find("sub/trace.json"), std::string::npos);
  ExpectEarlierOutputUntouched();
  EXPECT_EQ(Entries(root_), (std::set<std::string>{"out"}));
}

TEST_F(OutputDirTest, RejectsEmptyDotAndRepeatedNames) {
  for (const std::string name : {"", ".", ".."}) {
    EXPECT_FALSE(WriteOutputDir((root_ / "out").string(), {{name, "x"}}).ok()) << name;
  }
  EXPECT_FALSE(WriteOutputDir((root_ / "out").string(), {{"a", "1"}, {"a", "2"}}).ok());
  EXPECT_TRUE(Entries(root_).empty());
}

TEST_F(OutputDirTest, ParentThatIsAFileFailsCleanly) {
  WriteFile(root_ / "file", "not a folder");
  const Status status = WriteOutputDir((root_ / "file" / "out").string(), kFiles);
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.errors().front().code, ErrorCode::kIo);
  EXPECT_NE(status.errors().front().message.find("file"), std::string::npos);
  EXPECT_EQ(Entries(root_), (std::set<std::string>{"file"}));
  EXPECT_EQ(ReadFile(root_ / "file"), "not a folder");
}

TEST_F(OutputDirTest, TargetThatIsAFileIsLeftAlone) {
  WriteFile(root_ / "out", "a file");
  const Status status = WriteOutputDir((root_ / "out").string(), kFiles);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.errors().front().message.find("not a folder"), std::string::npos);
  EXPECT_EQ(ReadFile(root_ / "out"), "a file");
  EXPECT_EQ(Entries(root_), (std::set<std::string>{"out"}));
}

TEST_F(OutputDirTest, RefusesToReplaceFolderWithSubfolders) {
  // A home or project folder, not an earlier output: replacing it would delete it.
  const fs::path out = MakeEarlierOutput();
  fs::create_directories(out / "src");
  const Status status = WriteOutputDir(out.string(), kFiles);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.errors().front().message.find("src"), std::string::npos);
  EXPECT_EQ(Entries(out), (std::set<std::string>{"marker.txt", "src", "trace.json"}));
  EXPECT_EQ(Entries(root_), (std::set<std::string>{"out"}));
}

TEST_F(OutputDirTest, RefusesToReplaceCurrentFolder) {
  const fs::path cwd = fs::current_path();
  fs::current_path(root_);
  WriteFile(root_ / "keep.txt", "mine");
  const Status status = WriteOutputDir(".", kFiles);
  fs::current_path(cwd);
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(Entries(root_), (std::set<std::string>{"keep.txt"}));
}

TEST_F(OutputDirTest, FollowsSymbolicLinkToEarlierOutput) {
  const fs::path out = MakeEarlierOutput();
  fs::create_directory_symlink(out, root_ / "link");
  ASSERT_TRUE(WriteOutputDir((root_ / "link").string(), kFiles).ok());
  EXPECT_TRUE(fs::is_symlink(root_ / "link"));
  EXPECT_EQ(Entries(out), (std::set<std::string>{"metrics.json", "trace.json"}));
  EXPECT_EQ(Entries(root_), (std::set<std::string>{"link", "out"}));
}

TEST_F(OutputDirTest, EmptyFileListMakesEmptyFolder) {
  ASSERT_TRUE(WriteOutputDir((root_ / "out").string(), {}).ok());
  EXPECT_TRUE(fs::is_directory(root_ / "out"));
  EXPECT_TRUE(Entries(root_ / "out").empty());
}

TEST_F(OutputDirTest, UnwritableParentFailsWithReason) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes anywhere";
  const fs::path locked = root_ / "locked";
  fs::create_directories(locked);
  fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
  const Status status = WriteOutputDir((locked / "out").string(), kFiles);
  fs::permissions(locked, fs::perms::owner_all);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.errors().front().message.find("ermission"), std::string::npos);
  EXPECT_TRUE(Entries(locked).empty());
}

}  // namespace
}  // namespace tauwalk::io
