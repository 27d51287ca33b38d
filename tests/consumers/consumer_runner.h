// Runs a real consumer (node, Blender) on a file our exporters wrote, the way a person would from a
// shell, and captures what it printed.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "support/files.h"
#include "support/shell.h"

namespace tauwalk::test_support {

using test_support::CommandResult;
using test_support::RunCommand;
using test_support::WriteFile;

// A fresh empty folder for one test's files, unique across parallel test processes; removed by the
// destructor.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name);
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace tauwalk::test_support
