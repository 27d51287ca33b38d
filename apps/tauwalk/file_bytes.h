// A file read whole, for the commands that read back what `tauwalk run` wrote.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace tauwalk::cli {

// The bytes of `path`, or nothing when it cannot be opened or read to its end.
std::optional<std::string> ReadFileBytes(const std::filesystem::path& path);

}  // namespace tauwalk::cli
