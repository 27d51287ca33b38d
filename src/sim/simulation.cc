#include "tauwalk/sim/simulation.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "sim/walker.h"

namespace tauwalk::sim {

Result<RunRecord> Simulate(const scene::SceneDesc& scene, const world::World& world,
                           const SimConfig& config, const SimProgressFn& progress) {
  if (Status s = ValidateConfig(config); !s.ok()) return s.errors();
  std::vector<body::Body> bodies;
  std::vector<Error> errors;
  for (std::size_t i = 0; i < scene.actors.size(); ++i) {
    const scene::ActorDesc& a = scene.actors[i];
    Result<body::Body> body = body::MakeBody(a.height, a.speed, a.body);
    if (!body.ok()) {
      for (Error e : body.errors()) {
        e.path = "/actors/" + std::to_string(i) + e.path;
        errors.push_back(std::move(e));
      }
      continue;
    }
    bodies.push_back(std::move(body).value());
  }
  if (!errors.empty()) return errors;

  // One navigation mesh for the run, kept clear by the widest body plus a margin; built only when
  // there is something planned to route around.
  std::optional<navigation::NavMesh> navmesh;
  if (std::any_of(world.obstacles().begin(), world.obstacles().end(),
                  [](const world::Obstacle& o) { return o.planned; })) {
    std::vector<Vec2> points;
    double widest = 0.0;
    for (std::size_t i = 0; i < scene.actors.size(); ++i) {
      const scene::ActorDesc& a = scene.actors[i];
      points.push_back(a.start);
      points.insert(points.end(), a.waypoints.begin(), a.waypoints.end());
      points.push_back(a.goal);
      widest = std::max(widest, bodies[i].half_width());
    }
    navigation::NavMeshConfig mesh_config = config.navigation;
    mesh_config.agent_radius = widest + config.route_clearance_m;
    Result<navigation::NavMesh> built = navigation::NavMesh::Build(world, points, mesh_config);
    if (!built.ok()) return built.errors();
    navmesh.emplace(std::move(built).value());
  }

  std::vector<Walker> walkers;
  walkers.reserve(scene.actors.size());
  for (std::size_t i = 0; i < scene.actors.size(); ++i) {
    walkers.emplace_back(ActorId(static_cast<std::uint32_t>(i)), scene.actors[i], bodies[i], world,
                         navmesh ? &*navmesh : nullptr, config);
  }
  // Fixed steps counted in integers, so that time does not drift with accumulated rounding.
  // Two phases per step: every actor's view at t is taken first, then each actor advances reading
  // only those views, the world and its own state, so the result cannot depend on the order in
  // which they are updated.
  const double dt = config.dt_s;
  std::int64_t tick = 0;
  double t = 0.0;
  std::vector<steering::Neighbour> crowd(walkers.size());
  const std::int64_t ticks_per_report = std::max<std::int64_t>(1, std::llround(1.0 / dt));
  for (;;) {
    for (std::size_t i = 0; i < walkers.size(); ++i) crowd[i] = walkers[i].View(t);
    int done = 0;
    for (std::size_t i = 0; i < walkers.size(); ++i) {
      walkers[i].Tick(t, dt, crowd, i);
      done += walkers[i].done() ? 1 : 0;
    }
    const bool all_done = done == static_cast<int>(walkers.size());
    if (progress && (all_done || tick % ticks_per_report == 0)) {
      progress({t, static_cast<int>(walkers.size()), done});
    }
    if (all_done) break;
    ++tick;
    t = static_cast<double>(tick) * dt;
  }
  RunRecord run;
  run.scene_name = scene.name;
  run.dt_s = dt;
  run.actors.reserve(walkers.size());
  for (Walker& w : walkers) run.actors.push_back(w.TakeRecord(t));
  return run;
}

}  // namespace tauwalk::sim
