// Reading and validating tauwalk.scene/1 JSON.
#pragma once

#include <string>
#include <string_view>

#include "tauwalk/core/result.h"
#include "tauwalk/scene/scene_desc.h"

namespace tauwalk::scene {

// Parses and validates scene JSON text. `source_name` is used in error messages (a file name).
// On failure returns every error found, each with the JSON path and what was expected.
Result<SceneDesc> ParseScene(std::string_view json_text, const std::string& source_name);

// Reads a file and parses it; an unreadable file is an ErrorCode::kIo error naming the file.
Result<SceneDesc> LoadSceneFile(const std::string& path);

// Checks the cross-field rules on an already-typed scene (repeated ids, starts and goals inside
// obstacles, ...). ParseScene calls it; it is public for scenes built in code.
Status ValidateScene(const SceneDesc& scene, const std::string& source_name);

// Serialises a scene back to tauwalk.scene/1 JSON (stable key order, so the output is byte-stable).
std::string SceneToJson(const SceneDesc& scene);

}  // namespace tauwalk::scene
