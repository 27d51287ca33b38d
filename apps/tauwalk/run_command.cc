#include <fmt/core.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <system_error>

#include "actor_selection.h"
#include "commands.h"
#include "diagnostics.h"
#include "exit_codes.h"
#include "progress_bar.h"
#include "scene_input.h"
#include "summary.h"
#include "tauwalk/animation/pose_synthesis.h"
#include "tauwalk/animation/skeleton.h"
#include "tauwalk/eval/animation_metrics.h"
#include "tauwalk/eval/metrics.h"
#include "tauwalk/eval/steerbench.h"
#include "tauwalk/io/bvh.h"
#include "tauwalk/io/gltf.h"
#include "tauwalk/io/metrics_json.h"
#include "tauwalk/io/output_dir.h"
#include "tauwalk/io/report_html.h"
#include "tauwalk/io/trace_json.h"
#include "tauwalk/scene/scene_loader.h"
#include "tauwalk/sim/simulation.h"
#include "tauwalk/world/world.h"

namespace tauwalk::cli {
namespace {

namespace fs = std::filesystem;

// The full path of `name` inside `dir`, for telling the user where the files went.
std::string FullPath(const std::string& dir, const std::string& name) {
  std::error_code ec;
  fs::path base = fs::absolute(fs::path(dir), ec);
  if (ec) base = fs::path(dir);
  return (base / name).lexically_normal().string();
}

// A file name for an actor's BVH: its id with anything but letters, digits, '-', '_' and '.'
// replaced, made unique among the actors by a numeric suffix.
std::string BvhFileName(const std::string& id, std::vector<std::string>& taken) {
  std::string stem;
  for (const char c : id) {
    const bool safe = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '-' || c == '_' || c == '.';
    stem += safe ? c : '_';
  }
  if (stem.empty() || stem.front() == '.') stem = "actor" + stem;
  std::string name = stem + ".bvh";
  for (int i = 2; std::find(taken.begin(), taken.end(), name) != taken.end(); ++i) {
    name = stem + "_" + std::to_string(i) + ".bvh";
  }
  taken.push_back(name);
  return name;
}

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

std::string WithNewline(std::string text) {
  if (text.empty() || text.back() != '\n') text += '\n';
  return text;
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
  const std::size_t posed_count =
      static_cast<std::size_t>(std::count(posed->begin(), posed->end(), true));

  const world::World world(scene.value());
  // On stderr, so that stdout keeps only the summary; cleared before the summary is printed.
  ProgressBar progress(options.progress ? ProgressMode::kAlways
                       : options.quiet  ? ProgressMode::kNever
                                        : ProgressMode::kAuto);
  sim::SimProgressFn on_progress;
  if (progress.enabled()) {
    on_progress = [&progress](const sim::SimProgress& p) {
      progress.Update("simulating", p.actors_done, p.actors,
                      fmt::format("actors done · {:.1f} s simulated", p.t_s));
    };
  }
  const Result<record::RunRecord> run =
      sim::Simulate(scene.value(), world, options.config, on_progress);
  if (!run.ok()) {
    // Simulate fails only on a configuration or body it cannot simulate: bad input.
    progress.Clear();
    PrintErrors(run.errors());
    return kExitBadInput;
  }
  const eval::RunMetrics metrics = eval::Evaluate(world, run.value());
  // No shortest paths yet: each actor's length ratio is against the straight line via waypoints.
  eval::SteerBenchConfig steerbench_config;
  steerbench_config.max_height_over_leg = options.config.affordance.max_height_over_leg;
  const eval::SteerBenchScores steerbench = eval::ScoreSteerBench(
      world, run.value(), eval::RoutesFromScene(scene.value()), steerbench_config);

  // Full-body animation of the actors --animate selects (all by default): one BVH each, and all
  // of them in scene.glb; their figures, measured on the posed joints, go into metrics.json. The
  // others keep their locomotion (trace, gait figures, report map) and are not posed at all.
  std::vector<io::OutputFile> bvh_files;
  std::vector<io::GltfActor> animated;
  std::vector<std::optional<eval::AnimationMetrics>> animation_metrics;
  if (posed_count > 0) animation_metrics.resize(run->actors.size());
  std::vector<std::string> taken = {"trace.json", "metrics.json", "scene.json", "report.html",
                                    "scene.glb"};
  std::size_t frames = 0;
  for (std::size_t i = 0; i < run->actors.size(); ++i) {
    if (!posed.value()[i]) continue;
    const record::ActorRecord& actor = run->actors[i];
    progress.Update("animating", static_cast<int>(animated.size()), static_cast<int>(posed_count),
                    fmt::format("actors posed · {} frames", frames));
    io::GltfActor a;
    a.name = actor.name;
    a.skeleton = animation::MakeSkeleton(actor.body);
    a.clip = animation::SynthesizeClip(actor, a.skeleton, world, options.pose);
    animation_metrics[i] = eval::MeasureAnimation(a.skeleton, a.clip, actor, world);
    bvh_files.push_back({BvhFileName(actor.name, taken), io::BvhToText(a.skeleton, a.clip)});
    frames += a.clip.frames.size();
    animated.push_back(std::move(a));
  }
  progress.Update("writing", 0, 1, fmt::format("{} frames", frames));
  const std::string trace_json = io::TraceToJson(world, run.value(), metrics);
  const std::string metrics_json = io::MetricsToJson(metrics, animation_metrics, &steerbench);
  std::vector<io::OutputFile> files = {
      {"trace.json", trace_json},
      {"metrics.json", metrics_json},
      {"scene.json", WithNewline(scene::SceneToJson(scene.value()))},
      // The realism rows are read back from metrics.json, as `tauwalk realism DIR` reads them;
      // the time lines start where the actors saw from (--view-range).
      {"report.html",
       io::ReportToHtml(world, run.value(), metrics, &steerbench,
                        RealismTables(metrics_json, trace_json),
                        io::ReportOptions{.view_range_m = options.config.perception.range_m})},
  };
  for (io::OutputFile& file : bvh_files) files.push_back(std::move(file));
  if (posed_count > 0) {
    const Result<std::vector<std::uint8_t>> glb = io::WriteGlb(world, animated);
    if (!glb.ok()) {
      progress.Clear();
      PrintErrors(glb.errors());
      return kExitFailure;
    }
    files.push_back({"scene.glb", std::string(glb->begin(), glb->end())});
  }
  const Status written = io::WriteOutputDir(options.output_dir, files);
  progress.Clear();
  if (!written.ok()) {
    PrintErrors(written.errors());
    return kExitFailure;
  }

  if (!options.quiet) {
    std::vector<std::string> paths;
    for (const io::OutputFile& file : files)
      paths.push_back(FullPath(options.output_dir, file.name));
    fmt::print("{}{}{}{}{}", FormatRunSummary(scene.value(), world, run.value(), metrics),
               FormatSteerBenchLine(steerbench), FormatRealismSummary(metrics_json, trace_json),
               FormatPosedLine(run.value(), posed.value(), frames, options.pose.fps),
               FormatWrittenFiles(paths));
  }
  return kExitOk;
}

}  // namespace tauwalk::cli
