// The walkers as crowd researchers record them: every actor's position and velocity at a fixed
// rate, as pedestrian experiments are filmed and tracked (PedPy and JuPedSim read such tables).
#pragma once

#include <cstddef>
#include <string>

#include "tauwalk/core/function_ref.h"
#include "tauwalk/core/vec.h"
#include "tauwalk/record/locomotion_record.h"

namespace tauwalk::eval {

// Trajectories are sampled this often unless asked otherwise. [Hz]
inline constexpr double kTrajectoryRateHz = 10.0;

struct TrajectorySample {
  double t_s = 0.0;
  std::size_t actor = 0;         // Index into RunRecord::actors.
  Vec2 position = Vec2::Zero();  // The pelvis on the ground. [m] [world]
  Vec2 velocity = Vec2::Zero();  // [m/s] [world]
};

// Calls `sample` for each frame k at t = k / rate_hz and, within it, for each actor in scene order
// that is walking then: from its first root key up to its end (RecordedSpan). Frames run from 0 to
// the last actor's end. `rate_hz` in (0, 1000].
void ForEachTrajectorySample(const record::RunRecord& run, double rate_hz,
                             FunctionRef<void(const TrajectorySample&)> sample);

// When an actor is in the scene: from its first root key to ActorRecord::time_s (or its last key,
// should that come later). Empty (begin > end) without a root. [s]
struct RecordedSpan {
  double begin_s = 0.0;
  double end_s = -1.0;
};
RecordedSpan SpanOf(const record::ActorRecord& actor);

}  // namespace tauwalk::eval
