// metrics.json (tauwalk.metrics/1, docs/formats.md): the figures of eval::RunMetrics, for people
// and scripts.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tauwalk/eval/animation_metrics.h"
#include "tauwalk/eval/metrics.h"
#include "tauwalk/eval/steerbench.h"

namespace tauwalk::io {

// Serialises the metrics of a run. As in the trace: numbers rounded to 1e-6, keys in a fixed order,
// obstacles by their scene id, a crossing with no trail swing (trail_step -1) has null trail
// fields, and identical input gives identical bytes. Never throws.
//
// `animation` holds the figures measured on each actor's posed clip (eval::MeasureAnimation), in
// the order of metrics.actors: actor i gets an "animation" object (after "contacts") when i <
// animation.size() and animation[i] holds figures, so the actors that were posed are the ones
// with one. Empty (the default): no animation objects, as before.
//
// `steerbench` (eval::ScoreSteerBench), when given, becomes a top-level "steerbench" object after
// "actors": how collisions were counted, the composite02 weights, the mean over actors and the
// scores of each actor. nullptr (the default): no steerbench object, as before.
std::string MetricsToJson(const eval::RunMetrics& metrics,
                          const std::vector<std::optional<eval::AnimationMetrics>>& animation = {},
                          const eval::SteerBenchScores* steerbench = nullptr);

}  // namespace tauwalk::io
