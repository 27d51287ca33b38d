#include "tauwalk/sim/simulation.h"

#include <algorithm>
#include <cmath>

#include "tauwalk/sim/crowd.h"

namespace tauwalk::sim {

Result<record::RunRecord> Simulate(const scene::SceneDesc& scene, const world::World& world,
                           const SimConfig& config, const SimProgressFn& progress) {
  Result<Crowd> crowd = Crowd::Create(scene, world, config);
  if (!crowd.ok()) return crowd.errors();
  const std::int64_t ticks_per_report = std::max<std::int64_t>(1, std::llround(1.0 / config.dt_s));
  for (std::int64_t tick = 0;; ++tick) {
    const double t = crowd->time_s();
    crowd->Step();
    const bool all_done = crowd->all_done();
    if (progress && (all_done || tick % ticks_per_report == 0)) {
      progress({t, static_cast<int>(crowd->size()), static_cast<int>(crowd->done_count())});
    }
    if (all_done) break;
  }
  record::RunRecord run = crowd->TakeRecord();
  run.scene_name = scene.name;
  return run;
}

}  // namespace tauwalk::sim
