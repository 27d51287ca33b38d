// Navigation mesh build and route planning on SteerSuite's Dragon Age map brc100d (1948 boxes
// over 512 m x 492 m, one agent crossing it west to east).
//
//   BM_Build/<cell mm>/<threads>        NavMesh::Build of the whole map
//   BM_Route/<cell mm>                   the agent's route, start to goal (about 418 m)
//   BM_RouteToGoalInWall/<cell mm>       a goal inside a wall: the search floods what it can reach
//   BM_BuildAndRoute/<cell mm>/<threads> both, as an application starting up would pay them
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <utility>
#include <vector>

#include "tauwalk/navigation/navmesh.h"
#include "tauwalk/scene/steersuite_loader.h"
#include "tauwalk/world/world.h"

namespace tauwalk::navigation {
namespace {

struct Map {
  world::World world;
  std::vector<Vec2> points;  // start, goal
};

const Map& Brc100d() {
  static const Map map = [] {
    Result<scene::SceneDesc> loaded =
        scene::LoadSteerSuiteFile(TAUWALK_STEERSUITE_DIR "/dragon_age/brc100d-1Agent.xml");
    if (!loaded.ok() || loaded->actors.empty()) std::abort();
    std::vector<Vec2> points = {loaded->actors[0].start, loaded->actors[0].goal};
    return Map{world::World(loaded.value()), points};
  }();
  return map;
}

NavMeshConfig ConfigFor(const benchmark::State& state) {
  NavMeshConfig c;
  c.cell_size = double(state.range(0)) / 1000.0;
  c.build_threads = int(state.range(1));
  return c;
}

NavMesh BuildOrAbort(const Map& map, const NavMeshConfig& config) {
  Result<NavMesh> mesh = NavMesh::Build(map.world, map.points, config);
  if (!mesh.ok()) std::abort();
  return std::move(mesh).value();
}

void ReportMesh(benchmark::State& state, const NavMeshStats& stats) {
  state.counters["polygons"] = stats.polygons;
  state.counters["tiles"] = stats.tiles_built;
}

void ReportRoute(benchmark::State& state, const Route& route) {
  state.counters["corners"] = double(route.corners.size());
  state.counters["length_m"] = route.length_m;
  state.counters["reaches"] = route.reaches_goal ? 1.0 : 0.0;
}

void BM_Build(benchmark::State& state) {
  const Map& map = Brc100d();
  const NavMeshConfig config = ConfigFor(state);
  NavMeshStats stats;
  for (auto _ : state) {
    NavMesh mesh = BuildOrAbort(map, config);
    benchmark::DoNotOptimize(mesh);
    stats = mesh.stats();
  }
  ReportMesh(state, stats);
}
BENCHMARK(BM_Build)
    ->ArgsProduct({{150, 100}, {1, 2}})
    ->ArgNames({"cell_mm", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void RouteBenchmark(benchmark::State& state, const Vec2& from, const Vec2& to) {
  NavMeshConfig config;
  config.cell_size = double(state.range(0)) / 1000.0;
  const NavMesh mesh = BuildOrAbort(Brc100d(), config);
  Route last;
  for (auto _ : state) {
    Result<Route> route = mesh.FindRoute(from, to);
    if (!route.ok()) std::abort();
    last = std::move(route).value();
    benchmark::DoNotOptimize(last);
  }
  ReportRoute(state, last);
}

void BM_Route(benchmark::State& state) {
  const Map& map = Brc100d();
  RouteBenchmark(state, map.points[0], map.points[1]);
}
BENCHMARK(BM_Route)->Arg(150)->Arg(100)->ArgName("cell_mm")->Unit(benchmark::kMicrosecond);

void BM_RouteToGoalInWall(benchmark::State& state) {
  // Inside a box of the solid band south of the map's open middle (boxes span z = n + 0.01 to
  // n + 0.99).
  RouteBenchmark(state, Brc100d().points[0], {0.5, 200.5});
}
BENCHMARK(BM_RouteToGoalInWall)
    ->Arg(150)
    ->Arg(100)
    ->ArgName("cell_mm")
    ->Unit(benchmark::kMicrosecond);

void BM_BuildAndRoute(benchmark::State& state) {
  const Map& map = Brc100d();
  const NavMeshConfig config = ConfigFor(state);
  for (auto _ : state) {
    const NavMesh mesh = BuildOrAbort(map, config);
    Result<Route> route = mesh.FindRoute(map.points[0], map.points[1]);
    if (!route.ok()) std::abort();
    benchmark::DoNotOptimize(route);
  }
}
BENCHMARK(BM_BuildAndRoute)
    ->ArgsProduct({{150, 100}, {1, 2}})
    ->ArgNames({"cell_mm", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace tauwalk::navigation

BENCHMARK_MAIN();
