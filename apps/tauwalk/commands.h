// The subcommands of `tauwalk`. main.cc parses the command line into these options; each command
// returns the process exit code (exit_codes.h) and does all of its own printing.
#pragma once

#include <string>
#include <vector>

#include "tauwalk/animation/pose_synthesis.h"
#include "bench/support/growth_sweep.h"
#include "tauwalk/eval/realism.h"
#include "tauwalk/sim/sim_config.h"

namespace tauwalk::cli {

struct RunOptions {
  std::string scene_path;          // Empty: the built-in street.
  std::string output_dir = "out";  // Replaced as a whole when the run succeeds.
  sim::SimConfig config;           // Defaults, with the options given on the command line.
  animation::PoseConfig pose;      // Full-body animation (frame rate).
  bool quiet = false;              // Nothing on stdout, no progress bar; errors still go to stderr.
  bool progress = false;           // A progress bar on stderr even when it is not a terminal.
  // The actors posed (full-body animation): `all`, `none` (--no-animation), or indices, ranges and
  // ids, e.g. "0,3,10-19" (actor_selection.h). Only those get a BVH, a place in scene.glb and
  // posed figures; none posed: no BVH, no scene.glb (large crowds, benchmarks).
  std::string animate = "all";
};

// `tauwalk run [SCENE] [-o DIR] ...`: simulates, evaluates, animates, writes trace.json,
// metrics.json, scene.json, report.html, <actor>.bvh for every posed actor and scene.glb to DIR,
// prints a summary.
int RunCommand(const RunOptions& options);

// `tauwalk validate FILE...`: every error of every file; "FILE: ok (...)" for the good ones.
int ValidateCommand(const std::vector<std::string>& files);

// `tauwalk scene NAME`: a built-in scene as tauwalk.scene/1 JSON on stdout.
int SceneCommand(const std::string& name);

struct RealismOptions {
  std::string dir;        // The output folder of `tauwalk run`: holds metrics.json (trace.json).
  bool markdown = false;  // A Markdown table instead of aligned plain text.
};

// `tauwalk realism DIR [--markdown]`: per actor, each figure of DIR/metrics.json next to its human
// reference range, the row of human-locomotion-data.md it comes from, and whether it is within.
// A missing or unreadable DIR or metrics.json is bad input (exit 2).
int RealismCommand(const RealismOptions& options);

// The realism tables (eval::JudgeRealism) as RealismCommand prints them, one actor after the other.
std::string FormatRealismTable(const std::vector<eval::RealismTable>& tables, bool markdown);

// For `tauwalk run`'s summary: a heading line, then per actor how many figures are within the
// human ranges and which are not. Each line ends in a newline.
std::string FormatRealismSummary(const std::vector<eval::RealismTable>& tables);

struct ViewOptions {
  std::string dir;                 // The output folder of `tauwalk run`.
  std::string host = "127.0.0.1";  // Loopback unless told otherwise.
  int port = 0;                    // 0: a free port, chosen by the system.
  std::string viewer_dir;          // Empty: $TAUWALK_VIEWER_DIR, else the project's viewer/.
};

// `tauwalk view DIR`: serves DIR (read-only) and the viewer page on http://HOST:PORT/, prints the
// address and serves until SIGINT or SIGTERM. Only files of DIR (under /run/), of the viewer
// (/viewer/) and three.js (/three/) are served; any other request gets 404 and a line on stderr.
int ViewCommand(const ViewOptions& options);

// `tauwalk bench --growth OUT.svg`: how the time per actor-step grows, in three sweeps of
// scene::CrowdGridScene, each a panel of the plot written to OUT.svg.
struct GrowthOptions : bench::SweepOptions {
  std::string output;  // The plot; empty: no sweep.
};

struct BenchOptions {
  // Built-in crowd grids (scene::kCrowdGridGrammar) or scene files; empty: the grids of
  // docs/benchmarks.md (none when `steersuite_dir` or a growth sweep is given).
  std::vector<std::string> scenes;
  // SteerSuite's large cases (kSteerSuiteLargeCases), read from this folder, after `scenes`.
  std::string steersuite_dir;
  int runs = 3;            // Fresh crowds per scene and system; the median is reported.
  double seconds = 5.0;    // Simulated time measured, after 2 s of setting off.
  int threads = 1;         // tauwalk's.
  bool no_detour = false;  // tauwalk alone.
  bool markdown = false;
  GrowthOptions growth;  // With an output: its sweeps instead of `scenes`.
};

// The larger SteerSuite test cases (hundreds to a thousand agents), as scripts/steersuite_large.sh
// runs them.
inline constexpr const char* kSteerSuiteLargeCases[] = {
    "hallway-one-way.xml",  "hallway-two-way.xml", "bottleneck-evacuation-2.xml",
    "bottleneck-squeeze.xml", "office-complex.xml", "4-way-oncomming.xml"};

// `tauwalk bench [SCENE...]`: per scene, tauwalk's locomotion layer and DetourCrowd (RecastDemo's
// settings) stepped on the same mesh: ns per actor-step (median, min-max), actors per 60 Hz
// frame, setup time, heap per actor, and the quality of what they did (arrived, body overlaps,
// bumps into boxes), then the ratio of their times. DetourCrowd is left out, with a note, for a
// scene of more than kDetourCrowdMostAgents actors. With a growth output, the sweep's scenes are
// benched the same way and the plot is written (to a temporary file beside it, renamed into
// place at the end; a path that cannot be written is bad input, found before anything runs).
int BenchCommand(const BenchOptions& options);

struct ExperimentsOptions {
  bool quick = false;             // A few dozen people per scene, short corridors: seconds.
  std::vector<std::string> only;  // Experiments ("bottleneck", "rimea-9") or scenes of them.
  int threads = 1;
  // Each scene's `tauwalk run` output (no animation) in DIR/<scene>, and the plots in DIR; empty:
  // nothing written.
  std::string output_dir;
  bool markdown = false;
};

// `tauwalk experiments`: the crowd experiments of docs/crowd-validation.md (bottlenecks, corridors,
// RiMEA 1, 6, 9, 12, 15), each figure beside the human one with pass or FAIL, then the time each
// took; with -o, the outputs and the plots (bottleneck-flow.svg, fundamental-diagram.svg). A FAIL
// is a finding, not an error: the exit code is 0 once everything ran.
int ExperimentsCommand(const ExperimentsOptions& options);

}  // namespace tauwalk::cli
