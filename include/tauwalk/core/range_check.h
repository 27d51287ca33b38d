// The range check every config's ValidateConfig runs over its fields: one table of fields and
// their intervals, one error per field out of range, naming the field and the interval.
#pragma once

#include <span>
#include <vector>

#include "tauwalk/core/result.h"

namespace tauwalk {

// One field of a config and the interval it must lie in: [lo, hi], or (lo, hi] when `lo_open`.
struct RangeCheck {
  const char* path;      // the field, as Error::path names it: "agent_radius", "gait.lead_fraction"
  double value;          // the field's value
  double lo;             // lower bound
  double hi;             // upper bound (always closed)
  bool lo_open = false;  // the lower bound itself is out of range
  const char* unit = "";  // written after the interval, e.g. " m"
};

// How the bounds and the value are written in the message.
enum class RangeText {
  kShortest,  // as FormatNumber: "[0.01, 5] m, got 7"
  kFixed,     // as std::to_string, six decimals: "(0.000000, 0.100000], got 0.500000"
};

// Appends to `errors`, in the order of `checks`, one kInvalidValue error for each value that is not
// finite or lies outside its interval: "expected a value in [lo, hi]<unit>, got <value>".
void CheckRanges(std::span<const RangeCheck> checks, RangeText text, std::vector<Error>& errors);

}  // namespace tauwalk
