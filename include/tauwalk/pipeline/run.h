// The whole of `tauwalk run` as one call: a scene is simulated, evaluated, posed, exported and
// written as an output folder (DESIGN.md, "Outputs of tauwalk run"), and the typed results come
// back. Never prints, never exits: progress goes to a callback, failures come back as errors.
//
//   const Result<scene::SceneDesc> scene = scene::LoadScene("scenes/kerbside.json");
//   pipeline::RunOptions options;
//   options.output_dir = "out";
//   const Result<pipeline::RunResult> run = pipeline::Run(scene.value(), options);
//   // out/ holds trace.json, metrics.json, scene.json, report.html, <actor>.bvh, scene.glb.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tauwalk/animation/pose_synthesis.h"
#include "tauwalk/core/result.h"
#include "tauwalk/eval/animation_metrics.h"
#include "tauwalk/eval/crowd_measures.h"
#include "tauwalk/eval/metrics.h"
#include "tauwalk/eval/realism.h"
#include "tauwalk/eval/steerbench.h"
#include "tauwalk/record/locomotion_record.h"
#include "tauwalk/scene/scene_desc.h"
#include "tauwalk/sim/sim_config.h"
#include "tauwalk/world/world.h"

namespace tauwalk::pipeline {

// The parts of a run, in the order they happen.
enum class RunStage {
  kSimulating,  // The locomotion of every actor (sim::Simulate).
  kAnimating,   // Full-body poses of the posed actors, one after the other.
  kWriting,     // The files, made and written as one folder.
};

struct RunProgress {
  RunStage stage = RunStage::kSimulating;
  // Of the stage: actors done (simulating: arrived, blocked or out of time; animating: posed) of
  // `total` (simulating: every actor; animating: the posed ones; writing: 0 of 1). [>= 0]
  int done = 0;
  int total = 0;
  double simulated_s = 0.0;  // Simulated time reached (simulating). [s]
  std::size_t frames = 0;    // Frames posed so far, over every posed actor (animating, writing).
};
// Called on the calling thread (the simulation's about once per simulated second, each stage at
// its start); must not throw. An empty function costs nothing.
using RunProgressFn = std::function<void(const RunProgress&)>;

struct RunOptions {
  sim::SimConfig config;       // The simulation (checked by sim::ValidateConfig).
  animation::PoseConfig pose;  // Full-body animation: frame rate [1/s] and gait shape.
  // The actors posed, one flag per actor of the scene in scene order: only they get a BVH, a place
  // in scene.glb and posed figures in metrics.json. Empty: every actor. None posed: no BVH and no
  // scene.glb (large crowds, benchmarks). [size 0 or the scene's actor count]
  std::vector<bool> posed;
  // The output folder, written as a whole (io::WriteOutputDir: created with its parents, an earlier
  // output replaced only once the new one is complete). [not empty]
  std::string output_dir = "out";
};

// A file of the output folder.
struct OutputFileInfo {
  std::string name;        // Inside the folder: "trace.json", "walker.bvh".
  std::string path;        // Absolute and normalised: where it was written.
  std::size_t bytes = 0;   // Its size. [bytes]
};

struct RunResult {
  record::RunRecord record;  // Footsteps, root path, decisions of every actor.
  eval::RunMetrics metrics;  // Measured on the record and the world.
  // Per actor (record order) its figures measured on the posed joints; nothing when not posed.
  // Empty when no actor was posed.
  std::vector<std::optional<eval::AnimationMetrics>> animation;
  eval::SteerBenchScores steerbench;        // Against the straight line via the waypoints.
  std::vector<eval::RealismTable> realism;  // Per actor (record order), the human ranges.
  std::vector<bool> posed;                  // Per actor (record order): posed and exported.
  std::size_t frames = 0;                   // Frames posed, summed over the posed actors.
  std::vector<OutputFileInfo> files;        // In the order written: trace, metrics, scene,
                                            // trajectories, report, the BVHs, scene.glb.
  // Flows, densities and speeds where the scene names measurement lines or areas (also in
  // metrics.json's "crowd"); nothing when it names none.
  std::optional<eval::CrowdMeasures> crowd;
};

// The file name an actor's BVH gets: its id with anything but letters, digits, '-', '_' and '.'
// replaced by '_' ("actor" put in front of an empty or hidden name), made unique against `taken`
// by a numeric suffix ("walker_2.bvh"), then added to `taken`.
std::string BvhFileName(const std::string& actor_id, std::vector<std::string>& taken);

// Checks what Run would refuse before it starts: the configuration (sim::ValidateConfig), the pose
// frame rate, the size of `posed` against the scene's actors, an empty output folder. Errors are
// kInvalidValue; their `path` names the option ("posed", "output_dir", as ValidateConfig's do).
Status ValidateRunOptions(const scene::SceneDesc& scene, const RunOptions& options);

// Runs `scene` (validated, as scene::LoadScene returns it) in `world` (built from it) and writes
// the output folder. Same input, same files, byte for byte. Checks the options first
// (ValidateRunOptions): nothing is written when they are wrong. Errors: the options' and the
// simulation's (a configuration or body it cannot simulate), then those of making scene.glb, then
// the output folder's (ErrorCode::kIo, with the folder as `file`); a failed run leaves an earlier
// output folder as it was.
Result<RunResult> Run(const scene::SceneDesc& scene, const world::World& world,
                      const RunOptions& options, const RunProgressFn& progress = {});

// The same, with the world built from `scene`.
Result<RunResult> Run(const scene::SceneDesc& scene, const RunOptions& options,
                      const RunProgressFn& progress = {});

}  // namespace tauwalk::pipeline
