#include "bench/support/crowd_compare.h"
#include "tauwalk/core/statistics.h"

#include <DetourCrowd.h>
#include <DetourAlloc.h>
#include <DetourNavMesh.h>
#include <DetourNavMeshQuery.h>
#include <fmt/core.h>
#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include "tauwalk/body/body.h"
#include "tauwalk/navigation/navmesh.h"
#include "tauwalk/sim/crowd.h"
#include "tauwalk/world/world.h"

namespace tauwalk::bench {
namespace {

using Clock = std::chrono::steady_clock;

constexpr int kSampleEverySteps = 6;    // 10 Hz at 60 Hz.
constexpr int kBenchHistorySteps = 16;  // SimConfig::history_steps of tauwalk's crowd.
constexpr double kArrivedWithinM = 0.5;
// DetourCrowd as the figures were measured: RecastDemo's crowd tool, agents of 0.3 m at
// 1.4 m/s.
constexpr float kDetourRadius = 0.3f;
constexpr float kDetourHeight = 2.0f;
constexpr float kDetourMaxAcceleration = 8.0f;
constexpr float kDetourSpeed = 1.4f;

std::size_t HeapInUse() { return mallinfo2().uordblks; }

// Counts, from positions sampled over time, the onsets of two bodies overlapping and of a body
// entering a box taller than its knee (body::Body::knee_height of the scene's actor: lower boxes
// are stepped over, not bumped into).
class QualityMeter {
 public:
  QualityMeter(const world::World& world, std::vector<double> radii,
               std::vector<double> knee_heights)
      : world_(world),
        radii_(std::move(radii)),
        knees_(std::move(knee_heights)),
        in_box_(radii_.size(), false) {
    for (const double r : radii_) largest_ = std::max(largest_, r);
  }

  void Sample(const std::vector<Vec2>& positions) {
    // Bodies, hashed on cells as wide as the widest pair of them.
    const double cell = std::max(2.0 * largest_, 1e-3);
    cells_.clear();
    for (std::size_t i = 0; i < positions.size(); ++i)
      cells_[Key(positions[i], cell, 0, 0)].push_back(i);
    now_.clear();
    for (std::size_t i = 0; i < positions.size(); ++i) {
      for (int dz = -1; dz <= 1; ++dz) {
        for (int dx = -1; dx <= 1; ++dx) {
          const auto it = cells_.find(Key(positions[i], cell, dx, dz));
          if (it == cells_.end()) continue;
          for (const std::size_t j : it->second) {
            if (j <= i) continue;
            const double reach = radii_[i] + radii_[j];
            if ((positions[i] - positions[j]).squaredNorm() < reach * reach) {
              const std::uint64_t pair = (std::uint64_t(i) << 32) | std::uint64_t(j);
              now_.insert(pair);
              if (!before_.contains(pair)) ++overlaps_;
            }
          }
        }
      }
    }
    std::swap(now_, before_);
    for (std::size_t i = 0; i < positions.size(); ++i) {
      world_.QueryDisc(positions[i], radii_[i], ids_);
      bool inside = false;
      for (const ObstacleId id : ids_) {
        const world::Obstacle& o = world_.obstacle(id);
        inside =
            inside || (o.height > knees_[i] && world::DistanceTo(o, positions[i]) < radii_[i]);
      }
      if (inside && !in_box_[i]) ++hits_;
      in_box_[i] = inside;
    }
  }

  long overlaps() const { return overlaps_; }
  long hits() const { return hits_; }

 private:
  static std::int64_t Key(const Vec2& p, double cell, int dx, int dz) {
    const auto x = static_cast<std::int64_t>(std::floor(p.x() / cell)) + dx;
    const auto z = static_cast<std::int64_t>(std::floor(p.y() / cell)) + dz;
    return (x << 32) ^ (z & 0xffffffff);
  }

  const world::World& world_;
  std::vector<double> radii_;
  std::vector<double> knees_;  // [m]
  double largest_ = 0.0;
  std::vector<bool> in_box_;
  std::unordered_map<std::int64_t, std::vector<std::size_t>> cells_;
  std::unordered_set<std::uint64_t> before_, now_;
  std::vector<ObstacleId> ids_;
  long overlaps_ = 0;
  long hits_ = 0;
};

CrowdQuality Judge(const QualityMeter& meter, const std::vector<Vec2>& positions,
                   const scene::SceneDesc& scene) {
  CrowdQuality q;
  q.actors = static_cast<int>(scene.actors.size());
  for (std::size_t i = 0; i < positions.size(); ++i) {
    if ((positions[i] - scene.actors[i].goal).norm() <= kArrivedWithinM) ++q.arrived;
  }
  const double n = std::max(1, q.actors);
  q.overlaps_per_actor = static_cast<double>(meter.overlaps()) / n;
  q.obstacle_hits_per_actor = static_cast<double>(meter.hits()) / n;
  return q;
}

// The bodies of the scene's actors (body::MakeBody), as tauwalk's crowd makes them. The scene
// was validated: every body can be made.
std::vector<body::Body> Bodies(const scene::SceneDesc& scene) {
  std::vector<body::Body> bodies;
  bodies.reserve(scene.actors.size());
  for (const scene::ActorDesc& a : scene.actors) {
    bodies.push_back(body::MakeBody(a.height, a.speed, a.body).value());
  }
  return bodies;
}

// Each actor's knee height, which the meter judges both systems' bodies by. [m]
std::vector<double> KneeHeights(const scene::SceneDesc& scene) {
  std::vector<double> knees;
  for (const body::Body& b : Bodies(scene)) knees.push_back(b.knee_height);
  return knees;
}

// DetourCrowd's own mesh, loaded from the tiles of the one tauwalk routes on (as Detour loads a
// saved mesh): each tile's bytes copied into Detour's allocation, which the mesh then owns.
using DetourMeshPtr = std::unique_ptr<dtNavMesh, decltype(&dtFreeNavMesh)>;
Result<DetourMeshPtr> LoadDetourMesh(const navigation::DetourTiles& tiles) {
  DetourMeshPtr mesh(dtAllocNavMesh(), &dtFreeNavMesh);
  dtNavMeshParams params{};
  params.orig[0] = static_cast<float>(tiles.tiling.origin.x());
  params.orig[1] = static_cast<float>(tiles.tiling.origin.y());
  params.orig[2] = static_cast<float>(tiles.tiling.origin.z());
  params.tileWidth = static_cast<float>(tiles.tiling.tile_width_m);
  params.tileHeight = static_cast<float>(tiles.tiling.tile_height_m);
  params.maxTiles = tiles.tiling.max_tiles;
  params.maxPolys = tiles.tiling.max_polys_per_tile;
  if (!mesh || dtStatusFailed(mesh->init(&params))) {
    return Error{ErrorCode::kUnsupported, "", "", "dtNavMesh::init failed (out of memory?)"};
  }
  for (std::size_t k = 0; k < tiles.tiles.size(); ++k) {
    const std::span<const std::byte> bytes = tiles.tiles[k];
    const int size = static_cast<int>(bytes.size());
    auto* data = static_cast<unsigned char*>(dtAlloc(size, DT_ALLOC_PERM));
    if (data == nullptr) {
      return Error{ErrorCode::kUnsupported, "", "", "out of memory for the DetourCrowd mesh"};
    }
    std::memcpy(data, bytes.data(), bytes.size());
    if (dtStatusFailed(mesh->addTile(data, size, DT_TILE_FREE_DATA, 0, nullptr))) {
      dtFree(data);
      return Error{ErrorCode::kUnsupported, "", "",
                   "dtNavMesh::addTile failed on tile " + std::to_string(k)};
    }
  }
  return mesh;
}

// One run of a crowd just set up (heap in use `heap_before` when it was begun, plus
// `extra_bytes` held for it elsewhere): `step` advances it, `positions` reads it. Always timed;
// the first run is also judged (sampling outside the timed steps); the heap is taken on the last,
// where no meter counts in it.
template <typename StepFn, typename PositionsFn>
void MeasureRun(int run, const BenchSpec& spec, const world::World& world,
                const scene::SceneDesc& scene, const std::vector<double>& radii,
                std::size_t heap_before, std::size_t extra_bytes, StepFn&& step,
                PositionsFn&& positions, CrowdMeasure& m) {
  const double actors = static_cast<double>(std::max<std::size_t>(scene.actors.size(), 1));
  std::optional<QualityMeter> meter;
  if (run == 0) meter.emplace(world, radii, KneeHeights(scene));
  for (int i = 0; i < spec.warmup_steps; ++i) step();
  double ns = 0.0;
  for (int i = 0; i < spec.measured_steps; ++i) {
    const Clock::time_point begin = Clock::now();
    step();
    ns += std::chrono::duration<double, std::nano>(Clock::now() - begin).count();
    if (meter && i % kSampleEverySteps == 0) meter->Sample(positions());
  }
  m.ns_per_actor_step.push_back(ns / (static_cast<double>(spec.measured_steps) * actors));
  if (meter) m.quality = Judge(*meter, positions(), scene);
  meter.reset();  // Not counted in the heap below (with one run, the judged run is the last).
  if (run == spec.runs - 1) {
    m.bytes_per_actor = static_cast<double>(HeapInUse() - heap_before + extra_bytes) / actors;
  }
}

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

}  // namespace

double CrowdMeasure::median_ns() const { return Median(ns_per_actor_step); }
double CrowdMeasure::min_ns() const {
  return ns_per_actor_step.empty()
             ? 0.0
             : *std::min_element(ns_per_actor_step.begin(), ns_per_actor_step.end());
}
double CrowdMeasure::max_ns() const {
  return ns_per_actor_step.empty()
             ? 0.0
             : *std::max_element(ns_per_actor_step.begin(), ns_per_actor_step.end());
}

CrowdMeasure MeasureTauwalk(const scene::SceneDesc& scene, const BenchSpec& spec) {
  const world::World world(scene);
  sim::SimConfig config;
  config.dt_s = spec.dt_s;
  config.threads = spec.threads;
  config.max_time_s = 1e5;  // The bench decides how long.
  // As a game embeds the crowd: reading it as it goes, keeping no more of the past than the last
  // steps (the walk is the same; the heap per actor is what such an owner pays).
  config.history_steps = kBenchHistorySteps;
  CrowdMeasure m;
  m.system = "tauwalk";
  std::vector<double> radii;
  for (const body::Body& b : Bodies(scene)) radii.push_back(0.5 * b.shoulder_width);
  std::vector<Vec2> positions(scene.actors.size());
  for (int run = 0; run < spec.runs; ++run) {
    const std::size_t heap_before = HeapInUse();
    const Clock::time_point begin = Clock::now();
    Result<sim::Crowd> crowd = sim::Crowd::Create(scene, world, config);
    if (!crowd.ok()) return m;  // The scene was validated: not reached.
    if (run == 0) m.setup_s = Seconds(begin);
    const auto read = [&]() -> const std::vector<Vec2>& {
      for (std::uint32_t i = 0; i < positions.size(); ++i) {
        positions[i] = crowd->state(ActorId(i)).position;
      }
      return positions;
    };
    MeasureRun(
        run, spec, world, scene, radii, heap_before, 0, [&] { crowd->Step(); }, read, m);
  }
  return m;
}

Result<CrowdMeasure> MeasureDetourCrowd(const scene::SceneDesc& scene, const BenchSpec& spec) {
  if (scene.actors.size() > static_cast<std::size_t>(kDetourCrowdMostAgents)) {
    return Error{ErrorCode::kInvalidValue, "", "/actors",
                 fmt::format("DetourCrowd's proximity grid links up to 4 items per agent with "
                             "16 bits: at most {} agents, not {}",
                             kDetourCrowdMostAgents, scene.actors.size())};
  }
  const world::World world(scene);
  std::vector<Vec2> points;
  for (const scene::ActorDesc& a : scene.actors) {
    points.push_back(a.start);
    points.push_back(a.goal);
  }
  // The mesh tauwalk routes on (navigation::NavMesh, the same build), kept clear by the agents'
  // radius, loaded into DetourCrowd's own dtNavMesh; tauwalk's is let go once copied.
  navigation::NavMeshConfig mesh_config;
  mesh_config.agent_radius = kDetourRadius;
  const std::size_t heap_before_mesh = HeapInUse();
  const Clock::time_point mesh_begin = Clock::now();
  Result<DetourMeshPtr> detour_mesh = [&]() -> Result<DetourMeshPtr> {
    Result<navigation::NavMesh> mesh = navigation::NavMesh::Build(world, points, mesh_config);
    if (!mesh.ok()) return mesh.errors();
    return LoadDetourMesh(mesh->detour_tiles());
  }();
  if (!detour_mesh.ok()) return detour_mesh.errors();
  // Counted with the crowd's own, as tauwalk's crowd builds its mesh inside.
  const double mesh_s = Seconds(mesh_begin);
  const std::size_t mesh_bytes = HeapInUse() - heap_before_mesh;

  CrowdMeasure m;
  m.system = "DetourCrowd";
  const int n = static_cast<int>(scene.actors.size());
  std::vector<Vec2> positions(static_cast<std::size_t>(n));
  const std::vector<double> radii(static_cast<std::size_t>(n), kDetourRadius);
  for (int run = 0; run < spec.runs; ++run) {
    const std::size_t heap_before = HeapInUse();
    const Clock::time_point begin = Clock::now();
    std::unique_ptr<dtCrowd, decltype(&dtFreeCrowd)> crowd(dtAllocCrowd(), &dtFreeCrowd);
    if (!crowd || !crowd->init(std::max(n, 1), kDetourRadius, detour_mesh->get())) {
      return Error{ErrorCode::kInvalidValue, "", "", "DetourCrowd could not be set up"};
    }
    // RecastDemo's four obstacle avoidance qualities (CrowdTool), the agents using the last.
    dtObstacleAvoidanceParams params = *crowd->getObstacleAvoidanceParams(0);
    const int levels[4][3] = {{5, 2, 1}, {5, 2, 2}, {7, 2, 3}, {7, 3, 3}};
    for (int k = 0; k < 4; ++k) {
      params.velBias = 0.5f;
      params.adaptiveDivs = static_cast<unsigned char>(levels[k][0]);
      params.adaptiveRings = static_cast<unsigned char>(levels[k][1]);
      params.adaptiveDepth = static_cast<unsigned char>(levels[k][2]);
      crowd->setObstacleAvoidanceParams(k, &params);
    }
    dtCrowdAgentParams ap{};
    ap.radius = kDetourRadius;
    ap.height = kDetourHeight;
    ap.maxAcceleration = kDetourMaxAcceleration;
    ap.maxSpeed = kDetourSpeed;
    ap.collisionQueryRange = ap.radius * 12.0f;
    ap.pathOptimizationRange = ap.radius * 30.0f;
    ap.updateFlags = DT_CROWD_ANTICIPATE_TURNS | DT_CROWD_OPTIMIZE_VIS | DT_CROWD_OPTIMIZE_TOPO |
                     DT_CROWD_OBSTACLE_AVOIDANCE;
    ap.obstacleAvoidanceType = 3;
    ap.separationWeight = 2.0f;
    const dtNavMeshQuery* query = crowd->getNavMeshQuery();
    const dtQueryFilter* filter = crowd->getFilter(0);
    for (const scene::ActorDesc& a : scene.actors) {
      const float start[3] = {static_cast<float>(a.start.x()), 0.0f,
                              static_cast<float>(a.start.y())};
      const float goal[3] = {static_cast<float>(a.goal.x()), 0.0f, static_cast<float>(a.goal.y())};
      const int idx = crowd->addAgent(start, &ap);
      dtPolyRef ref = 0;
      float on_mesh[3];
      if (idx < 0 ||
          dtStatusFailed(
              query->findNearestPoly(goal, crowd->getQueryHalfExtents(), filter, &ref, on_mesh)) ||
          ref == 0 || !crowd->requestMoveTarget(idx, ref, on_mesh)) {
        return Error{ErrorCode::kInvalidValue, "",
                     "/actors/" + std::to_string(&a - scene.actors.data()),
                     "DetourCrowd could not place the agent or its target on the mesh"};
      }
    }
    if (run == 0) m.setup_s = mesh_s + Seconds(begin);
    const auto read = [&]() -> const std::vector<Vec2>& {
      for (int i = 0; i < n; ++i) {
        const float* p = crowd->getAgent(i)->npos;
        positions[static_cast<std::size_t>(i)] = Vec2(p[0], p[2]);
      }
      return positions;
    };
    const float dt = static_cast<float>(spec.dt_s);
    MeasureRun(
        run, spec, world, scene, radii, heap_before, mesh_bytes,
        [&] { crowd->update(dt, nullptr); }, read, m);
  }
  return m;
}

}  // namespace tauwalk::bench
