#include <fmt/core.h>

#include <optional>
#include <utility>

#include "commands.h"
#include "diagnostics.h"
#include "exit_codes.h"
#include "tauwalk/scene/builtin_scenes.h"
#include "tauwalk/scene/experiment_scenes.h"
#include "tauwalk/scene/scene_loader.h"

namespace tauwalk::cli {

int SceneCommand(const std::string& name) {
  scene::SceneDesc built;
  if (name == "street") {
    built = scene::StreetScene();
  } else if (const std::optional<scene::CrowdGridSpec> grid = scene::ParseCrowdGridName(name)) {
    // The crowd grids of `tauwalk bench`, as files to run, edit or compare.
    built = scene::CrowdGridScene(*grid);
  } else if (std::optional<scene::SceneDesc> experiment = scene::ExperimentScene(name)) {
    // The crowd experiments of `tauwalk experiments`, with their measurement lines and areas.
    built = std::move(*experiment);
  } else {
    PrintError(fmt::format("no built-in scene '{}' (try: street, {}, or an experiment: {})", name,
                           scene::kCrowdGridGrammar, scene::kExperimentGrammar));
    return kExitBadInput;
  }
  std::string json = scene::SceneToJson(built);
  if (json.empty() || json.back() != '\n') json += '\n';
  fmt::print("{}", json);
  return kExitOk;
}

}  // namespace tauwalk::cli
