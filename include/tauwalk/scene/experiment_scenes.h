// The crowd experiments of pedestrian research as scenes (docs/crowd-validation.md): bottlenecks,
// corridors at set densities, and the RiMEA verification tests, each with the measurement lines
// and areas its figures are read from. Every wall is planned; every actor leaves at its goal.
// Same spec, same scene, on every machine (scene::CrowdGridScene's generator).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tauwalk/scene/scene_desc.h"

namespace tauwalk::scene {

// The walls of the experiments. [m]
inline constexpr double kExperimentWallThickness = 0.3;
inline constexpr double kExperimentWallHeight = 2.5;

// People of the experiments: free speeds and statures with a spread, drawn from `seed`.
struct CrowdPeopleSpec {
  double speed_mean = 1.34;  // Weidmann 1993 (pedestrian-flow-data.md §2). [m/s]
  double speed_sd = 0.26;    // [m/s]
  double speed_min = 0.8, speed_max = 1.8;  // Draws are clipped to this. [m/s]
  double height_mean = 1.72;  // Adult stature (human-locomotion-data.md). [m]
  double height_sd = 0.09;    // [m]
  double height_min = 1.5, height_max = 1.95;  // [m]
  std::uint64_t seed = 1;
};

// A room 8 m wide (z) and `depth_m` deep (x < 0), its front wall at x = 0 with one door of
// `width_m` centred in it; people on a staggered grid filling the room from the front, goals 8 m
// past the door (x = 8, each at its own z within ±3 m) with a goal radius of 1 m. Measured: the line
// "door" across the doorway at x = 0 and the area "front" 1 m deep in front of it, as wide as the
// door.
struct BottleneckSpec {
  double width_m = 1.4;  // The door. [m] [0.4, 4]
  // People; 0: at least 115 per metre of door (Liao 2015: enough for a steady flow), and 180.
  int people = 0;
  // The room's depth; 0: 12 m, deeper when the people would start above 3 per m². [m]
  double depth_m = 0.0;
  CrowdPeopleSpec crowd;
};
SceneDesc BottleneckScene(const BottleneckSpec& spec);
// The people a bottleneck gets when spec.people is 0.
int BottleneckPeople(double width_m);

// A corridor `width_m` wide along +x from x = 0 to `length_m`, open at both ends, walls along its
// sides. One-way: people fill its first `fill_m` at `density` (a staggered grid), walking to goals
// 1 m past the far end. Two-way: as many again fill its last `fill_m`, walking the other way, so
// that the two groups meet in the middle. Measured: the area "middle", 2 m x 2 m at the centre of
// the one-way block (the corridor's middle when two-way), and the lines "end" (at x = length_m) and,
// two-way, "start" (at x = 0, counting people going -x).
struct CorridorSpec {
  double density = 1.0;     // At the start. [1/m²] [0.1, 6]
  bool two_way = false;
  double width_m = 4.0;     // [m]
  double length_m = 40.0;   // [m]
  double fill_m = 20.0;     // [m] [<= length_m, <= length_m / 2 two-way]
  CrowdPeopleSpec crowd;
};
SceneDesc CorridorScene(const CorridorSpec& spec);

// The RiMEA tests (pedestrian-flow-data.md §4), as docs/crowd-validation.md describes their
// geometry:
// 1: one person walks a 2 m x 40 m corridor at 1.33 m/s (line "end" at 40 m);
// 6: 20 people start in the first 6 m of a 2 m corridor 12 m long that turns 90 degrees left into
//    another 12 m (line "end");
// 9: `people` in a 30 m x 20 m room with four 1 m exits, two in each long wall 0.5 m from the
//    corners (lines "exit_0".."exit_3"); each walks to the nearest open exit. `two_exits` closes
//    the two in the wall at z = -10;
// 12: 150 people in a 10 m x 10 m room, a 1 m door into a second room 10 m x 10 m, a 1 m door out
//    (lines "door_1", "door_2"; areas "front_1", "front_2" 1 m deep before each);
// 15: 500 people in the first 40 m of a 5 m corridor 50 m long that turns 90 degrees left into
//    another 10 m ("corner"); or the same crowd in a straight corridor as long as the route along
//    the inner walls ("short", 60 m) or the outer ones ("long", 70 m). Line "end".
enum class RimeaVariant { kDefault, kTwoExits, kShort, kLong };
struct RimeaSpec {
  int test = 1;  // 1, 6, 9, 12 or 15
  RimeaVariant variant = RimeaVariant::kDefault;
  int people = 0;  // 0: the test's own count.
  CrowdPeopleSpec crowd;
};
// Nothing for a test or variant that does not exist (a variant belongs to one test).
std::optional<SceneDesc> RimeaScene(const RimeaSpec& spec);

// Every experiment scene by name, as ExperimentScene reads them.
inline constexpr std::string_view kExperimentGrammar =
    "bottleneck-<door m>, corridor-1way-<density>, corridor-2way-<density>, rimea-1, rimea-6, "
    "rimea-9, rimea-9-two-exits, rimea-12, rimea-15, rimea-15-short, rimea-15-long";

// The scene a name of kExperimentGrammar asks for (door widths in [0.4, 4] m, densities in
// [0.1, 6] /m², plain decimals: "bottleneck-1.4", "corridor-1way-0.5"), the scene named so.
// Nothing for any other name.
std::optional<SceneDesc> ExperimentScene(std::string_view name);

// The names of the experiments `tauwalk experiments` runs, in its order.
std::vector<std::string> StandardExperimentNames();

}  // namespace tauwalk::scene
