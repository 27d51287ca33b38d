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
// Named "grid-<actors>-<boxes>[-<low>][-w<side>]-s<seed>", the side only when it is not the
// default 200 m (the trip and speed are not in the name). Starts keep 1 m from each other and from
// the boxes; goals stay inside the square, clear of the boxes. Never fails: an actor or obstacle
// with no free place after many tries is left out (so a small square holds fewer than asked for:
// starts 1 m apart at random fill at most about 70 % of a square metre each).
SceneDesc CrowdGridScene(const CrowdGridSpec& spec);

// How a crowd grid is named, for messages and help texts.
inline constexpr std::string_view kCrowdGridGrammar =
    "grid-<actors>-<boxes>[-<low obstacles>][-w<side m>][-s<seed>]";
// The sides a name may ask for. [m]
inline constexpr double kCrowdGridMinSide = 10.0;
inline constexpr double kCrowdGridMaxSide = 1000.0;

// The spec a name of kCrowdGridGrammar asks for, as CrowdGridScene names its scenes: counts up to
// 1,000,000; "-w<side>" a side within [kCrowdGridMinSide, kCrowdGridMaxSide] m (a decimal number,
// "w141.4"), with trips of 100 m as on the default 200 m square, or half the side on a smaller one;
// the other fields at their defaults. Nothing for any other name.
std::optional<CrowdGridSpec> ParseCrowdGridName(std::string_view name);

}  // namespace tauwalk::scene
