// Writing a run's output folder all at once: files go to a fresh temporary folder beside the target,
// which is then renamed into place. A failed run leaves no half folder and never destroys an earlier
// result; an existing folder is replaced only once the new one is complete.
#pragma once

#include <string>
#include <vector>

#include "tauwalk/core/result.h"

namespace tauwalk::io {

struct OutputFile {
  std::string name;      // File name inside the folder, no directories ("trace.json").
  std::string contents;  // Bytes to write.
};

// Writes `files` as the folder `dir` (created with its parents; replaced if it exists). On error,
// `dir` is as it was before and no temporary folder is left behind.
Status WriteOutputDir(const std::string& dir, const std::vector<OutputFile>& files);

}  // namespace tauwalk::io
