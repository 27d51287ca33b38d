#include "tauwalk/record/locomotion_record.h"

#include <algorithm>
#include <cmath>

#include "tauwalk/record/root_motion.h"

namespace tauwalk::record {

const char* EndReasonName(EndReason r) {
  switch (r) {
    case EndReason::kReachedGoal:
      return "reached_goal";
    case EndReason::kTimeLimit:
      return "time_limit";
    case EndReason::kBlocked:
      return "blocked";
    case EndReason::kUnreachable:
      return "unreachable";
  }
  return "unknown";
}

RootKey RootAt(const ActorRecord& actor, double t) {
  const std::vector<RootKey>& keys = actor.root;
  if (keys.empty()) return RootKey{};
  if (t <= keys.front().t) return keys.front();
  if (t >= keys.back().t) {
    RootKey last = keys.back();
    last.t = t;
    return last;
  }
  // The last key at or before t.
  const auto after = std::upper_bound(keys.begin(), keys.end(), t,
                                      [](double time, const RootKey& k) { return time < k.t; });
  const RootKey& a = *(after - 1);
  const RootKey& b = *after;
  return AdvanceRoot(a, b.yaw, b.t - a.t, t - a.t);
}

}  // namespace tauwalk::record
