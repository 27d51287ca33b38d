// trajectories.csv (docs/formats.md): every actor's position and velocity at a fixed rate, one row
// each, `t,id,x,z,vx,vz`, as pedestrian-dynamics tools (PedPy, JuPedSim) read trajectories.
#pragma once

#include <string>

#include "tauwalk/record/locomotion_record.h"

namespace tauwalk::io {

// The rows of eval::ForEachTrajectorySample at `rate_hz` under a header line: t in seconds, the
// actor's id as the scene names it, the pelvis' ground position and velocity in metres and metres
// per second, rounded to the millimetre (t to the microsecond), fixed decimals, '\n' line ends.
// Identical runs give identical bytes. Never throws.
std::string TrajectoriesToCsv(const record::RunRecord& run, double rate_hz);

}  // namespace tauwalk::io
