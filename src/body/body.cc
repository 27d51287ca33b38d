#include "tauwalk/body/body.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace tauwalk::body {
namespace {

Error OverrideError(const char* field, const std::string& message) {
  return Error{ErrorCode::kInvalidValue, "", std::string("/body/") + field, message};
}

bool Positive(double v) { return std::isfinite(v) && v > 0.0; }

}  // namespace

Result<Body> MakeBody(double height, double speed, const scene::BodyOverrides& overrides) {
  if (!Positive(height)) {
    return Error{ErrorCode::kInvalidValue, "", "/height", "expected a height > 0"};
  }
  if (!Positive(speed)) {
    return Error{ErrorCode::kInvalidValue, "", "/speed", "expected a speed > 0"};
  }
  Body b;
  b.height = height;
  b.eye_height = kEyeHeightRatio * height;
  b.leg_length = kLegLengthRatio * height;
  b.knee_height = kKneeHeightRatio * height;
  b.ankle_height = kAnkleHeightRatio * height;
  b.foot_length = kFootLengthRatio * height;
  b.foot_width = kFootWidthRatio * height;
  b.shoulder_width = kShoulderWidthRatio * height;
  b.hip_width = kHipWidthRatio * height;
  b.step_width = kStepWidthRatio * height;
  b.speed = speed;
  // The walk ratio (step length / cadence) stays constant over normal speeds (Sekiya & Nagasaki,
  // human-locomotion-data.md section 3): with cadence = v / s that makes s proportional to sqrt(v).
  // Anchored at 0.415 H at 1.35 m/s, a 1.75 m adult steps 0.73 m in 0.54 s (112 steps/min).
  b.step_length = kStepLengthRatio * height * std::sqrt(speed / kReferenceSpeed);

  if (overrides.eye_height) b.eye_height = *overrides.eye_height;
  if (overrides.leg_length) b.leg_length = *overrides.leg_length;
  if (overrides.foot_length) b.foot_length = *overrides.foot_length;
  if (overrides.shoulder_width) b.shoulder_width = *overrides.shoulder_width;
  if (overrides.step_width) b.step_width = *overrides.step_width;
  if (overrides.step_length) b.step_length = *overrides.step_length;
  // A step time sets the speed: forward speed is step length over step time.
  if (overrides.step_time) b.speed = b.step_length / *overrides.step_time;
  b.step_time = b.step_length / b.speed;

  // Stance % = 64.2 - 3.5 v (Kirtley, Whittle & Jefferson 1985): each of the two double-support
  // periods of a cycle lasts (stance - 50 %) of the cycle, i.e. 2 (stance - 0.5) of a step.
  const double stance = 0.642 - 0.035 * b.speed;
  b.double_support = std::clamp(2.0 * (stance - 0.5), 0.05, 0.45);

  b.heel_behind_centre = b.foot_length * 0.5 * (kAnkleFromHeelRatio + kBallFromHeelRatio);
  b.toe_ahead_of_centre = b.foot_length - b.heel_behind_centre;

  struct Check {
    const char* field;
    double value;
  };
  for (const Check& c :
       {Check{"eye_height", b.eye_height}, Check{"leg_length", b.leg_length},
        Check{"foot_length", b.foot_length}, Check{"shoulder_width", b.shoulder_width},
        Check{"step_length", b.step_length}, Check{"step_time", b.step_time}}) {
    if (!Positive(c.value)) return OverrideError(c.field, "expected a value > 0");
  }
  if (!(b.step_width >= 0.0) || !std::isfinite(b.step_width)) {
    return OverrideError("step_width", "expected a value >= 0");
  }
  if (b.leg_length >= b.eye_height) {
    return OverrideError("leg_length", "expected a leg length below the eye height (" +
                                           std::to_string(b.eye_height) + " m)");
  }
  if (b.eye_height > b.height) {
    return OverrideError("eye_height", "expected an eye height at most the standing height");
  }
  if (b.step_length > 1.2 * b.leg_length * 2.0) {
    return OverrideError("step_length", "expected a step length below 2.4 leg lengths");
  }
  return b;
}

}  // namespace tauwalk::body
