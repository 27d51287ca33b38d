// The command line of `tauwalk`: subcommands, options and their ranges. Each command lives in its
// own file (commands.h); this file only parses and dispatches, and maps parse errors to exit
// code 2.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <exception>
#include <string>
#include <vector>

#include "commands.h"
#include "diagnostics.h"
#include "exit_codes.h"
#include "tauwalk/scene/builtin_scenes.h"
#include "tauwalk/scene/experiment_scenes.h"

namespace tauwalk::cli {
namespace {

constexpr const char* kDescription =
    "tauwalk: virtual humans walking through clutter. Small obstacles are stepped over or walked "
    "around as they are met, decided from time-to-contact and body-scaled heights.";
constexpr const char* kFooter =
    "Exit codes: 0 done; 1 the run or writing its output failed; 2 bad input or usage.";

// CLI::Range lets NaN through (every comparison with it is false); this check rejects it. Its empty
// description keeps the help text to the Range.
const CLI::Validator kFinite(
    [](std::string& input) -> std::string {
      double value = 0.0;
      if (!CLI::detail::lexical_cast(input, value) || !std::isfinite(value)) {
        return "Value " + input + " is not a finite number";
      }
      return {};
    },
    "");

void AddRunOptions(CLI::App& run, RunOptions& options) {
  sim::SimConfig& config = options.config;
  run.add_option("scene", options.scene_path,
                 "Scene file (tauwalk.scene/1 JSON); without one, the built-in street");
  run.add_option(
         "-o,--output", options.output_dir,
         "Output folder; created with its parents, replaced as a whole once the run is done")
      ->capture_default_str();
  run.add_option("--dt", config.dt_s, "Fixed simulation step [s]")
      ->check(CLI::Range(0.0001, 0.1))
      ->check(kFinite)
      ->capture_default_str();
  run.add_option("--fov-deg", config.perception.field_of_view_deg, "Horizontal field of view [deg]")
      ->check(CLI::Range(1.0, 360.0))
      ->check(kFinite)
      ->capture_default_str();
  run.add_option("--view-range", config.perception.range_m, "Farthest distance perceived [m]")
      ->check(CLI::Range(0.1, 1000.0))
      ->check(kFinite)
      ->capture_default_str();
  run.add_option("--max-time", config.max_time_s,
                 "Give up after this long [s]; 0: 30 s plus three times the straight-line time")
      ->check(CLI::Range(0.0, 86400.0))
      ->check(kFinite)
      ->capture_default_str();
  run.add_option("--fps", options.pose.fps, "Frames per second of the BVH and glTF animation")
      ->check(CLI::Range(1.0, 240.0))
      ->check(kFinite)
      ->capture_default_str();
  run.add_option("--threads", options.config.threads,
                 "Threads stepping the actors; 0: one per core (the output is the same for any)")
      ->check(CLI::Range(0, 256))
      ->capture_default_str();
  run.add_flag("-q,--quiet", options.quiet,
               "Print nothing on stdout and show no progress bar (errors still go to stderr)");
  run.add_flag("--progress", options.progress,
               "Show the progress bar on stderr even when it is not a terminal");
  CLI::Option* animate =
      run.add_option("--animate", options.animate,
                     "Actors to pose and export (BVH, scene.glb, posed figures): all, none, or "
                     "indices from 0, ranges and actor ids, e.g. 0,3,10-19")
          ->capture_default_str();
  run.add_flag_callback(
         "--no-animation", [&options] { options.animate = "none"; },
         "Write no BVH, no scene.glb and no posed figures: the locomotion only (crowds); the same "
         "as --animate none")
      ->excludes(animate);
}

// The options `tauwalk bench` was given explicitly, whose defaults depend on the others.
struct BenchFlags {
  CLI::Option* runs = nullptr;
  CLI::Option* seconds = nullptr;
  CLI::Option* growth = nullptr;
};

BenchFlags AddBenchOptions(CLI::App& bench, BenchOptions& options) {
  bench.add_option("scenes", options.scenes,
                    std::string(scene::kCrowdGridGrammar) +
                        " or scene files (default: the grids of docs/benchmarks.md)");
  bench.add_option("--steersuite", options.steersuite_dir,
                    "Also SteerSuite's large cases, from this folder (scenarios/steersuite)")
      ->check(CLI::ExistingDirectory);
  BenchFlags flags;
  flags.runs =
      bench.add_option("--runs", options.runs, "Runs per scene and system (median reported)")
          ->check(CLI::Range(1, 100))
          ->capture_default_str();
  flags.seconds =
      bench.add_option("--seconds", options.seconds, "Simulated seconds measured per run")
          ->check(CLI::Range(0.1, 3600.0))
          ->capture_default_str();
  bench.add_option("--threads", options.threads, "tauwalk's threads")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  bench.add_flag("--no-detour", options.no_detour, "Run tauwalk alone");
  bench.add_flag("--markdown", options.markdown, "Print a Markdown table");
  GrowthOptions& growth = options.growth;
  constexpr const char* kGrowthGroup = "Growth sweep";
  CLI::Option* growth_out =
      bench.add_option("--growth", growth.output,
                        "Sweep actors, boxes and density instead of SCENES, and plot the time per "
                        "actor-step to this SVG file (--runs and --seconds default to 1)")
          ->group(kGrowthGroup)
          ->excludes(bench.get_option("scenes"))
          ->excludes(bench.get_option("--steersuite"));
  const auto growth_list = [&](const char* name, auto& values, const char* what) {
    return bench.add_option(name, values, what)
        ->group(kGrowthGroup)
        ->needs(growth_out)
        ->delimiter(',')
        ->capture_default_str();
  };
  bench.add_option("--growth-crowd", growth.crowd,
                    "Actors of the reference crowd, on the 200 m square: the boxes and density "
                    "sweeps' crowd, and the actors sweep's density")
      ->group(kGrowthGroup)
      ->needs(growth_out)
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  growth_list("--growth-actors", growth.actors,
              "Actors of the actors sweep, on squares keeping the reference density")
      ->check(CLI::Range(1, 1000000));
  growth_list("--growth-actor-boxes", growth.actor_boxes,
              "Boxes per 200 m square in the actors sweep, a line each (scaled with the square)")
      ->check(CLI::Range(0, 1000000));
  growth_list("--growth-boxes", growth.boxes, "Boxes of the boxes sweep, among the reference crowd")
      ->check(CLI::Range(0, 1000000));
  growth_list("--growth-sides", growth.sides,
              "Sides of the density sweep's squares [m], the reference crowd on each")
      ->check(CLI::Range(scene::kCrowdGridMinSide, scene::kCrowdGridMaxSide))
      ->check(kFinite);
  flags.growth = growth_out;
  return flags;
}

int Main(int argc, char** argv) {
  CLI::App app(kDescription, "tauwalk");
  app.set_version_flag("--version", std::string("tauwalk ") + TAUWALK_VERSION);
  app.require_subcommand(1);
  app.footer(kFooter);
  // Usage errors look like every other error: "error: ..." on one line, then a hint.
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return fmt::format("error: {}\nRun with --help for more information.\n", e.what());
  });

  RunOptions run_options;
  CLI::App* run = app.add_subcommand(
      "run", "Walk every actor of a scene; write its trace, metrics, report, BVH and glTF");
  AddRunOptions(*run, run_options);

  std::vector<std::string> validate_files;
  CLI::App* validate =
      app.add_subcommand("validate", "Check scene files and report every error in each");
  validate->add_option("files", validate_files, "Scene files (tauwalk.scene/1 JSON)")->required();

  std::string scene_name;
  CLI::App* scene =
      app.add_subcommand("scene", "Print a built-in scene as tauwalk.scene/1 JSON, to start from");
  scene->add_option("name", scene_name,
                    "Built-in scene: street, a crowd grid " +
                        std::string(scene::kCrowdGridGrammar) + ", or an experiment: " +
                        std::string(scene::kExperimentGrammar))
      ->required();

  RealismOptions realism_options;
  CLI::App* realism = app.add_subcommand(
      "realism", "Print a run's figures next to human reference ranges (from DIR/metrics.json)");
  realism->add_option("dir", realism_options.dir, "Output folder of `tauwalk run`")->required();
  realism->add_flag("--markdown", realism_options.markdown, "Print a Markdown table");

  ViewOptions view_options;
  CLI::App* view = app.add_subcommand(
      "view", "Serve a run and the web viewer that plays it on http://127.0.0.1 (read-only)");
  view->add_option("dir", view_options.dir, "Output folder of `tauwalk run`")->required();
  view->add_option("--port", view_options.port, "Port to listen on; 0: a free one")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  view->add_option("--host", view_options.host,
                   "Address to listen on (another than loopback lets other machines see the run)")
      ->capture_default_str();
  view->add_option("--viewer-dir", view_options.viewer_dir,
                   "The viewer's files (default: $TAUWALK_VIEWER_DIR, else the project's viewer/)");

  BenchOptions bench_options;
  CLI::App* bench = app.add_subcommand(
      "bench", "Time tauwalk's locomotion layer against DetourCrowd on crowd scenes");
  const BenchFlags bench_flags = AddBenchOptions(*bench, bench_options);

  ExperimentsOptions experiments_options;
  CLI::App* experiments = app.add_subcommand(
      "experiments",
      "Run the crowd experiments (bottlenecks, corridors, RiMEA) and print each figure beside "
      "people's");
  experiments->add_flag("--quick", experiments_options.quick,
                        "Small versions: a few dozen people, short corridors (seconds)");
  experiments->add_option("--only", experiments_options.only,
                          "Only these experiments (bottleneck, corridor-1way, corridor-2way, "
                          "rimea-1, rimea-6, rimea-9, rimea-12, rimea-15) or scenes of them "
                          "(bottleneck-1.4)")
      ->delimiter(',');
  experiments->add_option("--threads", experiments_options.threads, "Threads stepping the actors")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  experiments->add_option("-o,--output", experiments_options.output_dir,
                          "Keep each scene's output in DIR/<scene> and write the plots to DIR");
  experiments->add_flag("--markdown", experiments_options.markdown, "Print a Markdown table");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // Help and version are "errors" with code 0; every other parse error is a usage error.
    return app.exit(e) == 0 ? kExitOk : kExitBadInput;
  }

  if (run->parsed()) return RunCommand(run_options);
  if (validate->parsed()) return ValidateCommand(validate_files);
  if (scene->parsed()) return SceneCommand(scene_name);
  if (realism->parsed()) return RealismCommand(realism_options);
  if (view->parsed()) return ViewCommand(view_options);
  if (experiments->parsed()) return ExperimentsCommand(experiments_options);
  if (bench->parsed()) {
    // A sweep is many scenes: one short run each unless asked otherwise.
    if (bench_flags.growth->count() > 0) {
      if (bench_flags.runs->count() == 0) bench_options.runs = 1;
      if (bench_flags.seconds->count() == 0) bench_options.seconds = 1.0;
    }
    return BenchCommand(bench_options);
  }
  return kExitBadInput;  // require_subcommand(1) makes this unreachable.
}

}  // namespace
}  // namespace tauwalk::cli

int main(int argc, char** argv) {
  // The library does not throw across its API; this is the last guard against a bug (or bad_alloc)
  // ending the process without a message.
  try {
    return tauwalk::cli::Main(argc, argv);
  } catch (const std::exception& e) {
    tauwalk::cli::PrintError(fmt::format("internal error: {}", e.what()));
  } catch (...) {
    tauwalk::cli::PrintError("internal error");
  }
  return tauwalk::cli::kExitFailure;
}
