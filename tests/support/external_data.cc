#include "support/external_data.h"

#include <cstdlib>

namespace tauwalk::test_support {
namespace {

namespace fs = std::filesystem;

// The environment variable `name` when set and not empty, else `configured`; relative to the
// project's folder.
fs::path FromEnvironment(const char* name, const char* configured) {
  const char* value = std::getenv(name);
  const fs::path path = value != nullptr && *value != '\0' ? fs::path(value) : fs::path(configured);
  return path.is_absolute() ? path : fs::path(TAUWALK_SOURCE_DIR) / path;
}

}  // namespace

fs::path SteerSuiteDir() {
  return FromEnvironment("TAUWALK_STEERSUITE_DIR", TAUWALK_STEERSUITE_DIR);
}

fs::path SteerSuiteCase(const std::string& name) { return SteerSuiteDir() / name; }

std::string NoSteerSuiteCases() {
  return "no SteerSuite cases at " + SteerSuiteDir().string() +
         ": get them with scripts/get_steersuite_cases.sh DIR (pinned, checked against "
         "scripts/steersuite/SHA256SUMS) and set TAUWALK_STEERSUITE_DIR=DIR";
}

fs::path ReferenceChecker(const std::string& name) {
  return FromEnvironment("TAUWALK_SHARED_DIR", TAUWALK_SHARED_DIR) / "tools" / name;
}

std::string NoReferenceChecker(const fs::path& checker) {
  return "no reference checker at " + checker.string() +
         ": the independent checkers come with the project's shared folder (tools/); put it "
         "beside the project as ../shared or set TAUWALK_SHARED_DIR to it";
}

}  // namespace tauwalk::test_support
