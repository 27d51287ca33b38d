// The fixed-step simulation of every actor in a scene, producing the locomotion record.
#pragma once

#include <functional>

#include "tauwalk/core/result.h"
#include "tauwalk/scene/scene_desc.h"
#include "tauwalk/record/locomotion_record.h"
#include "tauwalk/sim/sim_config.h"
#include "tauwalk/world/world.h"

namespace tauwalk::sim {

// How far a run has got, for a progress display.
struct SimProgress {
  double t_s = 0.0;     // Simulated time reached. [s]
  int actors = 0;       // In the scene.
  int actors_done = 0;  // Arrived, blocked or out of time.
};
// Called on the simulating thread about once per simulated second, and once at the end; must not
// throw. Cheap when empty.
using SimProgressFn = std::function<void(const SimProgress&)>;

// Runs every actor of `scene` (already validated, and `world` built from it) until each has reached
// its goal, is blocked, or the time limit passes. Deterministic: the same inputs give the same
// record. Fails only on a configuration or body that cannot be simulated (named in the error).
Result<record::RunRecord> Simulate(const scene::SceneDesc& scene, const world::World& world,
                           const SimConfig& config = {}, const SimProgressFn& progress = {});

}  // namespace tauwalk::sim
