// Private: whether a ground point lies on an obstacle's footprint. The scene module checks starts,
// goals and waypoints with it; it must not depend on the world module's geometry (world depends on
// scene), so this is the scene file's own definition of a footprint.
#pragma once

#include "tauwalk/core/vec.h"
#include "tauwalk/scene/scene_desc.h"

namespace tauwalk::scene {

// True when `point` [world, (x, z)] is on the footprint of `obstacle`, boundary included. A box
// footprint is the rectangle `size` rotated by `yaw_deg` about +Y around `center`; a cylinder's is
// the disc of `radius`. The same test as /work/shared/tools/bvhcheck.py `footprint_inside` (pad 0).
bool FootprintContains(const ObstacleDesc& obstacle, const Vec2& point);

}  // namespace tauwalk::scene
