// `tauwalk bench`: named crowd scenes stepped by tauwalk and by DetourCrowd, side by side; with
// --growth, sweeps of the crowd grid and a plot of how the time per actor-step grows.
#include <fmt/core.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bench/support/crowd_compare.h"
#include "bench/support/growth_plot.h"
#include "bench/support/growth_sweep.h"
#include "commands.h"
#include "diagnostics.h"
#include "exit_codes.h"
#include "scene_input.h"
#include "tauwalk/scene/builtin_scenes.h"

namespace tauwalk::cli {
namespace {

namespace fs = std::filesystem;

using bench::CrowdMeasure;
using bench::CrowdQuality;

constexpr double kFrameNs = 1e9 / 60.0;

std::string Ns(double ns) { return fmt::format("{:.0f}", ns); }

// A scene to bench and the name of its rows.
struct NamedScene {
  std::string name;
  scene::SceneDesc scene;
};

// A crowd grid's name, or a scene file; a name that looks like a grid but is not one, or a file
// that does not load, is reported.
std::optional<scene::SceneDesc> ReadScene(const std::string& name, const std::string& path) {
  if (const std::optional<scene::CrowdGridSpec> grid = scene::ParseCrowdGridName(name)) {
    return scene::CrowdGridScene(*grid);
  }
  if (name.starts_with("grid-")) {
    PrintError(fmt::format("{}: expected {}", name, scene::kCrowdGridGrammar));
    return std::nullopt;
  }
  Result<scene::SceneDesc> loaded = LoadSceneInput(path);
  if (!loaded.ok()) {
    PrintErrors(loaded.errors());
    return std::nullopt;
  }
  return std::move(loaded).value();
}

// The plot's file while it is made: ".<name>.tmp-<pid>" beside it, opened before the sweep runs
// (so that a path that cannot be written is found first), renamed into place when written,
// removed otherwise.
class PendingFile {
 public:
  explicit PendingFile(const std::string& path) : path_(path) {
    const fs::path target(path);
    std::error_code ec;
    if (path.empty() || path.ends_with('/') || fs::is_directory(target, ec)) {
      error_ = "is a folder, not a file name";
      return;
    }
    temp_ = target.parent_path() /
            fmt::format(".{}.tmp-{}", target.filename().string(), static_cast<long>(getpid()));
    file_.open(temp_, std::ios::binary | std::ios::trunc);
    if (!file_) {
      error_ = fmt::format("cannot write {}: {}", temp_.string(), std::strerror(errno));
      temp_.clear();
    }
  }
  PendingFile(const PendingFile&) = delete;
  PendingFile& operator=(const PendingFile&) = delete;
  ~PendingFile() {
    if (temp_.empty()) return;
    file_.close();
    std::error_code ec;
    fs::remove(temp_, ec);
  }

  // Why the file cannot be written; empty when it can.
  const std::string& error() const { return error_; }

  bool Commit(const std::string& bytes) {
    file_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    file_.close();
    if (!file_) {
      error_ = fmt::format("cannot write {}", temp_.string());
      return false;
    }
    std::error_code ec;
    fs::rename(temp_, path_, ec);
    if (ec) {
      error_ = fmt::format("cannot rename {} to {}: {}", temp_.string(), path_, ec.message());
      return false;
    }
    temp_.clear();
    return true;
  }

 private:
  std::string path_;
  fs::path temp_;
  std::ofstream file_;
  std::string error_;
};

// The scenes to bench, as (row name, scene file or grid name): the sweep's, or those named, with
// SteerSuite's large cases, or the default grids.
std::vector<std::pair<std::string, std::string>> SceneNames(
    const BenchOptions& options, const std::optional<bench::Sweep>& sweep) {
  std::vector<std::pair<std::string, std::string>> names;
  if (sweep) {
    for (const bench::SweepPoint& p : sweep->points) names.emplace_back(p.name, p.name);
    return names;
  }
  for (const std::string& name : options.scenes) names.emplace_back(name, name);
  if (!options.steersuite_dir.empty()) {
    for (const char* c : kSteerSuiteLargeCases) {
      names.emplace_back(fs::path(c).stem().string(),
                         (fs::path(options.steersuite_dir) / c).string());
    }
  }
  if (names.empty()) {
    for (const std::string& name : bench::DefaultBenchScenes()) names.emplace_back(name, name);
  }
  return names;
}

// One row of the table: aligned columns, or Markdown.
void PrintRow(const std::vector<std::string>& cells, bool markdown) {
  std::string line = markdown ? "|" : "";
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (markdown) {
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
}

// A row of the table: one system on one scene.
std::vector<std::string> MeasureCells(const std::string& scene, const CrowdMeasure& m) {
  const CrowdQuality& q = m.quality;
  return {scene,
          m.system,
          Ns(m.median_ns()),
          fmt::format("{}-{}", Ns(m.min_ns()), Ns(m.max_ns())),
          fmt::format("{:.0f}", kFrameNs / std::max(m.median_ns(), 1e-9)),
          fmt::format("{:.2f}", m.setup_s),
          fmt::format("{:.1f}", m.bytes_per_actor / 1024.0),
          fmt::format("{}/{}", q.arrived, q.actors),
          fmt::format("{:.3f}", q.overlaps_per_actor),
          fmt::format("{:.3f}", q.obstacle_hits_per_actor)};
}

// Writes the growth sweep's plot, its caption saying how it was measured.
bool CommitGrowthPlot(const BenchOptions& options, const std::string& conditions,
                      const bench::Sweep& sweep, PendingFile& plot) {
  std::vector<std::string> caption = {
      fmt::format("Median time per actor-step of each scene (tauwalk bench: {}).", conditions),
      fmt::format("Crowd grids (scene::CrowdGridScene): starts 1 m apart, 100 m trips (half the "
                  "side on a smaller square); a crowded square holds fewer than asked for, and "
                  "each point is at the count made.")};
  if (!options.no_detour) {
    caption.push_back(
        fmt::format("DetourCrowd on tauwalk's navigation mesh, RecastDemo's "
                    "settings; not run above {} agents (its proximity grid's 16-bit links).",
                    bench::kDetourCrowdMostAgents));
  }
  return plot.Commit(bench::GrowthPlotSvg("tauwalk bench --growth: time per actor-step as the crowd "
                                  "grows",
                                  caption, sweep.panels));
}

}  // namespace

int BenchCommand(const BenchOptions& options) {
  const bool growth = !options.growth.output.empty();
  std::optional<PendingFile> plot;
  std::optional<bench::Sweep> sweep;
  if (growth) {
    plot.emplace(options.growth.output);
    if (!plot->error().empty()) {
      PrintError(fmt::format("{}: {}", options.growth.output, plot->error()));
      return kExitBadInput;
    }
    sweep = bench::MakeSweep(options.growth, !options.no_detour);
  }
  const std::vector<std::pair<std::string, std::string>> names = SceneNames(options, sweep);
  // Every scene is read (and checked) before anything is run.
  std::vector<NamedScene> scenes;
  for (const auto& [name, path] : names) {
    std::optional<scene::SceneDesc> read = ReadScene(name, path);
    if (!read) return kExitBadInput;
    scenes.push_back({name, std::move(*read)});
  }

  bench::BenchSpec spec;
  spec.runs = options.runs;
  spec.threads = options.threads;
  spec.measured_steps = static_cast<int>(options.seconds / spec.dt_s + 0.5);
  const bool md = options.markdown;
  const auto row = [md](const std::vector<std::string>& cells) { PrintRow(cells, md); };
  const std::string conditions = fmt::format(
      "{} s measured after {} s, median of {} run{}, dt 1/60 s, tauwalk on {} thread{}, "
      "DetourCrowd on 1",
      options.seconds, spec.warmup_steps * spec.dt_s, spec.runs, spec.runs == 1 ? "" : "s",
      spec.threads, spec.threads == 1 ? "" : "s");
  fmt::print("tauwalk bench: {}\n", conditions);
  const std::vector<std::string> header = {
      "scene",   "system",        "ns/actor-step", "min-max",        "actors/60Hz",
      "setup s", "heap/actor kB", "arrived",       "overlaps/actor", "box hits/actor"};
  row(header);
  if (md) row(std::vector<std::string>(header.size(), "---"));
  std::fflush(stdout);
  std::vector<std::string> notes;
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const NamedScene& s = scenes[i];
    std::vector<CrowdMeasure> measures = {bench::MeasureTauwalk(s.scene, spec)};
    if (options.no_detour) {
      // tauwalk alone, as asked.
    } else if (s.scene.actors.size() > static_cast<std::size_t>(bench::kDetourCrowdMostAgents)) {
      notes.push_back(
          fmt::format("{}: DetourCrowd not run: its proximity grid links up to 4 items per "
                      "agent with 16 bits, enough for {} agents, not {}",
                      s.name, bench::kDetourCrowdMostAgents, s.scene.actors.size()));
    } else {
      Result<CrowdMeasure> detour = bench::MeasureDetourCrowd(s.scene, spec);
      if (!detour.ok()) {
        PrintErrors(detour.errors());
        return kExitFailure;
      }
      measures.push_back(std::move(detour).value());
    }
    for (const CrowdMeasure& m : measures) {
      row(MeasureCells(s.name, m));
      if (sweep) {
        const bench::SweepPoint& p = sweep->points[i];
        const std::size_t system = m.system == "tauwalk" ? 0 : 1;
        bench::GrowthSeries& series =
            sweep->panels[p.panel].series[system * sweep->families[p.panel] + p.line];
        series.points.push_back({bench::PanelX(p.panel, s.scene), m.median_ns(), s.name});
      }
    }
    if (measures.size() == 2) {
      notes.push_back(
          fmt::format("{}: DetourCrowd takes {:.2f}x tauwalk's time per actor-step", s.name,
                      measures[1].median_ns() / std::max(measures[0].median_ns(), 1e-9)));
    }
    std::fflush(stdout);
  }
  if (!notes.empty()) fmt::print("\n");
  for (const std::string& n : notes) fmt::print("{}{}\n", md ? "- " : "", n);
  if (!sweep) return kExitOk;

  if (!CommitGrowthPlot(options, conditions, *sweep, *plot)) {
    PrintError(fmt::format("{}: {}", options.growth.output, plot->error()));
    return kExitFailure;
  }
  fmt::print("\nwrote {}\n", options.growth.output);
  return kExitOk;
}

}  // namespace tauwalk::cli
