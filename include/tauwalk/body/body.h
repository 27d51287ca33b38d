// Body proportions and the normal gait, scaled from standing height.
//
// Ratios are Winter's (Drillis & Contini) anthropometry, human-locomotion-data.md section 4; the
// gait figures come from section 3 (speed, cadence, step length, stance and double support).
#pragma once

#include <algorithm>
#include <cmath>

#include "tauwalk/core/result.h"
#include "tauwalk/scene/scene_desc.h"

namespace tauwalk::body {

// Anthropometric ratios of standing height H (human-locomotion-data.md, section 4).
inline constexpr double kEyeHeightRatio = 0.936;
inline constexpr double kLegLengthRatio = 0.530;  // Hip joint (greater trochanter) height.
inline constexpr double kKneeHeightRatio = 0.285;
inline constexpr double kAnkleHeightRatio = 0.039;
inline constexpr double kFootLengthRatio = 0.152;
inline constexpr double kFootWidthRatio = 0.055;
inline constexpr double kShoulderWidthRatio = 0.259;
inline constexpr double kHipWidthRatio = 0.191;
inline constexpr double kShoulderHeightRatio = 0.818;
// Step length at the reference speed: "0.41-0.45 H" (section 3, secondary source).
inline constexpr double kStepLengthRatio = 0.415;
inline constexpr double kReferenceSpeed = 1.35;  // [m/s] Bohannon 1997 / Andrews: 1.27-1.46 m/s.
// Step width: ~10 cm for a 1.75 m adult (section 3), scaled with height.
inline constexpr double kStepWidthRatio = 0.10 / 1.75;

// Where the foot centre sits: the midpoint of the ankle and the ball of the foot (DESIGN.md).
// Measured from the heel along the foot, the ankle is at ~0.23 and the ball at ~0.72 of foot
// length, so the centre is at 0.475: 0.475 F of foot behind it and 0.525 F in front.
inline constexpr double kAnkleFromHeelRatio = 0.23;  // of foot length
inline constexpr double kBallFromHeelRatio = 0.72;   // of foot length

// The longest step people take however slowly they go: the walk ratio (step length over cadence,
// which makes a step at a fraction f of the speed last t_s / sqrt(f)) holds down to about 1 m/s
// only (Sekiya & Nagasaki 1998, human-locomotion-data.md section 3); below, shuffling in a crowd,
// steps shorten at a cadence of no fewer than ~75 steps a minute. [s]
inline constexpr double kLongestStepTimeS = 0.65;
// Packed in a stream of others, people shuffle on at nearly their normal cadence, shortening
// their steps as the one ahead lets them (step frequency changes little with speed in single
// file: Jelic et al. 2012). [s]
inline constexpr double kLongestPackedStepTimeS = 0.45;

// How long a step at `fraction` of the normal speed lasts, for a normal step of `step_time_s`:
// the walk ratio's step_time_s / sqrt(fraction), but no longer than `longest_s` (nor shorter than
// the normal step). Its length is fraction x speed x that. [s]
inline double StepTimeAtPace(double step_time_s, double fraction,
                             double longest_s = kLongestStepTimeS) {
  const double walk_ratio_s = step_time_s / std::sqrt(fraction);
  return walk_ratio_s <= longest_s ? walk_ratio_s : std::max(step_time_s, longest_s);
}

struct Body {
  double height = 0.0;               // Standing height H. [m] [> 0]
  double eye_height = 0.0;           // e. [m] [> 0]
  double leg_length = 0.0;           // L = hip-joint height. [m] [> 0]
  double knee_height = 0.0;          // [m]
  double ankle_height = 0.0;         // [m]
  double foot_length = 0.0;          // Heel to toe tip. [m] [> 0]
  double foot_width = 0.0;           // [m] [> 0]
  double heel_behind_centre = 0.0;   // Foot centre to heel. [m] [> 0]
  double toe_ahead_of_centre = 0.0;  // Foot centre to toe tip. [m] [> 0]
  double shoulder_width = 0.0;       // [m] [> 0]
  double hip_width = 0.0;            // [m] [> 0]
  double speed = 0.0;                // Preferred forward speed v. [m/s] [> 0]
  double step_length = 0.0;  // Normal step length s (one foot's landing to the other's). [m] [> 0]
  double step_time = 0.0;    // Normal step time t_s = s / v. [s] [> 0]
  double step_width = 0.0;   // Lateral distance between left and right foot centres. [m] [>= 0]
  double double_support = 0.0;  // Fraction of a step with both feet down (each of the two periods
                                // of a cycle). [0, 0.5)

  double cadence_steps_per_min() const { return 60.0 / step_time; }
  // Half the shoulder width: the body's side from its centre line. [m]
  double half_width() const { return 0.5 * shoulder_width; }
};

// Builds a body from height and speed, then applies the overrides. Errors name the override that
// breaks the body (a leg longer than the eye height, a step time that contradicts speed, ...).
// Overriding step_length alone keeps the speed and changes step_time; overriding step_time alone
// keeps step_length and changes the speed; overriding both sets the speed to their ratio.
Result<Body> MakeBody(double height, double speed, const scene::BodyOverrides& overrides = {});

}  // namespace tauwalk::body
