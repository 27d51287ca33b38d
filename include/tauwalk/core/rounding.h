// The one rounding of figures that leave the library as text: to the nearest multiple of 1e-6 (a
// micrometre, a microsecond), as trace.json and metrics.json hold them.
#pragma once

#include <cmath>

namespace tauwalk {

// Beyond this the product with 1e6 would lose the integer part's precision anyway (2^53 / 1e6 is
// about 9e9); such values are left as they are rather than overflow.
inline constexpr double kMaxRoundable = 1e15;

// `x` rounded to the nearest multiple of 1e-6. -0 becomes 0; non-finite values and values of
// magnitude kMaxRoundable or more pass through unchanged.
inline double Round6(double x) {
  if (!std::isfinite(x) || std::abs(x) >= kMaxRoundable) return x;
  const double rounded = std::round(x * 1e6) / 1e6;
  return rounded == 0.0 ? 0.0 : rounded;
}

}  // namespace tauwalk
