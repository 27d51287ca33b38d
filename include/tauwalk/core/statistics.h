// The one median of tauwalk.
//
// Which median: the upper median, the value at sorted[n / 2] (for an even count the larger of the
// two middle values, never their mean). Why: it is always one of the measured values, and it is
// the median the reference checkers take (shared/tools/tracecheck.py and bvhcheck.py), so that
// metrics.json agrees with them on even counts too. The bench's median of its runs is the same
// (with its default of 3 runs, an odd count, any median gives the same value).
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace tauwalk {

// The upper median of `values` (sorted[n / 2]); 0 for no values. Takes the values by copy: it
// partially reorders them.
inline double Median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

}  // namespace tauwalk
