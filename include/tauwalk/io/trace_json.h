// tauwalk.trace/1 (DESIGN.md, docs/formats.md): per actor its body, footsteps, decisions, crossings
// and goal status.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tauwalk/eval/metrics.h"
#include "tauwalk/record/locomotion_record.h"
#include "tauwalk/world/world.h"

namespace tauwalk::io {

// Serialises a run. Numbers are rounded to micro-units (1e-6 m, s) so the file reads well and is
// byte-identical for identical runs; keys come in a fixed order. Crossing fractions and clearances
// are the measured ones from `metrics` (matched to the run's actors by id), so the trace says what
// the feet did, not what the planner meant; a crossing with no trail swing has null trail fields.
// Obstacles are named by their scene id. Never throws.
std::string TraceToJson(const world::World& world, const record::RunRecord& run,
                        const eval::RunMetrics& metrics);

// The body height of each actor named in `actor_ids`, read from a trace.json text: the first actor
// of the trace with that id, its "body" "height". [m] Nothing for an id the trace does not hold (or
// whose height is not a number); all nothing when the text is not a JSON object with "actors".
std::vector<std::optional<double>> BodyHeightsFromTraceJson(
    std::string_view trace_json, const std::vector<std::string>& actor_ids);

}  // namespace tauwalk::io
