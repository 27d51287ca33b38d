// A small run built by hand (no simulation): a scene of three obstacles, two actors, their record
// and measured metrics, with numbers that need rounding and a crossing with no trail swing.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tauwalk/eval/metrics.h"
#include "tauwalk/scene/scene_desc.h"
#include "tauwalk/record/locomotion_record.h"
#include "tauwalk/world/world.h"

namespace tauwalk::test_support {

// "post" (cylinder, 3.5 m), "can" (cylinder, 0.12 m), "rail" (yawed box, 0.3 m).
scene::SceneDesc MakeTestScene();

// "walker": four footsteps, a step-over decision for the can and a walk-around for the post, and a
// planner-side crossing whose figures differ from the measured ones. "stander": no steps, timed
// out.
record::RunRecord MakeTestRun(const world::World& world);

// The measured figures of the same run, actors listed in the reverse order of the run: "walker"
// crossed the can (lead step 1, trail step 2) and the rail (lead step 3, no trail swing).
eval::RunMetrics MakeTestMetrics(const world::World& world);

// The keys of a JSON object, in the order written.
using Json = nlohmann::ordered_json;
inline std::vector<std::string> Keys(const Json& object) {
  std::vector<std::string> keys;
  for (const auto& item : object.items()) keys.push_back(item.key());
  return keys;
}

}  // namespace tauwalk::test_support
