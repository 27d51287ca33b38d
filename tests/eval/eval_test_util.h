// Hand-made worlds and locomotion records for the eval tests: every figure a test checks can be
// worked out on paper from what is built here.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "support/obstacles.h"
#include "tauwalk/body/body.h"
#include "tauwalk/core/vec.h"
#include "tauwalk/scene/scene_desc.h"
#include "tauwalk/record/locomotion_record.h"
#include "tauwalk/world/world.h"

namespace tauwalk::test_support {

// A 1.75 m adult at 1.35 m/s (body.h ratios): knee 0.49875 m, shoulder half width 0.226625 m, foot
// 0.266 m long (heel 0.12635 m behind its centre, toe 0.13965 m ahead) and 0.09625 m wide, normal
// step 0.72625 m.
inline body::Body AdultBody() { return body::MakeBody(1.75, 1.35).value(); }
// Half the shoulder width of that adult, the body disc: 0.259 x 1.75 / 2. [m]
inline constexpr double kAdultHalfWidthM = 0.226625;

using test_support::BoxObstacle;
using test_support::CylinderObstacle;

inline world::World MakeWorld(std::vector<scene::ObstacleDesc> obstacles) {
  scene::SceneDesc scene;
  scene.name = "eval_test";
  scene.obstacles = std::move(obstacles);
  return world::World(scene);
}

// A swing heading along +X (yaw 0) unless told otherwise; a normal swing peaks at mid-swing.
inline record::Footstep Swing(record::Foot foot, double lift_s, double land_s, Vec2 from, Vec2 to,
                           double apex_m = 0.02) {
  record::Footstep s;
  s.foot = foot;
  s.lift_s = lift_s;
  s.land_s = land_s;
  s.from = from;
  s.to = to;
  s.apex_m = apex_m;
  return s;
}

inline record::Footstep Raised(record::Footstep s, double hold_begin, double hold_end) {
  s.hold_begin = hold_begin;
  s.hold_end = hold_end;
  s.crossing = true;
  return s;
}

inline record::RootKey Key(double t, Vec2 position, double speed, double yaw = 0.0) {
  return record::RootKey{t, position, yaw, speed};
}

inline record::ActorRecord MakeActor(std::string name, Vec2 stance_left, Vec2 stance_right) {
  record::ActorRecord a;
  a.name = std::move(name);
  a.body = AdultBody();
  a.stance_left = stance_left;
  a.stance_right = stance_right;
  return a;
}

inline record::RunRecord MakeRun(std::vector<record::ActorRecord> actors) {
  record::RunRecord run;
  run.scene_name = "eval_test";
  run.dt_s = 1.0 / 60.0;
  run.actors = std::move(actors);
  return run;
}

}  // namespace tauwalk::test_support
