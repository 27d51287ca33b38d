// Pose synthesis (animation/pose_synthesis.h), per actor-frame, on two real records: the built-in
// street's walker (buildings, lamp posts, a can and a hose stepped over) and a walker among others
// on a crowd grid (scene::CrowdGridScene with low things to step over; the one with the most
// crossings). The records are simulated once, outside the timing; 60 fps throughout.
//
//   BM_SynthesizeClip/<record>          the whole clip, as `tauwalk run` poses an actor
//   BM_SampleInOrder/<record>           PoseSampler::SampleFrame frame after frame: a game posing
//                                       an actor it watches, one frame at a time
//   BM_SampleBetweenFramesInOrder/<r>   PoseSampler::SampleAt half way between frames, frame
//                                       after frame: a game whose frames fall off the grid
//   BM_SampleAtRandomTimes/<record>     PoseSampler::SampleAt at times scattered over the clip:
//                                       no support state cached, the worst case
//   BM_BuildSampler/<record>            PoseSampler's constructor: once per actor that comes into
//                                       view (counter ns_per_actor)
//   BM_SampleCrowdFrame/<actors>        one frame of every actor of the crowd grid, each from its
//                                       own sampler, frame after frame
// <record>: 0 the street walker, 1 the crowd walker. Counter ns_per_actor_frame throughout (as
// items: actor-frames per second).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <vector>

#include "tauwalk/animation/pose_synthesis.h"
#include "tauwalk/animation/skeleton.h"
#include "tauwalk/scene/builtin_scenes.h"
#include "tauwalk/sim/simulation.h"
#include "tauwalk/world/world.h"

namespace tauwalk::animation {
namespace {

// A simulated scene whose records outlive the benchmarks (the samplers reference them).
struct Simulated {
  scene::SceneDesc scene;
  std::unique_ptr<world::World> world;
  record::RunRecord run;
  std::vector<Skeleton> skeletons;  // One per actor.
};

std::unique_ptr<Simulated> SimulateScene(scene::SceneDesc scene) {
  auto s = std::make_unique<Simulated>();
  s->scene = std::move(scene);
  s->world = std::make_unique<world::World>(s->scene);
  Result<record::RunRecord> run = sim::Simulate(s->scene, *s->world);
  if (!run.ok()) std::abort();
  s->run = std::move(run).value();
  for (const record::ActorRecord& a : s->run.actors) s->skeletons.push_back(MakeSkeleton(a.body));
  return s;
}

// 200 walkers crossing a 100 m square among boxes and cans or kerb-height blocks, 50 m each.
const Simulated& Crowd() {
  static const std::unique_ptr<Simulated> crowd = [] {
    scene::CrowdGridSpec spec;
    spec.actors = 200;
    spec.boxes = 100;
    spec.low_obstacles = 100;
    spec.size_m = 100.0;
    spec.trip_m = 50.0;
    return SimulateScene(scene::CrowdGridScene(spec));
  }();
  return *crowd;
}

const Simulated& Street() {
  static const std::unique_ptr<Simulated> street = SimulateScene(scene::StreetScene());
  return *street;
}

struct Record {
  const Simulated* from;
  std::size_t actor;
  const record::ActorRecord& record() const { return from->run.actors[actor]; }
  const Skeleton& skeleton() const { return from->skeletons[actor]; }
  const world::World& world() const { return *from->world; }
};

Record RecordOf(std::int64_t which) {
  if (which == 0) return {&Street(), 0};
  const Simulated& crowd = Crowd();
  const auto most = std::max_element(crowd.run.actors.begin(), crowd.run.actors.end(),
                                     [](const record::ActorRecord& a, const record::ActorRecord& b) {
                                       return a.crossings.size() < b.crossings.size();
                                     });
  return {&crowd, static_cast<std::size_t>(most - crowd.run.actors.begin())};
}

void PerActorFrame(benchmark::State& state, double actor_frames_per_iteration) {
  const double total = static_cast<double>(state.iterations()) * actor_frames_per_iteration;
  state.SetItemsProcessed(static_cast<std::int64_t>(total));
  state.counters["ns_per_actor_frame"] =
      benchmark::Counter(total, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_SynthesizeClip(benchmark::State& state) {
  const Record r = RecordOf(state.range(0));
  std::size_t frames = 0;
  for (auto _ : state) {
    Clip clip = SynthesizeClip(r.record(), r.skeleton(), r.world());
    frames = clip.frames.size();
    benchmark::DoNotOptimize(clip.frames.back().root_position);
  }
  PerActorFrame(state, static_cast<double>(frames));
  state.counters["frames"] = static_cast<double>(frames);
  state.counters["footsteps"] = static_cast<double>(r.record().footsteps.size());
  state.counters["crossings"] = static_cast<double>(r.record().crossings.size());
}
BENCHMARK(BM_SynthesizeClip)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_SampleInOrder(benchmark::State& state) {
  const Record r = RecordOf(state.range(0));
  PoseSampler sampler(r.record(), r.skeleton(), r.world());
  Pose pose;
  int frame = 0;
  for (auto _ : state) {
    sampler.SampleFrame(frame, &pose);
    benchmark::DoNotOptimize(pose.root_position);
    if (++frame == sampler.frame_count()) frame = 0;
  }
  PerActorFrame(state, 1.0);
}
BENCHMARK(BM_SampleInOrder)->Arg(0)->Arg(1);

void BM_SampleBetweenFramesInOrder(benchmark::State& state) {
  const Record r = RecordOf(state.range(0));
  PoseSampler sampler(r.record(), r.skeleton(), r.world());
  Pose pose;
  int frame = 0;
  for (auto _ : state) {
    sampler.SampleAt((frame + 0.5) / sampler.fps(), &pose);
    benchmark::DoNotOptimize(pose.root_position);
    if (++frame == sampler.frame_count() - 1) frame = 0;
  }
  PerActorFrame(state, 1.0);
}
BENCHMARK(BM_SampleBetweenFramesInOrder)->Arg(0)->Arg(1);

void BM_SampleAtRandomTimes(benchmark::State& state) {
  const Record r = RecordOf(state.range(0));
  PoseSampler sampler(r.record(), r.skeleton(), r.world());
  // Times over the whole clip in a scrambled order (a fixed generator: the same on every run).
  std::vector<double> times(4096);
  std::uint64_t x = 88172645463325252ull;
  for (double& t : times) {
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    t = static_cast<double>(x % 1000000) / 1e6 * sampler.duration_s();
  }
  Pose pose;
  std::size_t i = 0;
  for (auto _ : state) {
    sampler.SampleAt(times[i], &pose);
    benchmark::DoNotOptimize(pose.root_position);
    i = (i + 1) % times.size();
  }
  PerActorFrame(state, 1.0);
}
BENCHMARK(BM_SampleAtRandomTimes)->Arg(0)->Arg(1);

void BM_BuildSampler(benchmark::State& state) {
  const Record r = RecordOf(state.range(0));
  for (auto _ : state) {
    PoseSampler sampler(r.record(), r.skeleton(), r.world());
    benchmark::DoNotOptimize(sampler);
  }
  state.counters["ns_per_actor"] =
      benchmark::Counter(static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_BuildSampler)->Arg(0)->Arg(1);

void BM_SampleCrowdFrame(benchmark::State& state) {
  const Simulated& crowd = Crowd();
  const std::size_t actors =
      std::min(static_cast<std::size_t>(state.range(0)), crowd.run.actors.size());
  std::vector<PoseSampler> samplers;
  std::vector<Pose> poses(actors);
  samplers.reserve(actors);
  for (std::size_t a = 0; a < actors; ++a) {
    samplers.emplace_back(crowd.run.actors[a], crowd.skeletons[a], *crowd.world);
  }
  int longest = 0;
  for (const PoseSampler& s : samplers) longest = std::max(longest, s.frame_count());
  // 60 fps frames through the crowd's walk; an actor that has arrived stands on its last frame.
  int frame = 0;
  for (auto _ : state) {
    for (std::size_t a = 0; a < actors; ++a) {
      samplers[a].SampleFrame(std::min(frame, samplers[a].frame_count() - 1), &poses[a]);
    }
    benchmark::DoNotOptimize(poses.back().root_position);
    if (++frame == longest) frame = 0;
  }
  PerActorFrame(state, static_cast<double>(actors));
  state.counters["actors"] = static_cast<double>(actors);
}
BENCHMARK(BM_SampleCrowdFrame)->Arg(200)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace tauwalk::animation
BENCHMARK_MAIN();
