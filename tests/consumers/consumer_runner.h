// Runs a real consumer (node, Blender) on a file our exporters wrote, the way a person would from a
// shell, and captures what it printed.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace tauwalk::testing_consumers {

struct CommandResult {
  int exit_code = -1;  // The process's exit status; -1 when it did not exit normally.
  std::string output;  // stdout and stderr, interleaved.
};

// Runs `args` (args[0] the program) with stdin closed; each argument is passed as it is (quoted for
// the shell).
CommandResult RunCommand(const std::vector<std::string>& args);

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

// Writes `bytes` to `path`; false on failure.
bool WriteFile(const std::filesystem::path& path, const std::string& bytes);

}  // namespace tauwalk::testing_consumers
