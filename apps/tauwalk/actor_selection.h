// Which actors `tauwalk run --animate LIST` poses and exports (BVH, scene.glb, the posed figures
// of metrics.json and the report).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "tauwalk/core/result.h"
#include "tauwalk/scene/scene_desc.h"

namespace tauwalk::cli {

// The actors LIST selects, one flag per actor of `scene` in scene order. LIST is `all`, `none`, or
// entries separated by commas (spaces around them ignored), each one of:
// - an index: the actor's place in the scene, from 0 ("3");
// - a range of indices, both ends included ("10-19");
// - an actor id ("walker"); an entry of digits, or of digits, '-', digits, is always an index or a
//   range, never an id.
// Entries may overlap. Every bad entry is an error naming the option and the entry: an empty one,
// an index past the last actor, a range that runs backwards, an id no actor has, `all` or `none`
// inside a list.
Result<std::vector<bool>> ParseActorSelection(std::string_view list, const scene::SceneDesc& scene);

// The selected indices as LIST would give them, runs of three or more as ranges: "0,3,10-19";
// "" when none is selected.
std::string FormatActorSelection(const std::vector<bool>& selected);

}  // namespace tauwalk::cli
