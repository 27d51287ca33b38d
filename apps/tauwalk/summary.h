// What `tauwalk run` tells a person when it is done: per actor whether it got there, its gait, what
// it stepped over and walked around, how the crossings went, and any contacts; then the files
// written.
#pragma once

#include <string>
#include <vector>

#include "tauwalk/eval/metrics.h"
#include "tauwalk/scene/scene_desc.h"
#include "tauwalk/record/locomotion_record.h"
#include "tauwalk/world/world.h"

namespace tauwalk::cli {

// Several lines, each ending in a newline. Figures are the measured ones (metrics), decisions come
// from the record.
std::string FormatRunSummary(const scene::SceneDesc& scene, const world::World& world,
                             const record::RunRecord& run, const eval::RunMetrics& metrics);

// "files:" and one full path per line.
std::string FormatWrittenFiles(const std::vector<std::string>& paths);

}  // namespace tauwalk::cli
