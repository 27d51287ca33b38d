#include "tauwalk/io/output_dir.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <set>
#include <system_error>

namespace tauwalk::io {
namespace {

namespace fs = std::filesystem;

// Distinguishes the temporary and backup folders of several writes in one process; the pid
// distinguishes processes writing beside the same folder.
std::atomic<unsigned long> g_counter{0};

Error IoError(const std::string& dir, const std::string& what, const std::error_code& ec) {
  return Error{ErrorCode::kIo, dir, "", what + ": " + ec.message()};
}

Error IoError(const std::string& dir, const std::string& what) {
  return Error{ErrorCode::kIo, dir, "", what};
}

Error ErrnoError(const std::string& dir, const std::string& what) {
  return IoError(dir, what, std::error_code(errno, std::generic_category()));
}

std::string Quoted(const fs::path& p) { return "'" + p.string() + "'"; }

Status CheckNames(const std::string& dir, const std::vector<OutputFile>& files) {
  std::vector<Error> errors;
  std::set<std::string> seen;
  for (const OutputFile& file : files) {
    const std::string& name = file.name;
    if (name.empty() || name == "." || name == ".." ||
        name.find_first_of(std::string("/\0", 2)) != std::string::npos) {
      errors.push_back({ErrorCode::kInvalidValue, dir, "",
                        "output file name must be a plain file name, got '" + name + "'"});
    } else if (!seen.insert(name).second) {
      errors.push_back(
          {ErrorCode::kInvalidValue, dir, "", "output file '" + name + "' given twice"});
    }
  }
  return errors;
}

// The folder to write, as a path whose last element is a real name ("out/" -> "out", "." -> the
// absolute current folder). A symbolic link is followed, so the output lands where it points.
Result<fs::path> ResolveTarget(const std::string& dir) {
  std::error_code ec;
  fs::path target = fs::path(dir).lexically_normal();
  if (!target.has_filename()) target = target.parent_path();
  if (target.empty() || target.filename() == "." || target.filename() == "..") {
    target = fs::absolute(target.empty() ? fs::path(".") : target, ec).lexically_normal();
    if (ec) return IoError(dir, "cannot resolve the output folder", ec);
    if (!target.has_filename()) target = target.parent_path();
  }
  if (target.empty() || !target.has_filename() || target.filename() == "." ||
      target.filename() == "..") {
    return IoError(dir, "not a folder that can be written: " + Quoted(target));
  }
  if (fs::is_symlink(fs::symlink_status(target, ec))) {
    target = fs::canonical(target, ec);
    if (ec) return IoError(dir, "cannot follow the link " + Quoted(dir), ec);
  }
  return target;
}

// Whether `target` exists and may be replaced. Replacing removes the earlier folder, so only a
// folder that looks like an earlier output is replaced: it holds plain files only (tauwalk writes
// no subfolders) and is not the current folder. `tauwalk run -o .` or `-o ~` is refused, not
// obeyed.
Result<bool> CheckExisting(const std::string& dir, const fs::path& target) {
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(target, ec);
  if (status.type() == fs::file_type::not_found) return false;
  if (ec) return IoError(dir, "cannot inspect " + Quoted(target), ec);
  if (status.type() != fs::file_type::directory) {
    return IoError(dir, Quoted(target) + " exists and is not a folder");
  }
  if (fs::equivalent(target, fs::current_path(ec), ec)) {
    return IoError(dir, "refusing to replace the current folder " + Quoted(target));
  }
  fs::directory_iterator it(target, ec);
  if (ec) return IoError(dir, "cannot list " + Quoted(target), ec);
  for (; it != fs::directory_iterator(); it.increment(ec)) {
    if (it->symlink_status(ec).type() != fs::file_type::regular) {
      return IoError(dir, "refusing to replace " + Quoted(target) + ": it holds " +
                              Quoted(it->path().filename()) +
                              ", which is not a plain file, so it is not an earlier output");
    }
  }
  if (ec) return IoError(dir, "cannot list " + Quoted(target), ec);
  return true;
}

// A sibling of `target` that does not exist yet: ".<name>.<kind>-<pid>-<counter>".
fs::path SiblingName(const fs::path& target, const char* kind) {
  const std::string name = "." + target.filename().string() + "." + kind + "-" +
                           std::to_string(::getpid()) + "-" + std::to_string(g_counter++);
  return target.parent_path() / name;
}

Result<fs::path> CreateTemp(const std::string& dir, const fs::path& target) {
  constexpr int kAttempts = 100;
  std::error_code ec;
  for (int i = 0; i < kAttempts; ++i) {
    fs::path temp = SiblingName(target, "tmp");
    if (fs::create_directory(temp, ec)) return temp;
    if (ec) return IoError(dir, "cannot create the temporary folder " + Quoted(temp), ec);
  }
  return IoError(dir, "cannot find a free temporary folder name beside " + Quoted(target));
}

Status WriteFile(const std::string& dir, const fs::path& path, const std::string& contents) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) return ErrnoError(dir, "cannot create " + Quoted(path));
  const std::size_t written = std::fwrite(contents.data(), 1, contents.size(), file);
  if (written != contents.size()) {
    const Error error = ErrnoError(dir, "cannot write " + Quoted(path));
    std::fclose(file);
    return error;
  }
  if (std::fclose(file) != 0) return ErrnoError(dir, "cannot write " + Quoted(path));
  return {};
}

void RemoveQuietly(const fs::path& path) {
  std::error_code ignored;
  fs::remove_all(path, ignored);
}

}  // namespace

Status WriteOutputDir(const std::string& dir, const std::vector<OutputFile>& files) {
  if (Status names = CheckNames(dir, files); !names.ok()) return names;
  Result<fs::path> resolved = ResolveTarget(dir);
  if (!resolved.ok()) return resolved.errors();
  const fs::path target = std::move(resolved).value();
  Result<bool> existing = CheckExisting(dir, target);
  if (!existing.ok()) return existing.errors();
  const bool replace = existing.value();

  std::error_code ec;
  const fs::path parent = target.parent_path();
  if (!parent.empty() && (fs::create_directories(parent, ec), ec)) {
    return IoError(dir, "cannot create the folder " + Quoted(parent), ec);
  }
  Result<fs::path> created = CreateTemp(dir, target);
  if (!created.ok()) return created.errors();
  const fs::path temp = std::move(created).value();

  for (const OutputFile& file : files) {
    if (Status written = WriteFile(dir, temp / file.name, file.contents); !written.ok()) {
      RemoveQuietly(temp);
      return written;
    }
  }

  // The earlier folder is moved aside, not deleted, until the new one is in place.
  fs::path backup;
  if (replace) {
    backup = SiblingName(target, "old");
    fs::rename(target, backup, ec);
    if (ec) {
      RemoveQuietly(temp);
      return IoError(dir, "cannot move the earlier " + Quoted(target) + " aside", ec);
    }
  }
  fs::rename(temp, target, ec);
  if (ec) {
    const Error error = IoError(dir, "cannot move the new folder into " + Quoted(target), ec);
    if (replace) {
      std::error_code restore_ec;
      fs::rename(backup, target, restore_ec);
    }
    RemoveQuietly(temp);
    return error;
  }
  // The new output is complete and in place; a backup that cannot be removed is left rather than
  // reported, since reporting would claim the write failed.
  if (replace) RemoveQuietly(backup);
  return {};
}

}  // namespace tauwalk::io
