// Root motion between two keys: constant speed, heading turning at a constant rate (a circular arc).
#pragma once

#include <cmath>

#include "tauwalk/record/locomotion_record.h"

namespace tauwalk::record {

// What stays the same all along one root segment: worked out once, when the segment begins, for
// a walker that asks where its root is at every simulation step.
struct RootArc {
  RootKey from;
  double turn_rate = 0.0;  // [rad/s]
  double sin0 = 0.0;       // Of from.yaw.
  double cos0 = 1.0;
  Vec2 direction0{1.0, 0.0};  // YawToDirection(from.yaw).

  // The segment from `start`, reaching heading `yaw_end` after `duration`.
  static RootArc Begin(const RootKey& start, double yaw_end, double duration) {
    RootArc arc;
    arc.from = start;
    const double turn = WrapAngle(yaw_end - start.yaw);
    arc.turn_rate = duration > 0.0 ? turn / duration : 0.0;
    arc.sin0 = std::sin(start.yaw);
    arc.cos0 = std::cos(start.yaw);
    arc.direction0 = YawToDirection(start.yaw);
    return arc;
  }

  // The root `elapsed` seconds into the segment.
  RootKey At(double elapsed) const {
    const double yaw = from.yaw + turn_rate * elapsed;
    RootKey out = from;
    out.t = from.t + elapsed;
    out.yaw = WrapAngle(yaw);
    if (std::abs(turn_rate * elapsed) < 1e-9) {
      out.position = from.position + from.speed * elapsed * direction0;
    } else {
      // Integral of (cos psi, -sin psi) over psi from yaw0 to yaw, divided by the turn rate.
      const double s = from.speed / turn_rate;
      out.position = from.position + s * Vec2(std::sin(yaw) - sin0, std::cos(yaw) - cos0);
    }
    return out;
  }
};

// The root `elapsed` seconds after `from`, on the way to heading `yaw_end` reached after `duration`.
inline RootKey AdvanceRoot(const RootKey& from, double yaw_end, double duration, double elapsed) {
  return RootArc::Begin(from, yaw_end, duration).At(elapsed);
}

}  // namespace tauwalk::record
