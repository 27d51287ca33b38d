// Helpers shared by the scene tests.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <vector>

#include "tauwalk/scene/scene_desc.h"
#include "tauwalk/scene/scene_loader.h"

namespace tauwalk::test_support {

inline constexpr std::string_view kSource = "test.json";

// A valid actor, for scenes whose point is elsewhere.
inline constexpr std::string_view kWalker = R"({"id": "walker", "start": [0, 0], "goal": [25, 0]})";

// A scene document with the given obstacle and actor array contents.
inline std::string SceneJson(std::string_view obstacles, std::string_view actors = kWalker) {
  return std::string(R"({"format": "tauwalk.scene/1", "name": "t", "obstacles": [)") +
         std::string(obstacles) + R"(], "actors": [)" + std::string(actors) + "]}";
}

// The errors of a document that must not parse (none, and a test failure, if it does).
inline std::vector<Error> ParseErrors(std::string_view text) {
  const Result<scene::SceneDesc> result = scene::ParseScene(text, std::string(kSource));
  EXPECT_FALSE(result.ok()) << "parsed, but should not have: " << text;
  if (result.ok()) return {};
  return result.errors();
}

inline std::string Describe(const std::vector<Error>& errors) {
  std::string text;
  for (const Error& error : errors) text += "\n  " + error.ToString();
  return text;
}

// Exactly one error, with this code and path, whose message contains each of `fragments`.
inline void ExpectOneError(std::string_view text, ErrorCode code, const std::string& path,
                           const std::vector<std::string>& fragments) {
  const std::vector<Error> errors = ParseErrors(text);
  ASSERT_EQ(errors.size(), 1u) << Describe(errors);
  const Error& error = errors[0];
  EXPECT_EQ(error.code, code) << error.ToString();
  EXPECT_EQ(error.file, kSource);
  EXPECT_EQ(error.path, path) << error.ToString();
  for (const std::string& fragment : fragments) {
    EXPECT_NE(error.message.find(fragment), std::string::npos)
        << "message \"" << error.message << "\" lacks \"" << fragment << "\"";
  }
}

inline void ExpectSameVec(const Vec2& a, const Vec2& b, double tolerance) {
  EXPECT_NEAR(a.x(), b.x(), tolerance);
  EXPECT_NEAR(a.y(), b.y(), tolerance);
}

inline void ExpectSameOptional(const std::optional<double>& a, const std::optional<double>& b,
                               double tolerance) {
  ASSERT_EQ(a.has_value(), b.has_value());
  if (a.has_value()) {
    EXPECT_NEAR(*a, *b, tolerance);
  }
}

// Field-by-field equality (within `tolerance` for numbers), so a failure names the field.
inline void ExpectSameScene(const scene::SceneDesc& a, const scene::SceneDesc& b, double tolerance) {
  EXPECT_EQ(a.name, b.name);
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
    SCOPED_TRACE("obstacle " + std::to_string(i));
    const scene::ObstacleDesc& p = a.obstacles[i];
    const scene::ObstacleDesc& q = b.obstacles[i];
    EXPECT_EQ(p.id, q.id);
    EXPECT_EQ(p.shape, q.shape);
    ExpectSameVec(p.center, q.center, tolerance);
    if (p.shape == scene::Shape::kBox) {
      ExpectSameVec(p.size, q.size, tolerance);
      EXPECT_NEAR(p.yaw_deg, q.yaw_deg, tolerance);
    } else {
      EXPECT_NEAR(p.radius, q.radius, tolerance);
    }
    EXPECT_NEAR(p.height, q.height, tolerance);
    EXPECT_EQ(p.planned, q.planned);
  }
  ASSERT_EQ(a.actors.size(), b.actors.size());
  for (std::size_t i = 0; i < a.actors.size(); ++i) {
    SCOPED_TRACE("actor " + std::to_string(i));
    const scene::ActorDesc& p = a.actors[i];
    const scene::ActorDesc& q = b.actors[i];
    EXPECT_EQ(p.id, q.id);
    ExpectSameVec(p.start, q.start, tolerance);
    ExpectSameVec(p.goal, q.goal, tolerance);
    EXPECT_NEAR(p.height, q.height, tolerance);
    EXPECT_NEAR(p.speed, q.speed, tolerance);
    ASSERT_EQ(p.waypoints.size(), q.waypoints.size());
    for (std::size_t k = 0; k < p.waypoints.size(); ++k) {
      ExpectSameVec(p.waypoints[k], q.waypoints[k], tolerance);
    }
    ASSERT_EQ(p.facing.has_value(), q.facing.has_value());
    if (p.facing.has_value()) ExpectSameVec(*p.facing, *q.facing, tolerance);
    EXPECT_NEAR(p.start_time, q.start_time, tolerance);
    EXPECT_NEAR(p.goal_radius, q.goal_radius, tolerance);
    EXPECT_EQ(p.leaves_at_goal, q.leaves_at_goal);
    ExpectSameOptional(p.body.eye_height, q.body.eye_height, tolerance);
    ExpectSameOptional(p.body.leg_length, q.body.leg_length, tolerance);
    ExpectSameOptional(p.body.foot_length, q.body.foot_length, tolerance);
    ExpectSameOptional(p.body.shoulder_width, q.body.shoulder_width, tolerance);
    ExpectSameOptional(p.body.step_length, q.body.step_length, tolerance);
    ExpectSameOptional(p.body.step_time, q.body.step_time, tolerance);
    ExpectSameOptional(p.body.step_width, q.body.step_width, tolerance);
  }
  ASSERT_EQ(a.measurements.lines.size(), b.measurements.lines.size());
  for (std::size_t i = 0; i < a.measurements.lines.size(); ++i) {
    SCOPED_TRACE("measurement line " + std::to_string(i));
    EXPECT_EQ(a.measurements.lines[i].id, b.measurements.lines[i].id);
    ExpectSameVec(a.measurements.lines[i].from, b.measurements.lines[i].from, tolerance);
    ExpectSameVec(a.measurements.lines[i].to, b.measurements.lines[i].to, tolerance);
  }
  ASSERT_EQ(a.measurements.areas.size(), b.measurements.areas.size());
  for (std::size_t i = 0; i < a.measurements.areas.size(); ++i) {
    SCOPED_TRACE("measurement area " + std::to_string(i));
    EXPECT_EQ(a.measurements.areas[i].id, b.measurements.areas[i].id);
    ExpectSameVec(a.measurements.areas[i].center, b.measurements.areas[i].center, tolerance);
    ExpectSameVec(a.measurements.areas[i].size, b.measurements.areas[i].size, tolerance);
  }
}

}  // namespace tauwalk::test_support
