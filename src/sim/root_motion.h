// Root motion between two keys: constant speed, heading turning at a constant rate (a circular arc).
#pragma once

#include <cmath>

#include "tauwalk/sim/locomotion_record.h"

namespace tauwalk::sim {

// The root `elapsed` seconds after `from`, on the way to heading `yaw_end` reached after `duration`.
inline RootKey AdvanceRoot(const RootKey& from, double yaw_end, double duration, double elapsed) {
  const double turn = WrapAngle(yaw_end - from.yaw);
  const double rate = duration > 0.0 ? turn / duration : 0.0;
  const double yaw = from.yaw + rate * elapsed;
  RootKey out = from;
  out.t = from.t + elapsed;
  out.yaw = WrapAngle(yaw);
  if (std::abs(rate * elapsed) < 1e-9) {
    out.position = from.position + from.speed * elapsed * YawToDirection(from.yaw);
  } else {
    // Integral of (cos psi, -sin psi) over psi from yaw0 to yaw, divided by the turn rate.
    const double s = from.speed / rate;
    out.position = from.position + s * Vec2(std::sin(yaw) - std::sin(from.yaw),
                                            std::cos(yaw) - std::cos(from.yaw));
  }
  return out;
}

}  // namespace tauwalk::sim
