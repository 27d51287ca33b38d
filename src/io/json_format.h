// Shared by the JSON writers of this module: number rounding and the one pretty-printer, so every
// file tauwalk writes looks the same and is byte-identical for identical input.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "tauwalk/core/rounding.h"
#include "tauwalk/core/vec.h"
#include "tauwalk/eval/metrics.h"

namespace tauwalk::io::internal {

using Json = nlohmann::ordered_json;  // Keys stay in insertion order: the order is the format.

// A number rounded by tauwalk::Round6 (core/rounding.h) as JSON; non-finite values are written as
// null.
Json Number(double x);

// A ground position as [x, z], rounded.
Json Point(const Vec2& p);

// {"count", "mean", "min", "max"}, rounded.
Json SummaryJson(const eval::Summary& s);

// 2-space indentation; arrays and objects that hold only scalars (and arrays of scalars) on one
// line, so a footstep or a position reads as one line. Ends with a newline. Never throws: invalid
// UTF-8 in a string is replaced by U+FFFD.
std::string Dump(const Json& json);

}  // namespace tauwalk::io::internal
