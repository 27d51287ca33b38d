// Scenes that ship with tauwalk.
#pragma once

#include "tauwalk/scene/scene_desc.h"

namespace tauwalk::scene {

// The paper's street: buildings along both sides, lamp posts and letter boxes to walk around, a
// drinks can, a kerb-height planter and a hose to step over. `tauwalk run` uses it when given no
// file.
SceneDesc StreetScene();

}  // namespace tauwalk::scene
