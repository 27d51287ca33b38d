// The locomotion layer on the crowd benchmark's grid (scene::CrowdGridScene): actors walking
// between random points among random 1 m boxes, dt = 1/60 s, no pose synthesis. The crowd is
// built (navmesh, routes) outside the timing; each iteration is one more step of the same crowd,
// so the steps measured are those of a crowd under way: 2 s to 12 s after the start.
//
//   BM_CrowdStep/<actors>/<boxes>/<threads>   Crowd::Step; counter ns_per_actor_step
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <optional>

#include "tauwalk/scene/builtin_scenes.h"
#include "tauwalk/sim/crowd.h"
#include "tauwalk/world/world.h"

namespace tauwalk::sim {
namespace {

void BM_CrowdStep(benchmark::State& state) {
  scene::CrowdGridSpec spec;
  spec.actors = static_cast<int>(state.range(0));
  spec.boxes = static_cast<int>(state.range(1));
  const scene::SceneDesc scene = scene::CrowdGridScene(spec);
  const world::World world(scene);
  SimConfig config;
  config.threads = static_cast<int>(state.range(2));
  config.max_time_s = 1e5;
  Result<Crowd> crowd = Crowd::Create(scene, world, config);
  if (!crowd.ok()) std::abort();
  // Past setting off: every actor under way.
  for (int i = 0; i < 120; ++i) crowd->Step();
  for (auto _ : state) crowd->Step();
  state.counters["ns_per_actor_step"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * static_cast<double>(crowd->size()),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["actors"] = static_cast<double>(crowd->size());
}
BENCHMARK(BM_CrowdStep)
    ->Args({1000, 0, 1})
    ->Args({1000, 100, 1})
    ->Args({10000, 0, 1})
    ->Args({10000, 1000, 1})
    ->Args({10000, 1000, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()  // Wall time: with two threads the caller's CPU time is half the work.
    // Ten simulated seconds, 2 s to 12 s: everyone is walking (a trip takes some 70 s).
    ->Iterations(600);

}  // namespace
}  // namespace tauwalk::sim
BENCHMARK_MAIN();
