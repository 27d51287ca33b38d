// Every tunable of a run, with its units and default. The defaults are the model of DESIGN.md.
#pragma once

#include "tauwalk/affordance/affordance.h"
#include "tauwalk/gait/gait_config.h"
#include "tauwalk/navigation/navmesh.h"
#include "tauwalk/perception/perception.h"
#include "tauwalk/steering/social.h"
#include "tauwalk/steering/steering.h"

namespace tauwalk::sim {

struct SimConfig {
  double dt_s = 1.0 / 60.0;  // Fixed step; also the perception update interval. [s] (0, 0.1]
  // Give up after this long. 0: 30 s plus three times the straight-line walking time. [s] [>= 0]
  double max_time_s = 0.0;
  perception::PerceptionConfig perception;
  affordance::AffordanceConfig affordance;
  steering::SteeringConfig steering;
  steering::SocialConfig social;  // Other walkers.
  // The route planner's mesh. Its agent_radius is set per run: the widest body's half width plus
  // route_clearance_m.
  navigation::NavMeshConfig navigation;
  // Kept between a body's side and the planned obstacles a route passes. [m] [0, 2]
  double route_clearance_m = 0.15;
  gait::GaitConfig gait;
  // Threads stepping the actors; 0: one per hardware thread. The result is the same, byte for
  // byte, for any count: each step reads only what every actor was at its start. [0, 256]
  int threads = 1;
  // How much of its walk each actor's record keeps. 0: all of it, which the trace, the animation,
  // the metrics and the report are made from. Otherwise only the last history_steps footsteps and
  // root keys (and the last few decisions and crossings), for an owner that reads the crowd as it
  // goes (a game, sim::Crowd::state) and has no use for the past: the record then takes the same
  // memory however long the crowd walks. The walk itself is the same either way. [0 or 8 to 100000]
  int history_steps = 0;
};

// The fewest footsteps a bounded history keeps (SimConfig::history_steps): a crossing is read back
// from the swings over the obstacle once both feet are past it, a few steps after the first.
inline constexpr int kShortestHistorySteps = 8;

// Checks the ranges above; errors name the field.
Status ValidateConfig(const SimConfig& config);

}  // namespace tauwalk::sim
