#include <fmt/core.h>

#include <optional>

#include "commands.h"
#include "diagnostics.h"
#include "exit_codes.h"
#include "tauwalk/scene/builtin_scenes.h"
#include "tauwalk/scene/scene_loader.h"

namespace tauwalk::cli {

int SceneCommand(const std::string& name) {
  scene::SceneDesc built;
  if (name == "street") {
    built = scene::StreetScene();
  } else if (const std::optional<scene::CrowdGridSpec> grid = scene::ParseCrowdGridName(name)) {
    // The crowd grids of `tauwalk bench`, as files to run, edit or compare.
    built = scene::CrowdGridScene(*grid);
  } else {
    PrintError(fmt::format("no built-in scene '{}' (try: street, or {})", name,
                           scene::kCrowdGridGrammar));
    return kExitBadInput;
  }
  std::string json = scene::SceneToJson(built);
  if (json.empty() || json.back() != '\n') json += '\n';
  fmt::print("{}", json);
  return kExitOk;
}

}  // namespace tauwalk::cli
