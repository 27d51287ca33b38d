#include <fmt/core.h>

#include <filesystem>
#include <system_error>

#include "commands.h"
#include "diagnostics.h"
#include "exit_codes.h"
#include "scene_input.h"
#include "summary.h"
#include "tauwalk/eval/metrics.h"
#include "tauwalk/io/metrics_json.h"
#include "tauwalk/io/output_dir.h"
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

  const world::World world(scene.value());
  const Result<sim::RunRecord> run = sim::Simulate(scene.value(), world, options.config);
  if (!run.ok()) {
    // Simulate fails only on a configuration or body it cannot simulate: bad input.
    PrintErrors(run.errors());
    return kExitBadInput;
  }
  const eval::RunMetrics metrics = eval::Evaluate(world, run.value());

  const std::vector<io::OutputFile> files = {
      {"trace.json", io::TraceToJson(world, run.value(), metrics)},
      {"metrics.json", io::MetricsToJson(metrics)},
      {"scene.json", WithNewline(scene::SceneToJson(scene.value()))},
  };
  if (Status written = io::WriteOutputDir(options.output_dir, files); !written.ok()) {
    PrintErrors(written.errors());
    return kExitFailure;
  }

  if (!options.quiet) {
    std::vector<std::string> paths;
    for (const io::OutputFile& file : files)
      paths.push_back(FullPath(options.output_dir, file.name));
    fmt::print("{}{}", FormatRunSummary(scene.value(), world, run.value(), metrics),
               FormatWrittenFiles(paths));
  }
  return kExitOk;
}

}  // namespace tauwalk::cli
