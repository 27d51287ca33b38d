// Running the built `tauwalk` binary from a test: each test gets a fresh folder to run in, and
// every run's exit code, stdout and stderr are captured (outside that folder, so a test can check
// that a run left nothing behind).
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "support/files.h"

namespace tauwalk::test_support {

struct CliResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

using test_support::Entries;
using test_support::ReadFile;
using test_support::WriteFile;
// The lines of `text` that start with `prefix`.
std::vector<std::string> LinesStartingWith(const std::string& text, const std::string& prefix);

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;

  // Runs `tauwalk ARGS...` in work().
  CliResult Tauwalk(const std::vector<std::string>& args) const;
  // Runs a program with arguments in work().
  CliResult Run(const std::string& program, const std::vector<std::string>& args) const;

  // Where commands run; empty at the start of each test.
  const std::filesystem::path& work() const { return work_; }

 private:
  std::filesystem::path root_;
  std::filesystem::path work_;
  std::filesystem::path capture_;
};

}  // namespace tauwalk::test_support
