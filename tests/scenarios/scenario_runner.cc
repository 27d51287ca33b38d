#include "scenarios/scenario_runner.h"

#include <gtest/gtest.h>

#include "tauwalk/scene/scene_loader.h"
#include "tauwalk/sim/simulation.h"

namespace tauwalk::test_support {
namespace {

// The acceptance band for crossing fractions.
constexpr double kFractionTolerance = 0.05;

}  // namespace

const eval::ActorMetrics& ScenarioRun::actor(const std::string& id) const {
  for (const eval::ActorMetrics& a : metrics.actors) {
    if (a.id == id) return a;
  }
  ADD_FAILURE() << "no actor " << id;
  return metrics.actors.front();
}

const record::ActorRecord& ScenarioRun::record(const std::string& id) const {
  for (const record::ActorRecord& a : run.actors) {
    if (a.name == id) return a;
  }
  ADD_FAILURE() << "no actor " << id;
  return run.actors.front();
}

const record::Decision* ScenarioRun::decision(const std::string& id, const std::string& name) const {
  const ObstacleId obstacle = world->Find(name);
  for (const record::Decision& d : record(id).decisions) {
    if (d.obstacle == obstacle) return &d;
  }
  return nullptr;
}

const eval::CrossingFigures* ScenarioRun::crossing(const std::string& id,
                                                   const std::string& name) const {
  for (const eval::CrossingFigures& c : actor(id).crossings) {
    if (c.obstacle_name == name) return &c;
  }
  return nullptr;
}

ScenarioRun RunScene(const scene::SceneDesc& scene, const sim::SimConfig& config) {
  ScenarioRun r;
  r.scene = scene;
  r.world = std::make_unique<world::World>(r.scene);
  Result<record::RunRecord> run = sim::Simulate(r.scene, *r.world, config);
  EXPECT_TRUE(run.ok());
  if (run.ok()) r.run = std::move(run).value();
  r.metrics = eval::Evaluate(*r.world, r.run);
  return r;
}

ScenarioRun RunSceneFile(const std::string& file) {
  Result<scene::SceneDesc> scene =
      scene::LoadSceneFile(std::string(TAUWALK_SOURCE_DIR) + "/scenes/" + file);
  EXPECT_TRUE(scene.ok()) << file;
  if (!scene.ok()) return {};
  return RunScene(scene.value());
}

void ExpectHumanLikeCrossing(const eval::CrossingFigures& c, const record::ActorRecord& actor) {
  SCOPED_TRACE("crossing " + c.obstacle_name);
  EXPECT_NEAR(c.lead_fraction, 0.80, kFractionTolerance);
  ASSERT_GE(c.trail_step, 0) << "only one foot passed over it";
  EXPECT_NEAR(c.trail_fraction, 0.35, kFractionTolerance);
  // Both feet clear it, by a margin in the human range (lead 0.15-0.18 m, trail 0.13-0.15 m for
  // adults; proportional to leg length).
  const double scale = actor.body.leg_length / 0.9275;
  EXPECT_GE(c.lead_clearance_m, 0.14 * scale);
  EXPECT_LE(c.lead_clearance_m, 0.19 * scale);
  EXPECT_GE(c.trail_clearance_m, 0.12 * scale);
  EXPECT_LE(c.trail_clearance_m, 0.16 * scale);
  for (const int back : c.adjusted_steps_before) {
    EXPECT_LE(back, 1) << "a step " << back << " steps before the lead swing was adjusted";
  }
}

void ExpectCleanWalk(const ScenarioRun& run) {
  for (const eval::ActorMetrics& a : run.metrics.actors) {
    SCOPED_TRACE("actor " + a.id);
    EXPECT_TRUE(a.reached_goal);
    EXPECT_LT(a.goal_distance_m, 0.3);
    for (const eval::Contact& c : a.contacts) {
      ADD_FAILURE() << eval::ContactKindName(c.kind) << " with " << c.obstacle_name << " at "
                    << c.t_s << " s, " << c.depth_m << " m deep";
    }
  }
}

}  // namespace tauwalk::test_support
