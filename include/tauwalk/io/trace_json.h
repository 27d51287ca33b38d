// tauwalk.trace/1: per actor its body, footsteps, decisions, crossings and goal status (DESIGN.md).
#pragma once

#include <string>

#include "tauwalk/eval/metrics.h"
#include "tauwalk/sim/locomotion_record.h"
#include "tauwalk/world/world.h"

namespace tauwalk::io {

// Serialises a run. Numbers are rounded to micro-units (1e-6 m, s) so the file reads well and is
// byte-identical for identical runs. Crossing fractions and clearances are the measured ones from
// `metrics`, so the trace says what the feet did, not what the planner meant.
std::string TraceToJson(const world::World& world, const sim::RunRecord& run,
                        const eval::RunMetrics& metrics);

}  // namespace tauwalk::io
