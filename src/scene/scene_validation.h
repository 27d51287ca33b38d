// Private: the rules a scene must satisfy, written once. ValidateScene applies them to a scene
// built in code; ParseScene applies them to the scene it typed from JSON, with a context that says
// which values could not be typed (already reported) and how the file wrote its numbers.
#pragma once

#include <array>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "tauwalk/core/result.h"
#include "tauwalk/scene/scene_desc.h"

namespace tauwalk::scene {

// Actor ranges (scene_desc.h): people from a small child to a very tall adult, from a stroll to a
// fast walk. Outside them the body and gait models are extrapolating.
inline constexpr double kMinActorHeight = 0.5;  // [m]
inline constexpr double kMaxActorHeight = 2.5;  // [m]
inline constexpr double kMinActorSpeed = 0.3;   // [m/s]
inline constexpr double kMaxActorSpeed = 2.5;   // [m/s]

// What a number must be.
struct NumberRule {
  enum class Kind { kFinite, kPositive, kNonNegative, kRange };
  Kind kind = Kind::kFinite;
  double min = 0.0;  // kRange only, inclusive
  double max = 0.0;  // kRange only, inclusive
};
inline constexpr NumberRule kAnyNumber{NumberRule::Kind::kFinite};
inline constexpr NumberRule kPositive{NumberRule::Kind::kPositive};
inline constexpr NumberRule kNonNegative{NumberRule::Kind::kNonNegative};
inline constexpr NumberRule kActorHeightRule{NumberRule::Kind::kRange, kMinActorHeight,
                                             kMaxActorHeight};
inline constexpr NumberRule kActorSpeedRule{NumberRule::Kind::kRange, kMinActorSpeed,
                                            kMaxActorSpeed};
inline constexpr double kMaxGoalRadius = 5.0;  // [m]
inline constexpr NumberRule kGoalRadiusRule{NumberRule::Kind::kRange, 0.01, kMaxGoalRadius};

// What a [a, b] pair must be.
enum class PairRule {
  kPoint,      // a position [x, z]
  kSize,       // a box footprint [x extent, z extent], both > 0
  kDirection,  // a facing [dx, dz], not both 0
};

// "a number > 0", "a finite number in [0.5, 2.5]", ... (`finite` when the value found was not).
std::string NumberExpectation(const NumberRule& rule, bool finite = false);
// "[x, z] (2 numbers)", "[x extent, z extent] (2 finite numbers > 0)", ...
std::string PairExpectation(PairRule rule, bool finite = false);

// The body overrides by file key, in the order of BodyOverrides (which is also the file's order).
struct BodyField {
  std::string_view key;
  std::optional<double> BodyOverrides::*member;
  NumberRule rule;
};
inline constexpr std::array<BodyField, 7> kBodyFields{{
    {"eye_height", &BodyOverrides::eye_height, kPositive},
    {"leg_length", &BodyOverrides::leg_length, kPositive},
    {"foot_length", &BodyOverrides::foot_length, kPositive},
    {"shoulder_width", &BodyOverrides::shoulder_width, kPositive},
    {"step_length", &BodyOverrides::step_length, kPositive},
    {"step_time", &BodyOverrides::step_time, kPositive},
    // 0: the feet centres on one line (a tightrope walk) is a gait, a negative width is not.
    {"step_width", &BodyOverrides::step_width, kNonNegative},
}};

struct ValidationContext {
  // JSON pointers whose value was missing or of the wrong type; those errors are already reported,
  // so no rule looks at these values or anything below them (their typed value is only a
  // placeholder).
  std::set<std::string, std::less<>> untyped_paths;
  // Number literals as the file wrote them, by pointer, where that differs from what the double
  // prints: "1e999" rather than "inf".
  std::map<std::string, std::string, std::less<>> literals;
};

// Every rule broken by `scene`, in field order (obstacles, then actors; within one, the order of
// DESIGN.md). Paths are JSON pointers into the scene's tauwalk.scene/1 form.
std::vector<Error> CheckScene(const SceneDesc& scene, const std::string& source_name,
                              const ValidationContext& context);

}  // namespace tauwalk::scene
