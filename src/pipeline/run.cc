#include "tauwalk/pipeline/run.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <system_error>
#include <utility>

#include "tauwalk/animation/skeleton.h"
#include "tauwalk/io/bvh.h"
#include "tauwalk/io/gltf.h"
#include "tauwalk/io/metrics_json.h"
#include "tauwalk/io/output_dir.h"
#include "tauwalk/report/report_html.h"
#include "tauwalk/eval/trajectories.h"
#include "tauwalk/io/trace_json.h"
#include "tauwalk/io/trajectories_csv.h"
#include "tauwalk/scene/scene_loader.h"
#include "tauwalk/sim/simulation.h"

namespace tauwalk::pipeline {
namespace {

namespace fs = std::filesystem;

// The largest frame rate a clip may have (animation::PoseConfig::fps). [1/s]
constexpr double kMaxFps = 1000.0;

// The full path of `name` inside `dir`, for telling the user where the files went.
std::string FullPath(const std::string& dir, const std::string& name) {
  std::error_code ec;
  fs::path base = fs::absolute(fs::path(dir), ec);
  if (ec) base = fs::path(dir);
  return (base / name).lexically_normal().string();
}

std::string WithNewline(std::string text) {
  if (text.empty() || text.back() != '\n') text += '\n';
  return text;
}

void Report(const RunProgressFn& progress, RunStage stage, int done, int total,
            std::size_t frames) {
  if (progress) progress(RunProgress{stage, done, total, 0.0, frames});
}

}  // namespace

std::string BvhFileName(const std::string& actor_id, std::vector<std::string>& taken) {
  std::string stem;
  for (const char c : actor_id) {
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

Status ValidateRunOptions(const scene::SceneDesc& scene, const RunOptions& options) {
  Status config = sim::ValidateConfig(options.config);
  std::vector<Error> errors = config.errors();
  const double fps = options.pose.fps;
  if (!std::isfinite(fps) || !(fps > 0.0) || fps > kMaxFps) {
    errors.push_back(Error{ErrorCode::kInvalidValue, "", "pose.fps",
                           "expected a frame rate in (0, 1000] per second"});
  }
  if (!options.posed.empty() && options.posed.size() != scene.actors.size()) {
    errors.push_back(Error{ErrorCode::kInvalidValue, "", "posed",
                           "expected one flag per actor of the scene (" +
                               std::to_string(scene.actors.size()) + "), got " +
                               std::to_string(options.posed.size())});
  }
  if (options.output_dir.empty()) {
    errors.push_back(Error{ErrorCode::kInvalidValue, "", "output_dir", "expected a folder"});
  }
  return errors;
}

Result<RunResult> Run(const scene::SceneDesc& scene, const world::World& world,
                      const RunOptions& options, const RunProgressFn& progress) {
  if (Status valid = ValidateRunOptions(scene, options); !valid.ok()) return valid.errors();

  sim::SimProgressFn on_simulated;
  if (progress) {
    on_simulated = [&progress](const sim::SimProgress& p) {
      progress(RunProgress{RunStage::kSimulating, p.actors_done, p.actors, p.t_s, 0});
    };
  }
  Result<record::RunRecord> simulated = sim::Simulate(scene, world, options.config, on_simulated);
  if (!simulated.ok()) return simulated.errors();

  RunResult result;
  result.record = std::move(simulated).value();
  const record::RunRecord& run = result.record;
  result.posed = options.posed.empty() ? std::vector<bool>(run.actors.size(), true) : options.posed;
  result.metrics = eval::Evaluate(world, run);
  // No shortest paths yet: each actor's length ratio is against the straight line via waypoints.
  eval::SteerBenchConfig steerbench_config;
  steerbench_config.max_height_over_leg = options.config.affordance.max_height_over_leg;
  result.steerbench =
      eval::ScoreSteerBench(world, run, eval::RoutesFromScene(scene), steerbench_config);
  if (!scene.measurements.empty()) result.crowd = eval::MeasureCrowd(run, scene.measurements);

  // Full-body animation of the posed actors: one BVH each, and all of them in scene.glb; their
  // figures, measured on the posed joints, go into metrics.json. The others keep their locomotion
  // (trace, gait figures, report map) and are not posed at all.
  const int posed_count =
      static_cast<int>(std::count(result.posed.begin(), result.posed.end(), true));
  std::vector<io::OutputFile> bvh_files;
  std::vector<io::GltfActor> animated;
  if (posed_count > 0) result.animation.resize(run.actors.size());
  std::vector<std::string> taken = {"trace.json", "metrics.json", "scene.json", "report.html",
                                    "scene.glb", "trajectories.csv"};
  for (std::size_t i = 0; i < run.actors.size(); ++i) {
    if (!result.posed[i]) continue;
    const record::ActorRecord& actor = run.actors[i];
    Report(progress, RunStage::kAnimating, static_cast<int>(animated.size()), posed_count,
           result.frames);
    io::GltfActor a;
    a.name = actor.name;
    a.skeleton = animation::MakeSkeleton(actor.body);
    a.clip = animation::SynthesizeClip(actor, a.skeleton, world, options.pose);
    result.animation[i] = eval::MeasureAnimation(a.skeleton, a.clip, actor, world);
    bvh_files.push_back({BvhFileName(actor.name, taken), io::BvhToText(a.skeleton, a.clip)});
    result.frames += a.clip.frames.size();
    animated.push_back(std::move(a));
  }

  Report(progress, RunStage::kWriting, 0, 1, result.frames);
  std::vector<std::optional<double>> heights;
  for (const record::ActorRecord& actor : run.actors) heights.push_back(actor.body.height);
  result.realism = eval::JudgeRealism(result.metrics, result.animation, heights);
  std::vector<io::OutputFile> files = {
      {"trace.json", io::TraceToJson(world, run, result.metrics)},
      {"metrics.json", io::MetricsToJson(result.metrics, result.animation, &result.steerbench,
                                         result.crowd ? &*result.crowd : nullptr)},
      {"scene.json", WithNewline(scene::SceneToJson(scene))},
      {"trajectories.csv", io::TrajectoriesToCsv(run, eval::kTrajectoryRateHz)},
      // The time lines start where the actors saw from (--view-range).
      {"report.html",
       report::ReportToHtml(world, run, result.metrics, &result.steerbench, result.realism,
                        report::ReportOptions{.view_range_m = options.config.perception.range_m})},
  };
  for (io::OutputFile& file : bvh_files) files.push_back(std::move(file));
  if (posed_count > 0) {
    const Result<std::vector<std::uint8_t>> glb = io::WriteGlb(world, animated);
    if (!glb.ok()) return glb.errors();
    files.push_back({"scene.glb", std::string(glb->begin(), glb->end())});
  }
  if (Status written = io::WriteOutputDir(options.output_dir, files); !written.ok()) {
    return written.errors();
  }
  for (const io::OutputFile& file : files) {
    result.files.push_back(
        {file.name, FullPath(options.output_dir, file.name), file.contents.size()});
  }
  return result;
}

Result<RunResult> Run(const scene::SceneDesc& scene, const RunOptions& options,
                      const RunProgressFn& progress) {
  const world::World world(scene);
  return Run(scene, world, options, progress);
}

}  // namespace tauwalk::pipeline
