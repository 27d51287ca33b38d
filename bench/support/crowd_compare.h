// `tauwalk bench`'s measurements: the same scene stepped by tauwalk's locomotion layer and by
// DetourCrowd (Recast/Detour's crowd, configured as RecastDemo configures it), timed step by step
// and judged by the same quality meter.
#pragma once

#include <string>
#include <vector>

#include "tauwalk/core/result.h"
#include "tauwalk/scene/scene_desc.h"

namespace tauwalk::bench {

struct BenchSpec {
  double dt_s = 1.0 / 60.0;
  int warmup_steps = 120;    // Stepped before the timing: setting off.
  int measured_steps = 600;  // Timed, and judged.
  int runs = 3;              // Each from a fresh crowd; the median is reported.
  int threads = 1;           // tauwalk's (DetourCrowd has one).
};

// What the actors did over the measured steps, sampled every 0.1 s.
struct CrowdQuality {
  int actors = 0;
  int arrived = 0;  // Within 0.5 m of the goal at the end.
  // Pairs of bodies that came to overlap (each its own simulator's radius), counted when they
  // start to, per actor.
  double overlaps_per_actor = 0.0;
  // Bodies that came into a box taller than the knee, counted when they start to, per actor.
  double obstacle_hits_per_actor = 0.0;
};

struct CrowdMeasure {
  std::string system;                     // "tauwalk" or "DetourCrowd"
  std::vector<double> ns_per_actor_step;  // One per run, of the measured steps only.
  double setup_s = 0.0;                   // Creating the crowd (mesh, routes) in the first run.
  double bytes_per_actor = 0.0;           // Heap in use by the crowd, after the measured steps.
  CrowdQuality quality;                   // Of the first run.
  double median_ns() const;
  double min_ns() const;
  double max_ns() const;
};

// DetourCrowd finds neighbours in a dtProximityGrid whose ids and links are 16 bits (unsigned
// short, 0xffff for none), holding an item per cell an agent's box touches: up to 4 per agent
// (dtCrowd::init sizes the pool so). Past 0xffff / 4 agents the links can wrap and the lists loop:
// at 50,000 agents one step did not end in 8 minutes.
inline constexpr int kDetourCrowdMostAgents = 0xffff / 4;

CrowdMeasure MeasureTauwalk(const scene::SceneDesc& scene, const BenchSpec& spec);
// Fails when DetourCrowd cannot be set up on the scene (more than kDetourCrowdMostAgents actors,
// the mesh, an agent off it).
Result<CrowdMeasure> MeasureDetourCrowd(const scene::SceneDesc& scene, const BenchSpec& spec);

}  // namespace tauwalk::bench
