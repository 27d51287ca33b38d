// Easing curves shared by swing paths and pose synthesis.
#pragma once

#include <algorithm>

namespace tauwalk {

// 3x^2 - 2x^3 on [0, 1], clamped outside: rises from 0 to 1 with zero slope at both ends.
inline double SmoothStep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

}  // namespace tauwalk
