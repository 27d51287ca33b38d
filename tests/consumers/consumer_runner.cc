#include "consumers/consumer_runner.h"

#include <unistd.h>

namespace tauwalk::test_support {

ScratchDir::ScratchDir(const std::string& name) {
  path_ = std::filesystem::temp_directory_path() /
          ("tauwalk_" + name + "_" + std::to_string(static_cast<long>(getpid())));
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

ScratchDir::~ScratchDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

}  // namespace tauwalk::test_support
