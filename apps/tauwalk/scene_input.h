// Where the scene of a command comes from: a tauwalk.scene/1 file, or the built-in street.
#pragma once

#include <string>

#include "tauwalk/core/result.h"
#include "tauwalk/scene/scene_desc.h"

namespace tauwalk::cli {

// The name errors in the built-in street would be reported under.
inline constexpr const char* kBuiltinStreetName = "built-in street";

// Loads and validates the scene file at `path`; with an empty path, the built-in street (validated
// too, so a broken built-in is reported rather than run). Every error is returned, not just the
// first.
Result<scene::SceneDesc> LoadSceneInput(const std::string& path);

// "3 obstacles, 1 actor".
std::string DescribeCounts(const scene::SceneDesc& scene);

}  // namespace tauwalk::cli
