// The fixed-step simulation of every actor in a scene, producing the locomotion record.
#pragma once

#include "tauwalk/core/result.h"
#include "tauwalk/scene/scene_desc.h"
#include "tauwalk/sim/locomotion_record.h"
#include "tauwalk/sim/sim_config.h"
#include "tauwalk/world/world.h"

namespace tauwalk::sim {

// Runs every actor of `scene` (already validated, and `world` built from it) until each has reached
// its goal, is blocked, or the time limit passes. Deterministic: the same inputs give the same
// record. Fails only on a configuration or body that cannot be simulated (named in the error).
Result<RunRecord> Simulate(const scene::SceneDesc& scene, const world::World& world,
                           const SimConfig& config = {});

}  // namespace tauwalk::sim
