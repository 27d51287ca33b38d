// The subcommands of `tauwalk`. main.cc parses the command line into these options; each command
// returns the process exit code (exit_codes.h) and does all of its own printing.
#pragma once

#include <string>
#include <vector>

#include "tauwalk/animation/pose_synthesis.h"
#include "tauwalk/sim/sim_config.h"

namespace tauwalk::cli {

struct RunOptions {
  std::string scene_path;          // Empty: the built-in street.
  std::string output_dir = "out";  // Replaced as a whole when the run succeeds.
  sim::SimConfig config;           // Defaults, with the options given on the command line.
  animation::PoseConfig pose;      // Full-body animation (frame rate).
  bool quiet = false;              // Nothing on stdout; errors still go to stderr.
};

// `tauwalk run [SCENE] [-o DIR] ...`: simulates, evaluates, animates, writes trace.json,
// metrics.json, scene.json, <actor>.bvh for every actor and scene.glb to DIR, prints a summary.
int RunCommand(const RunOptions& options);

// `tauwalk validate FILE...`: every error of every file; "FILE: ok (...)" for the good ones.
int ValidateCommand(const std::vector<std::string>& files);

// `tauwalk scene NAME`: a built-in scene as tauwalk.scene/1 JSON on stdout.
int SceneCommand(const std::string& name);

// The names SceneCommand accepts.
std::vector<std::string> BuiltinSceneNames();

}  // namespace tauwalk::cli
