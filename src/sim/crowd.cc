#include "tauwalk/sim/crowd.h"

#include <algorithm>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

#include "sim/crowd_grid.h"
#include "sim/step_pool.h"
#include "sim/walker.h"

namespace tauwalk::sim {

// The clearance of the route through gaps too narrow for SimConfig::route_clearance_m. [m]
constexpr double kTightRouteClearanceM = 0.05;
// A route this much longer than the straight way is taken the long way round, and one this much
// shorter through the gaps people squeeze through is taken instead. [m]
constexpr double kLongWayRoundM = 5.0;

struct Crowd::Impl {
  Impl(const SimConfig& run_config, int threads)
      : config(run_config), pool(threads), workspaces(static_cast<std::size_t>(pool.threads())) {}

  // Actor i's entries in the arrays below.
  WalkerParts Parts(std::size_t i) {
    return {&setups[i],    &motions[i], &routes[i], &verdicts[i],
            &steerings[i], &gaits[i],   &records[i]};
  }
  Walker WalkerAt(std::size_t i) { return Walker(Parts(i), *world, config); }

  const SimConfig config;  // The walkers refer to this copy.
  const world::World* world = nullptr;
  std::optional<navigation::NavMesh> navmesh;
  // For the actors the first mesh cannot take to their goals: one kept clear by the widest body
  // and a hand's breadth only, through the doors and gaps people squeeze through.
  std::optional<navigation::NavMesh> tight_navmesh;
  // One array per stage, one entry per actor in scene order: what every update reads (motions,
  // the crowd's views) apart from what it seldom does (setups, records).
  std::vector<WalkerMotion> motions;
  std::vector<WalkerSetup> setups;
  std::vector<navigation::RouteFollower> routes;
  std::vector<affordance::ObstacleVerdicts> verdicts;
  std::vector<steering::SteeringState> steerings;
  std::vector<gait::CrossingTracker> gaits;
  std::vector<record::ActorRecord> records;
  // Every actor as the others see it at the step's start, and hashed by place.
  std::vector<steering::Neighbour> crowd;
  CrowdGrid grid;
  StepPool pool;
  std::vector<Workspace> workspaces;  // One per thread of the pool.
  // Fixed steps counted in integers, so that time does not drift with accumulated rounding.
  std::int64_t tick = 0;
  double t = 0.0;
  double last_step_t = 0.0;  // Where the last step began: the run's end once all are done.
  std::size_t done = 0;
};

Crowd::Crowd(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Crowd::Crowd(Crowd&&) noexcept = default;
Crowd& Crowd::operator=(Crowd&&) noexcept = default;
Crowd::~Crowd() = default;

Result<Crowd> Crowd::Create(const scene::SceneDesc& scene, const world::World& world,
                            const SimConfig& config) {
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

  const int threads = config.threads > 0
                          ? config.threads
                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  auto impl = std::make_unique<Impl>(config, threads);
  // Where the actors go: every start, waypoint and goal.
  std::vector<Vec2> points;
  double widest = 0.0;
  for (std::size_t i = 0; i < scene.actors.size(); ++i) {
    const scene::ActorDesc& a = scene.actors[i];
    points.push_back(a.start);
    points.insert(points.end(), a.waypoints.begin(), a.waypoints.end());
    points.push_back(a.goal);
    widest = std::max(widest, bodies[i].half_width());
  }
  // One navigation mesh for the run, kept clear by the widest body plus a margin; built only when
  // there is something planned to route around.
  if (std::any_of(world.obstacles().begin(), world.obstacles().end(),
                  [](const world::Obstacle& o) { return o.planned; })) {
    navigation::NavMeshConfig mesh_config = config.navigation;
    mesh_config.agent_radius = widest + config.route_clearance_m;
    Result<navigation::NavMesh> built = navigation::NavMesh::Build(world, points, mesh_config);
    if (!built.ok()) return built.errors();
    impl->navmesh.emplace(std::move(built).value());
  }
  const std::size_t n = scene.actors.size();
  impl->world = &world;
  impl->motions.resize(n);
  impl->setups.resize(n);
  impl->routes.resize(n);
  impl->verdicts.resize(n);
  impl->steerings.resize(n);
  impl->gaits.resize(n);
  impl->records.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    InitWalker(impl->Parts(i), ActorId(static_cast<std::uint32_t>(i)), scene.actors[i], bodies[i],
               world, impl->navmesh ? &*impl->navmesh : nullptr, impl->config);
  }
  // A door narrower than the route's clearance on both sides closes the first mesh; people still
  // go through it, closer to its frame. So they do when the first mesh leaves only the long way
  // round (one of a room's exits closed, the way to it running out of another and back outside).
  const auto unreachable = [&](std::size_t i) { return impl->routes[i].unreachable(); };
  const auto route_length = [&](std::size_t i) {
    return impl->routes[i].LeftToGo(scene.actors[i].start);
  };
  std::vector<double> long_way(n, 0.0);  // The route's length, for a route the long way round.
  bool any_unreachable = false;
  for (std::size_t i = 0; i < n; ++i) {
    any_unreachable = any_unreachable || unreachable(i);
    const double length = route_length(i);
    if (!unreachable(i) && length > StraightPathLength(scene.actors[i]) + kLongWayRoundM) {
      long_way[i] = length;
    }
  }
  const bool any_long_way =
      std::any_of(long_way.begin(), long_way.end(), [](double l) { return l > 0.0; });
  if (impl->navmesh && (any_unreachable || any_long_way)) {
    navigation::NavMeshConfig mesh_config = config.navigation;
    mesh_config.agent_radius = widest + kTightRouteClearanceM;
    // Fine enough that the mesh's erosion stays near the radius asked for.
    mesh_config.cell_size = std::min(mesh_config.cell_size, mesh_config.agent_radius / 3.0);
    Result<navigation::NavMesh> built = navigation::NavMesh::Build(world, points, mesh_config);
    if (!built.ok()) return built.errors();
    impl->tight_navmesh.emplace(std::move(built).value());
    for (std::size_t i = 0; i < n; ++i) {
      if (!unreachable(i) && long_way[i] == 0.0) continue;
      InitWalker(impl->Parts(i), ActorId(static_cast<std::uint32_t>(i)), scene.actors[i], bodies[i],
                 world, &*impl->tight_navmesh, impl->config);
      if (long_way[i] > 0.0 && (unreachable(i) || route_length(i) > long_way[i] - kLongWayRoundM)) {
        // The tight mesh knows no way much shorter: the long way round it is, with its clearance.
        InitWalker(impl->Parts(i), ActorId(static_cast<std::uint32_t>(i)), scene.actors[i],
                   bodies[i], world, &*impl->navmesh, impl->config);
        continue;
      }
      if (unreachable(i)) {
        // Not even so: the goal is walled in. The route to the closest point keeps its clearance.
        InitWalker(impl->Parts(i), ActorId(static_cast<std::uint32_t>(i)), scene.actors[i],
                   bodies[i], world, &*impl->navmesh, impl->config);
        continue;
      }
      // Such a route passes the frames closer than the first mesh's clearance: the walk may too,
      // as close as the tight mesh lets the widest body (its corners are that far from a frame,
      // and the chord from one to the next round the frame cuts inside that: at the frame, the
      // corner after would never come into view).
      impl->setups[i].along_route.side_clearance_m = -kTightRouteClearanceM;
    }
  }
  impl->crowd.resize(n);
  // The ground the actors walk: those points and the obstacles between.
  if (!points.empty()) {
    Vec2 lo = points[0];
    Vec2 hi = lo;
    const auto add = [&](const Vec2& p) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    };
    for (const Vec2& p : points) add(p);
    for (const world::Obstacle& o : world.obstacles()) add(o.center);
    impl->grid.Cover(lo, hi);
  }
  return Crowd(std::move(impl));
}

void Crowd::Step() {
  Impl& s = *impl_;
  // Two phases: every actor's view at t is taken first, then each actor advances reading only
  // those views, the world and its own state, so that the result depends neither on the order in
  // which the actors are updated nor on how they are shared among threads.
  auto view = [&s](std::size_t begin, std::size_t end, int) {
    for (std::size_t i = begin; i < end; ++i) s.crowd[i] = s.WalkerAt(i).View(s.t);
  };
  s.pool.Run(s.motions.size(), view);
  s.grid.Build(s.crowd, s.config.social.neighbour_range_m);
  auto advance = [&s](std::size_t begin, std::size_t end, int thread) {
    Workspace& work = s.workspaces[static_cast<std::size_t>(thread)];
    for (std::size_t i = begin; i < end; ++i) {
      const OthersView others{s.crowd, &s.grid, i};
      s.WalkerAt(i).Tick(s.t, s.config.dt_s, others, work);
    }
  };
  s.pool.Run(s.motions.size(), advance);
  s.done = static_cast<std::size_t>(
      std::count_if(s.motions.begin(), s.motions.end(),
                    [](const WalkerMotion& m) { return m.phase == Phase::kDone; }));
  s.last_step_t = s.t;
  ++s.tick;
  s.t = static_cast<double>(s.tick) * s.config.dt_s;
}

double Crowd::time_s() const { return impl_->t; }
std::size_t Crowd::size() const { return impl_->motions.size(); }
std::size_t Crowd::done_count() const { return impl_->done; }

ActorState Crowd::state(ActorId actor) const {
  const Walker walker = impl_->WalkerAt(actor.index());
  const steering::Neighbour view = walker.View(impl_->t);
  return {view.position, view.velocity, walker.done()};
}

const record::ActorRecord& Crowd::record(ActorId actor) const {
  return impl_->records[actor.index()];
}

record::RunRecord Crowd::TakeRecord() {
  record::RunRecord run;
  run.dt_s = impl_->config.dt_s;
  run.actors.reserve(size());
  for (std::size_t i = 0; i < size(); ++i) {
    impl_->WalkerAt(i).Stop(impl_->last_step_t);
    run.actors.push_back(std::move(impl_->records[i]));
  }
  return run;
}

}  // namespace tauwalk::sim
