#include "tauwalk/core/range_check.h"

#include <cmath>
#include <string>

#include "tauwalk/core/number_text.h"

namespace tauwalk {

void CheckRanges(std::span<const RangeCheck> checks, RangeText text, std::vector<Error>& errors) {
  const auto write = [text](double v) {
    return text == RangeText::kShortest ? FormatNumber(v) : std::to_string(v);
  };
  for (const RangeCheck& r : checks) {
    const bool above_lo = r.lo_open ? r.value > r.lo : r.value >= r.lo;
    if (std::isfinite(r.value) && above_lo && r.value <= r.hi) continue;
    errors.push_back(Error{ErrorCode::kInvalidValue, "", r.path,
                           std::string("expected a value in ") + (r.lo_open ? "(" : "[") +
                               write(r.lo) + ", " + write(r.hi) + "]" + r.unit + ", got " +
                               write(r.value)});
  }
}

}  // namespace tauwalk
