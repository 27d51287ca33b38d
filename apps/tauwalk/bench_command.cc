// `tauwalk bench`: named crowd scenes stepped by tauwalk and by DetourCrowd, side by side.
#include <fmt/core.h>

#include <optional>
#include <string>
#include <vector>

#include "commands.h"
#include "crowd_compare.h"
#include "diagnostics.h"
#include "exit_codes.h"
#include "scene_input.h"
#include "tauwalk/scene/builtin_scenes.h"

namespace tauwalk::cli {
namespace {

constexpr double kFrameNs = 1e9 / 60.0;

std::string Ns(double ns) { return fmt::format("{:.0f}", ns); }

// The grids of docs/benchmarks.md.
std::vector<std::string> DefaultBenchScenes() {
  return {"grid-1000-0", "grid-1000-100", "grid-10000-0", "grid-10000-100", "grid-10000-1000",
          "grid-10000-1000-500"};
}

}  // namespace

int BenchCommand(const BenchOptions& options) {
  const std::vector<std::string> names =
      options.scenes.empty() ? DefaultBenchScenes() : options.scenes;
  // Every scene is read (and checked) before anything is run.
  std::vector<scene::SceneDesc> scenes;
  for (const std::string& name : names) {
    if (const std::optional<scene::CrowdGridSpec> grid = scene::ParseCrowdGridName(name)) {
      scenes.push_back(scene::CrowdGridScene(*grid));
      continue;
    }
    if (name.rfind("grid-", 0) == 0) {
      PrintError(fmt::format("{}: expected grid-<actors>-<boxes>[-<low obstacles>][-s<seed>]", name));
      return kExitBadInput;
    }
    Result<scene::SceneDesc> loaded = LoadSceneInput(name);
    if (!loaded.ok()) {
      PrintErrors(loaded.errors());
      return kExitBadInput;
    }
    scenes.push_back(std::move(loaded).value());
  }

  BenchSpec spec;
  spec.runs = options.runs;
  spec.threads = options.threads;
  spec.measured_steps = static_cast<int>(options.seconds / spec.dt_s + 0.5);
  const bool md = options.markdown;
  const auto row = [&](const std::vector<std::string>& cells) {
    std::string line = md ? "|" : "";
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (md) {
        line += fmt::format(" {} |", cells[i]);
      } else if (i == 0) {
        line += fmt::format("{:<22}", cells[i]);
      } else if (i == 1) {
        line += fmt::format(" {:<12}", cells[i]);
      } else {
        line += fmt::format(" {:>15}", cells[i]);
      }
    }
    fmt::print("{}\n", line);
  };
  fmt::print("tauwalk bench: {} s measured after {} s, median of {} run{}, dt 1/60 s, tauwalk on {} "
             "thread{}, DetourCrowd on 1\n",
             options.seconds, spec.warmup_steps * spec.dt_s, spec.runs, spec.runs == 1 ? "" : "s",
             spec.threads, spec.threads == 1 ? "" : "s");
  const std::vector<std::string> header = {"scene",          "system",     "ns/actor-step",
                                           "min-max",        "actors/60Hz", "setup s",
                                           "heap/actor kB",  "arrived",    "overlaps/actor",
                                           "box hits/actor"};
  row(header);
  if (md) row(std::vector<std::string>(header.size(), "---"));
  std::fflush(stdout);
  std::vector<std::string> ratios;
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    std::vector<CrowdMeasure> measures = {MeasureTauwalk(scenes[i], spec)};
    if (!options.no_detour) {
      Result<CrowdMeasure> detour = MeasureDetourCrowd(scenes[i], spec);
      if (!detour.ok()) {
        PrintErrors(detour.errors());
        return kExitFailure;
      }
      measures.push_back(std::move(detour).value());
    }
    for (const CrowdMeasure& m : measures) {
      const CrowdQuality& q = m.quality;
      row({names[i], m.system, Ns(m.median_ns()),
           fmt::format("{}-{}", Ns(m.min_ns()), Ns(m.max_ns())),
           fmt::format("{:.0f}", kFrameNs / std::max(m.median_ns(), 1e-9)),
           fmt::format("{:.2f}", m.setup_s), fmt::format("{:.1f}", m.bytes_per_actor / 1024.0),
           fmt::format("{}/{}", q.arrived, q.actors), fmt::format("{:.3f}", q.overlaps_per_actor),
           fmt::format("{:.3f}", q.obstacle_hits_per_actor)});
    }
    if (measures.size() == 2) {
      ratios.push_back(fmt::format("{}: DetourCrowd takes {:.2f}x tauwalk's time per actor-step",
                                   names[i], measures[1].median_ns() /
                                                 std::max(measures[0].median_ns(), 1e-9)));
    }
    std::fflush(stdout);
  }
  if (!ratios.empty()) fmt::print("\n");
  for (const std::string& r : ratios) fmt::print("{}{}\n", md ? "- " : "", r);
  return kExitOk;
}

}  // namespace tauwalk::cli
