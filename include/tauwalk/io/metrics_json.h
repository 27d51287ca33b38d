// metrics.json: the figures of eval::RunMetrics, for people and scripts.
#pragma once

#include <string>

#include "tauwalk/eval/metrics.h"

namespace tauwalk::io {

std::string MetricsToJson(const eval::RunMetrics& metrics);

}  // namespace tauwalk::io
