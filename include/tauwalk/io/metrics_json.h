// metrics.json (tauwalk.metrics/1, docs/formats.md): the figures of eval::RunMetrics, for people
// and scripts.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tauwalk/core/result.h"

#include "tauwalk/eval/animation_metrics.h"
#include "tauwalk/eval/crowd_measures.h"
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
//
// `crowd` (eval::MeasureCrowd, for a scene that names measurement lines or areas), when given,
// becomes a top-level "crowd" object last: how it was sampled, then per line its flow and per area
// its classic and Voronoi density and speed (docs/formats.md). nullptr: no crowd object.
std::string MetricsToJson(const eval::RunMetrics& metrics,
                          const std::vector<std::optional<eval::AnimationMetrics>>& animation = {},
                          const eval::SteerBenchScores* steerbench = nullptr,
                          const eval::CrowdMeasures* crowd = nullptr);

// What MetricsFromJson reads back: the figures MetricsToJson wrote.
struct MetricsDocument {
  eval::RunMetrics metrics;
  // Per actor of `metrics.actors`, its posed figures when the file holds an "animation" object.
  std::vector<std::optional<eval::AnimationMetrics>> animation;
};

// Reads a metrics.json text back into the typed figures, as MetricsToJson wrote them (rounded to
// 1e-6; null numbers become NaN, a null lead or trail step -1). Obstacle ids (ObstacleId) are not in
// the file: crossings and contacts keep only the obstacle's scene id. The "steerbench" object is
// not read. Errors name `file` and the JSON path: kSyntax when the text is not JSON, kSchema when it
// is not a tauwalk.metrics/1 document with an "actors" list or a key is missing or of another type.
Result<MetricsDocument> MetricsFromJson(std::string_view text, const std::string& file);

}  // namespace tauwalk::io
