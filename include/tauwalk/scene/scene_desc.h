// Authoring data: a scene as the user wrote it (tauwalk.scene/1, DESIGN.md). Plain editable
// structs; the runtime World is built from them once.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tauwalk/core/vec.h"

namespace tauwalk::scene {

enum class Shape { kBox, kCylinder };

struct ObstacleDesc {
  std::string id;  // Unique among obstacles. [non-empty]
  Shape shape = Shape::kBox;
  Vec2 center = Vec2::Zero();  // Footprint centre. [m] [world, (x, z)]
  Vec2 size = Vec2::Zero();    // Box footprint (x extent, z extent) before yaw. [m] [> 0] (boxes)
  double radius = 0.0;         // Cylinder radius. [m] [> 0] (cylinders)
  double height = 0.0;         // Top above the ground. [m] [> 0]
  double yaw_deg = 0.0;        // Rotation about +Y. [deg] (boxes; ignored for cylinders)
  // Whether a route planner knows the obstacle in advance. Unset: true when both footprint extents
  // are at least 1 m (buildings, cars), false otherwise (lamp posts, cans), as the paper has it.
  std::optional<bool> planned;
};

// Per-actor overrides of the body figures that body::MakeBody derives from height and speed.
struct BodyOverrides {
  std::optional<double> eye_height;      // [m] [> 0]
  std::optional<double> leg_length;      // Hip-joint height. [m] [> 0]
  std::optional<double> foot_length;     // [m] [> 0]
  std::optional<double> shoulder_width;  // [m] [> 0]
  std::optional<double> step_length;     // Normal step length. [m] [> 0]
  std::optional<double> step_time;       // Normal step time. [s] [> 0]
  std::optional<double> step_width;      // Lateral distance between the feet centres. [m] [>= 0]
};

// An actor has arrived once it stands this close to its goal, unless the scene says otherwise. [m]
inline constexpr double kDefaultGoalRadiusM = 0.3;

struct ActorDesc {
  std::string id;               // Unique among actors. [non-empty]
  Vec2 start = Vec2::Zero();    // [m] [world]
  Vec2 goal = Vec2::Zero();     // [m] [world]
  double height = 1.75;         // Standing height. [m] [0.5, 2.5]
  double speed = 1.35;          // Preferred walking speed. [m/s] [0.3, 2.5]
  std::vector<Vec2> waypoints;  // Visited in order before the goal. [m] [world]
  std::optional<Vec2> facing;   // Initial facing; unset: toward the first waypoint or the goal.
  double start_time = 0.0;      // When the actor starts walking. [s] [>= 0]
  // It has arrived once its pelvis stands within this of the goal. [m] [> 0, <= 5]
  double goal_radius = kDefaultGoalRadiusM;
  // Once arrived it leaves the scene for the others, as SteerSuite's agents do; otherwise it stands
  // at its goal, in the others' way like anyone standing.
  bool leaves_at_goal = false;
  BodyOverrides body;
};

// Where a crowd is measured, as pedestrian experiments are (docs/formats.md, "measurements";
// eval/crowd_measures.h): flow through lines, density and speed in areas.
struct MeasurementLine {
  std::string id;            // Unique among the lines and areas. [non-empty]
  Vec2 from = Vec2::Zero();  // [m] [world, (x, z)]
  Vec2 to = Vec2::Zero();    // [m] [world, (x, z)] [!= from]
  // People are counted crossing it one way: toward `to - from` turned 90 degrees to the left, as
  // one walking from `from` to `to` sees it (+90 degrees of yaw): a line from [0, -1] to [0, 1]
  // counts people going +x.
};
struct MeasurementArea {
  std::string id;              // Unique among the lines and areas. [non-empty]
  Vec2 center = Vec2::Zero();  // [m] [world, (x, z)]
  Vec2 size = Vec2::Zero();    // Extents along x and z (not rotated). [m] [> 0]
};
struct Measurements {
  std::vector<MeasurementLine> lines;
  std::vector<MeasurementArea> areas;
  bool empty() const { return lines.empty() && areas.empty(); }
};

struct SceneDesc {
  std::string name;
  std::vector<ObstacleDesc> obstacles;
  std::vector<ActorDesc> actors;
  Measurements measurements;  // Optional; none unless the scene names some.
};

// The `planned` default of DESIGN.md: both footprint extents at least 1 m.
bool IsPlanned(const ObstacleDesc& obstacle);

}  // namespace tauwalk::scene
