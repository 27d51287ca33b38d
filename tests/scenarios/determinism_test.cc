// Same input, same output bytes.
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "scenarios/scenario_runner.h"
#include "tauwalk/io/metrics_json.h"
#include "tauwalk/io/trace_json.h"
#include "tauwalk/scene/builtin_scenes.h"

namespace tauwalk::test_support {
namespace {

std::string Trace(const ScenarioRun& r) { return io::TraceToJson(*r.world, r.run, r.metrics); }

TEST(DeterminismTest, TheSameSceneGivesByteIdenticalFiles) {
  const ScenarioRun a = RunScene(scene::StreetScene());
  const ScenarioRun b = RunScene(scene::StreetScene());
  EXPECT_EQ(Trace(a), Trace(b));
  EXPECT_EQ(io::MetricsToJson(a.metrics), io::MetricsToJson(b.metrics));
}

TEST(DeterminismTest, ActorOrderDoesNotChangeAnyActorsWalk) {
  ScenarioRun forward = RunSceneFile("rail_body_scaled.json");
  scene::SceneDesc reversed = forward.scene;
  std::swap(reversed.actors[0], reversed.actors[1]);
  const ScenarioRun backward = RunScene(reversed);
  for (const char* id : {"tall", "short"}) {
    const record::ActorRecord& x = forward.record(id);
    const record::ActorRecord& y = backward.record(id);
    ASSERT_EQ(x.footsteps.size(), y.footsteps.size()) << id;
    for (std::size_t i = 0; i < x.footsteps.size(); ++i) {
      EXPECT_EQ(x.footsteps[i].to, y.footsteps[i].to) << id << " step " << i;
      EXPECT_EQ(x.footsteps[i].land_s, y.footsteps[i].land_s) << id << " step " << i;
    }
  }
}

}  // namespace
}  // namespace tauwalk::test_support
