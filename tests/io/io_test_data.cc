#include "io/io_test_data.h"

namespace tauwalk::test_support {

scene::SceneDesc MakeTestScene() {
  scene::SceneDesc scene;
  scene.name = "kerbside-test";
  scene::ObstacleDesc post;
  post.id = "post";
  post.shape = scene::Shape::kCylinder;
  post.center = {6.0, 1.2};
  post.radius = 0.08;
  post.height = 3.5;
  scene::ObstacleDesc can;
  can.id = "can";
  can.shape = scene::Shape::kCylinder;
  can.center = {9.0, 0.1};
  can.radius = 0.035;
  can.height = 0.12;
  scene::ObstacleDesc rail;
  rail.id = "rail";
  rail.shape = scene::Shape::kBox;
  rail.center = {14.0, 0.0};
  rail.size = {0.06, 2.0};
  rail.height = 0.3;
  rail.yaw_deg = 20.0;
  scene.obstacles = {post, can, rail};

  scene::ActorDesc walker;
  walker.id = "walker";
  walker.start = {0.0, 0.0};
  walker.goal = {25.0, 0.0};
  scene::ActorDesc stander;
  stander.id = "stander";
  stander.start = {0.0, 5.0};
  stander.goal = {25.0, 5.0};
  scene.actors = {walker, stander};
  return scene;
}

namespace {

record::Footstep Step(record::Foot foot, double lift, double land, Vec2 from, Vec2 to, double apex,
                   bool crossing) {
  record::Footstep step;
  step.foot = foot;
  step.lift_s = lift;
  step.land_s = land;
  step.from = from;
  step.to = to;
  step.apex_m = apex;
  step.crossing = crossing;
  return step;
}

body::Body WalkerBody() {
  body::Body body;
  body.height = 1.75;
  body.eye_height = 1.638;
  body.leg_length = 0.9275;
  body.foot_length = 0.266;
  body.shoulder_width = 0.45325;
  body.step_length = 0.72625;
  body.step_time = 0.72625 / 1.35;  // 0.537962962... -> 0.537963
  body.step_width = 0.1;
  body.speed = 1.35;
  return body;
}

}  // namespace

record::RunRecord MakeTestRun(const world::World& world) {
  record::RunRecord run;
  run.scene_name = "kerbside-test";
  run.dt_s = 1.0 / 60.0;

  record::ActorRecord walker;
  walker.id = ActorId(0);
  walker.name = "walker";
  walker.body = WalkerBody();
  walker.goal = {25.0, 0.0};
  walker.footsteps = {
      Step(record::Foot::kLeft, 0.0, 0.43, {0.0, 0.05}, {0.72, 0.05}, 0.019, false),
      Step(record::Foot::kRight, 0.5, 0.93, {0.0, -0.05}, {1.44, -0.05}, 0.2667, true),
      Step(record::Foot::kLeft, 1.0, 1.43, {0.72, 0.05}, {2.16, 0.05}, 0.2391, true),
      Step(record::Foot::kRight, 1.5, 1.9300000004, {1.44, -0.05}, {2.8800000001, -0.05}, 0.45, true),
  };
  record::Decision can;
  can.obstacle = world.Find("can");
  can.t_s = 4.1234567;
  can.tau_s = 1.0;
  can.height_over_eye = 0.0732600732;
  can.height_over_leg = 0.12 / 0.9275;  // 0.129380...
  can.depth_over_step = 0.07 / 0.72625;
  can.action = record::Action::kStepOver;
  can.reason = "0.13 L < 0.40 L";
  record::Decision post;
  post.obstacle = world.Find("post");
  post.t_s = 2.0;
  post.tau_s = 2.9;
  post.height_over_leg = 3.5 / 0.9275;
  post.depth_over_step = 0.16 / 0.72625;
  post.action = record::Action::kWalkAround;
  post.reason = "3.77 L >= 0.40 L";
  walker.decisions = {post, can};
  // What the planner meant; the trace must report the measured figures instead.
  record::Crossing planned;
  planned.obstacle = world.Find("can");
  planned.lead = record::Foot::kLeft;
  planned.lead_step = 0;
  planned.trail_step = 1;
  planned.lead_fraction = 0.5;
  planned.trail_fraction = 0.5;
  walker.crossings = {planned};
  walker.reached_goal = true;
  walker.end_reason = record::EndReason::kReachedGoal;
  walker.time_s = 19.4000004;

  record::ActorRecord stander;
  stander.id = ActorId(1);
  stander.name = "stander";
  stander.body = WalkerBody();
  stander.goal = {25.0, 5.0};
  stander.reached_goal = false;
  stander.end_reason = record::EndReason::kTimeLimit;
  stander.time_s = 60.0;

  run.actors = {walker, stander};
  return run;
}

eval::RunMetrics MakeTestMetrics(const world::World& world) {
  eval::ActorMetrics walker;
  walker.id = "walker";
  walker.reached_goal = true;
  walker.time_s = 19.4000004;
  walker.goal_distance_m = 0.0123456789;
  walker.gait.steps = 4;
  walker.gait.distance_m = 2.88;
  walker.gait.walking_time_s = 1.93;
  walker.gait.speed_mps = 2.88 / 1.93;
  walker.gait.cadence_steps_per_min = 4 * 60.0 / 1.93;
  walker.gait.step_length_median_m = 0.72;
  walker.gait.step_length_min_m = 0.7199999;
  walker.gait.step_length_max_m = 0.7200001;
  walker.gait.step_width_median_m = 0.1;
  walker.gait.stance_fraction = 0.62;
  walker.gait.double_support_fraction = 0.24;
  walker.step_overs = 1;
  walker.walk_arounds = 1;

  eval::CrossingFigures can;
  can.obstacle = world.Find("can");
  can.obstacle_name = "can";
  can.obstacle_height_m = 0.12;
  can.lead_step = 1;
  can.trail_step = 2;
  can.lead_fraction = 0.8012345678;
  can.trail_fraction = 0.3456789;
  can.lead_clearance_m = 0.1466999;
  can.trail_clearance_m = 0.1191;
  can.adjusted_steps_before = {0, 1};
  eval::CrossingFigures rail;
  rail.obstacle = world.Find("rail");
  rail.obstacle_name = "rail";
  rail.obstacle_height_m = 0.3;
  rail.lead_step = 3;
  rail.trail_step = -1;
  rail.lead_fraction = 0.79;
  rail.trail_fraction = 0.0;
  rail.lead_clearance_m = 0.15;
  rail.trail_clearance_m = 0.0;
  walker.crossings = {can, rail};
  walker.lead_fraction = eval::Summary{2, 0.79561728, 0.79, 0.8012345678};
  walker.trail_fraction = eval::Summary{1, 0.3456789, 0.3456789, 0.3456789};
  walker.lead_clearance_m = eval::Summary{2, 0.14835, 0.1466999, 0.15};
  walker.trail_clearance_m = eval::Summary{1, 0.1191, 0.1191, 0.1191};
  walker.normal_swing_min_clearance_m = 0.019;
  walker.walk_around_min_side_clearance_m = 0.3012;

  eval::ActorMetrics stander;
  stander.id = "stander";
  stander.reached_goal = false;
  stander.time_s = 60.0;
  stander.goal_distance_m = 25.0;
  eval::Contact contact;
  contact.obstacle = world.Find("post");
  contact.obstacle_name = "post";
  contact.kind = eval::ContactKind::kBody;
  contact.t_s = 1.25;
  contact.depth_m = 0.0333333333;
  stander.contacts = {contact};

  eval::RunMetrics metrics;
  metrics.actors = {stander, walker};  // Not the run's order, on purpose.
  metrics.actors_reached_goal = 1;
  metrics.step_overs = 1;
  metrics.walk_arounds = 1;
  metrics.contacts = 1;
  metrics.lead_fraction = walker.lead_fraction;
  metrics.trail_fraction = walker.trail_fraction;
  metrics.lead_clearance_m = walker.lead_clearance_m;
  metrics.trail_clearance_m = walker.trail_clearance_m;
  return metrics;
}

}  // namespace tauwalk::test_support
