#include <fmt/core.h>

#include "commands.h"
#include "diagnostics.h"
#include "exit_codes.h"
#include "tauwalk/scene/builtin_scenes.h"
#include "tauwalk/scene/scene_loader.h"

namespace tauwalk::cli {

std::vector<std::string> BuiltinSceneNames() { return {"street"}; }

int SceneCommand(const std::string& name) {
  if (name != "street") {
    PrintError(fmt::format("no built-in scene '{}' (try: street)", name));
    return kExitBadInput;
  }
  std::string json = scene::SceneToJson(scene::StreetScene());
  if (json.empty() || json.back() != '\n') json += '\n';
  fmt::print("{}", json);
  return kExitOk;
}

}  // namespace tauwalk::cli
