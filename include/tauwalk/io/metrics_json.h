// metrics.json (tauwalk.metrics/1, docs/formats.md): the figures of eval::RunMetrics, for people
// and scripts.
#pragma once

#include <string>

#include "tauwalk/eval/metrics.h"

namespace tauwalk::io {

// Serialises the metrics of a run. As in the trace: numbers rounded to 1e-6, keys in a fixed order,
// obstacles by their scene id, a crossing with no trail swing (trail_step -1) has null trail
// fields, and identical input gives identical bytes. Never throws.
std::string MetricsToJson(const eval::RunMetrics& metrics);

}  // namespace tauwalk::io
