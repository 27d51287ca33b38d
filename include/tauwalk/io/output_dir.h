// Writing a run's output folder all at once: files go to a fresh temporary folder beside the
// target, which is then renamed into place. A failed run leaves no half folder and never destroys
// an earlier result; an existing folder is replaced only once the new one is complete.
#pragma once

#include <string>
#include <vector>

#include "tauwalk/core/result.h"

namespace tauwalk::io {

struct OutputFile {
  std::string name;      // File name inside the folder, no directories ("trace.json").
  std::string contents;  // Bytes to write, as they are.
};

// Writes `files` as the folder `dir` (created with its parents; replaced if it exists). On error,
// `dir` is as it was before and no temporary folder is left behind.
//
// - The new folder is built as ".<name>.tmp-<pid>-<n>" beside `dir`; an existing `dir` is moved
//   aside as ".<name>.old-<pid>-<n>" while the new one is renamed into place, then removed.
// - Replacing deletes the earlier folder, so only a folder that looks like an earlier output is
//   replaced: one holding plain files only, and not the current folder. A folder with subfolders
//   (a home or project folder), a `dir` that is a file, or "." is refused with ErrorCode::kIo.
// - `dir` may end in '/'; a symbolic link is followed and the folder it points to is replaced.
// - A file name that is empty, "." or "..", holds '/' or repeats is ErrorCode::kInvalidValue and
//   nothing is written.
// - File system failures are ErrorCode::kIo; the error's `file` is `dir` and its message names the
//   path that failed and the system's reason.
Status WriteOutputDir(const std::string& dir, const std::vector<OutputFile>& files);

}  // namespace tauwalk::io
