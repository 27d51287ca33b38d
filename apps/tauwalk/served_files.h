// What `tauwalk view` may serve: files under a few folders, each behind its own URL prefix, and
// nothing else. Kept apart from the server so that the rules can be tested without a socket.
#pragma once

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace tauwalk::cli {

// A folder served read-only under a URL prefix: "/run/" → the run's output folder.
struct ServedRoot {
  std::string url_prefix;      // Starts and ends with '/'.
  std::filesystem::path dir;   // Absolute, canonical.
};

// The file a request path (already percent-decoded, without its query) names, or nothing when it
// names none that may be served: a path outside every prefix; one with a "." or ".." segment, an
// empty segment, a backslash, a NUL or a control character (however they were encoded in the
// request); one that leads, through symbolic links, outside its folder; or one that is not a
// regular file. The longest matching prefix wins.
std::optional<std::filesystem::path> ResolveServedPath(std::string_view path,
                                                       std::span<const ServedRoot> roots);

// The Content-Type for a file, by its extension ("application/octet-stream" when unknown).
std::string ContentTypeFor(const std::filesystem::path& file);

}  // namespace tauwalk::cli
