#include "cli/cli_runner.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <sstream>

#include "support/shell.h"

namespace tauwalk::test_support {

namespace fs = std::filesystem;
using test_support::ShellQuote;

std::vector<std::string> LinesStartingWith(const std::string& text, const std::string& prefix) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(prefix, 0) == 0) lines.push_back(line);
  }
  return lines;
}

void CliTest::SetUp() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string(info->test_suite_name()) + "_" + info->name();
  for (char& c : name) {
    if (c == '/') c = '_';
  }
  root_ = fs::temp_directory_path() / ("tauwalk_cli_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(root_);
  work_ = root_ / "work";
  capture_ = root_ / "capture";
  fs::create_directories(work_);
  fs::create_directories(capture_);
}

void CliTest::TearDown() {
  std::error_code ec;
  fs::remove_all(root_, ec);
}

CliResult CliTest::Tauwalk(const std::vector<std::string>& args) const {
  return Run(TAUWALK_CLI, args);
}

CliResult CliTest::Run(const std::string& program, const std::vector<std::string>& args) const {
  const fs::path out = capture_ / "stdout";
  const fs::path err = capture_ / "stderr";
  std::string command = "cd " + ShellQuote(work_.string()) + " && " + ShellQuote(program);
  for (const std::string& arg : args) command += " " + ShellQuote(arg);
  command += " >" + ShellQuote(out.string()) + " 2>" + ShellQuote(err.string()) + " </dev/null";
  const int status = std::system(command.c_str());
  CliResult result;
  result.exit_code = (status != -1 && WIFEXITED(status)) ? WEXITSTATUS(status) : -1;
  result.out = ReadFile(out);
  result.err = ReadFile(err);
  return result;
}

}  // namespace tauwalk::test_support
