// Scenes that ship with tauwalk.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

#include "tauwalk/scene/scene_desc.h"

namespace tauwalk::scene {

// The paper's street: buildings along both sides, lamp posts and letter boxes to walk around, a
// drinks can, a kerb-height planter and a hose to step over. `tauwalk run` uses it when given no
// file.
SceneDesc StreetScene();

// The crowd benchmark's ground: a flat square with boxes at random (1 m x 1 m x 2 m, as DetourCrowd
// and RVO2 are measured on) and low things to step over, and actors walking from random starts to
// goals about `trip_m` away. The same spec gives the same scene on every machine (its own
// generator, not <random>'s distributions, whose results the standard leaves to each library).
struct CrowdGridSpec {
  int actors = 1000;
  int boxes = 100;
  int low_obstacles = 0;  // Cans and kerb-height blocks (0.08 to 0.2 m), stepped over.
  double size_m = 200.0;  // The square's side, centred on the origin. [m]
  double trip_m = 100.0;  // Straight-line distance from start to goal. [m]
  double speed = 1.4;     // [m/s]
  std::uint64_t seed = 1;
};
// Named "grid-<actors>-<boxes>[-<low>]-s<seed>". Starts keep 1 m from each other and from the
// boxes; goals stay inside the square, clear of the boxes. Never fails: an actor or obstacle with
// no free place after many tries is left out.
SceneDesc CrowdGridScene(const CrowdGridSpec& spec);

// The spec a name "grid-<actors>-<boxes>[-<low>][-s<seed>]" asks for (the other fields at their
// defaults; counts up to 1,000,000), as CrowdGridScene names its scenes; nothing for any other
// name.
std::optional<CrowdGridSpec> ParseCrowdGridName(std::string_view name);

}  // namespace tauwalk::scene
