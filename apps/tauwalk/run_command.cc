#include <fmt/core.h>

#include <algorithm>
#include <string>
#include <vector>

#include "actor_selection.h"
#include "commands.h"
#include "diagnostics.h"
#include "exit_codes.h"
#include "progress_bar.h"
#include "scene_input.h"
#include "summary.h"
#include "tauwalk/eval/steerbench.h"
#include "tauwalk/pipeline/run.h"
#include "tauwalk/world/world.h"

namespace tauwalk::cli {
namespace {

// One line: the SteerBench-comparable mean over the actors (eval/steerbench.h).
std::string FormatSteerBenchLine(const eval::SteerBenchScores& scores) {
  const eval::SteerBenchMean& m = scores.mean;
  return fmt::format(
      "steerbench, mean of {} {}: composite02 {:.1f} ({:.2f} collisions, {:.2f} s, effort "
      "{:.1f} J/kg, length ratio {:.3f}); obstacles that can be stepped over are not counted\n",
      m.actors, m.actors == 1 ? "actor" : "actors", m.composite02, m.collisions, m.time_s,
      m.effort_j_per_kg, m.length_ratio);
}

// "posed: 12 of 20 actors (0,3,10-19), 2400 frames at 60 fps" — which actors have a BVH, a place in
// scene.glb and posed figures.
std::string FormatPosedLine(const record::RunRecord& run, const std::vector<bool>& posed,
                            std::size_t frames, double fps) {
  const std::size_t n = run.actors.size();
  const std::size_t count = static_cast<std::size_t>(std::count(posed.begin(), posed.end(), true));
  if (count == 0) return "posed: none: no BVH, no scene.glb, no posed figures\n";
  std::string which;
  if (count <= 3) {
    for (std::size_t i = 0; i < n; ++i) {
      if (posed[i]) which += (which.empty() ? "" : ", ") + run.actors[i].name;
    }
  } else {
    which = FormatActorSelection(posed);
  }
  return fmt::format("posed: {} of {} actor{} ({}), {} frames at {:g} fps\n", count, n,
                     n == 1 ? "" : "s", which, frames, fps);
}

}  // namespace

int RunCommand(const RunOptions& options) {
  // Everything that can be wrong with the input is checked before anything is written, so a bad
  // scene or option leaves an earlier output folder as it was.
  const Result<scene::SceneDesc> scene = LoadSceneInput(options.scene_path);
  if (!scene.ok()) {
    PrintErrors(scene.errors());
    return kExitBadInput;
  }
  if (Status config = sim::ValidateConfig(options.config); !config.ok()) {
    PrintErrors(config.errors());
    return kExitBadInput;
  }
  const Result<std::vector<bool>> posed = ParseActorSelection(options.animate, scene.value());
  if (!posed.ok()) {
    PrintErrors(posed.errors());
    return kExitBadInput;
  }

  const world::World world(scene.value());
  pipeline::RunOptions run_options;
  run_options.config = options.config;
  run_options.pose = options.pose;
  run_options.posed = posed.value();
  run_options.output_dir = options.output_dir;
  // On stderr, so that stdout keeps only the summary; cleared before the summary is printed.
  ProgressBar progress(options.progress ? ProgressMode::kAlways
                       : options.quiet  ? ProgressMode::kNever
                                        : ProgressMode::kAuto);
  pipeline::RunProgressFn on_progress;
  if (progress.enabled()) {
    on_progress = [&progress](const pipeline::RunProgress& p) {
      switch (p.stage) {
        case pipeline::RunStage::kSimulating:
          progress.Update("simulating", p.done, p.total,
                          fmt::format("actors done · {:.1f} s simulated", p.simulated_s));
          break;
        case pipeline::RunStage::kAnimating:
          progress.Update("animating", p.done, p.total,
                          fmt::format("actors posed · {} frames", p.frames));
          break;
        case pipeline::RunStage::kWriting:
          progress.Update("writing", p.done, p.total, fmt::format("{} frames", p.frames));
          break;
      }
    };
  }
  const Result<pipeline::RunResult> run =
      pipeline::Run(scene.value(), world, run_options, on_progress);
  progress.Clear();
  if (!run.ok()) {
    PrintErrors(run.errors());
    // The file system's failures (writing the folder) are not the input's fault; the rest (a
    // configuration or body the simulation cannot take) is.
    return run.errors().front().code == ErrorCode::kIo ? kExitFailure : kExitBadInput;
  }

  if (!options.quiet) {
    std::vector<std::string> paths;
    for (const pipeline::OutputFileInfo& file : run->files) paths.push_back(file.path);
    fmt::print("{}{}{}{}{}",
               FormatRunSummary(scene.value(), world, run->record, run->metrics),
               FormatSteerBenchLine(run->steerbench), FormatRealismSummary(run->realism),
               FormatPosedLine(run->record, run->posed, run->frames, options.pose.fps),
               FormatWrittenFiles(paths));
  }
  return kExitOk;
}

}  // namespace tauwalk::cli
