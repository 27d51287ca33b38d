#include "served_files.h"

#include <system_error>

namespace tauwalk::cli {
namespace {

namespace fs = std::filesystem;

// Every segment of `relative` (the part after the prefix) is a plain name: not empty, not "." or
// "..", no separator of another system, nothing below a space.
bool IsPlainRelativePath(std::string_view relative) {
  if (relative.empty()) return false;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t end = relative.find('/', begin);
    const std::string_view segment =
        relative.substr(begin, end == std::string_view::npos ? std::string_view::npos : end - begin);
    if (segment.empty() || segment == "." || segment == "..") return false;
    for (const char c : segment) {
      if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f || c == '\\') return false;
    }
    if (end == std::string_view::npos) return true;
    begin = end + 1;
  }
}

// Whether `path` is `dir` or lies inside it (both canonical).
bool IsInside(const fs::path& path, const fs::path& dir) {
  auto p = path.begin();
  for (auto d = dir.begin(); d != dir.end(); ++d, ++p) {
    if (p == path.end() || *p != *d) return false;
  }
  return true;
}

}  // namespace

std::optional<fs::path> ResolveServedPath(std::string_view path,
                                          std::span<const ServedRoot> roots) {
  const ServedRoot* root = nullptr;
  for (const ServedRoot& r : roots) {
    if (path.starts_with(r.url_prefix) &&
        (root == nullptr || r.url_prefix.size() > root->url_prefix.size())) {
      root = &r;
    }
  }
  if (root == nullptr) return std::nullopt;
  const std::string_view relative = path.substr(root->url_prefix.size());
  if (!IsPlainRelativePath(relative)) return std::nullopt;

  std::error_code ec;
  const fs::path file = fs::canonical(root->dir / fs::path(relative), ec);
  if (ec || !IsInside(file, root->dir)) return std::nullopt;
  if (!fs::is_regular_file(file, ec) || ec) return std::nullopt;
  return file;
}

std::string ContentTypeFor(const fs::path& file) {
  const std::string ext = file.extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js" || ext == ".mjs") return "text/javascript; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".json") return "application/json";
  if (ext == ".glb") return "model/gltf-binary";
  if (ext == ".gltf") return "model/gltf+json";
  if (ext == ".bvh" || ext == ".txt" || ext == ".md") return "text/plain; charset=utf-8";
  if (ext == ".png") return "image/png";
  if (ext == ".svg") return "image/svg+xml";
  return "application/octet-stream";
}

}  // namespace tauwalk::cli
