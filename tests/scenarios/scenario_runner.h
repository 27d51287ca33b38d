// Runs a scene end to end (load, simulate, measure) for the behaviour tests.
#pragma once

#include <memory>
#include <string>

#include "tauwalk/eval/metrics.h"
#include "tauwalk/scene/scene_desc.h"
#include "tauwalk/record/locomotion_record.h"
#include "tauwalk/sim/sim_config.h"
#include "tauwalk/world/world.h"

namespace tauwalk::test_support {

struct ScenarioRun {
  scene::SceneDesc scene;
  std::unique_ptr<world::World> world;
  record::RunRecord run;
  eval::RunMetrics metrics;

  const eval::ActorMetrics& actor(const std::string& id) const;
  const record::ActorRecord& record(const std::string& id) const;
  // The decision about obstacle `name` by actor `id`, or nullptr.
  const record::Decision* decision(const std::string& id, const std::string& name) const;
  const eval::CrossingFigures* crossing(const std::string& id, const std::string& name) const;
};

// Loads scenes/<file> from the source tree (fails the test on a bad file).
ScenarioRun RunSceneFile(const std::string& file);
ScenarioRun RunScene(const scene::SceneDesc& scene, const sim::SimConfig& config = {});

// Checks shared by every step-over: fractions within tolerance of 0.80 / 0.35, both swings clear
// the obstacle, and only the last two steps before the lead swing departed from normal.
void ExpectHumanLikeCrossing(const eval::CrossingFigures& c, const record::ActorRecord& actor);

// Every actor reached its goal, nothing touched.
void ExpectCleanWalk(const ScenarioRun& run);

}  // namespace tauwalk::test_support
