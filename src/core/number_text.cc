#include "tauwalk/core/number_text.h"

#include <array>
#include <charconv>
#include <cmath>

#include "tauwalk/core/assert.h"

namespace tauwalk {

std::string FormatNumber(double value) {
  // Enough for the longest shortest-round-trip double ("-2.2250738585072014e-308").
  std::array<char, 32> buffer{};
  const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  TAUWALK_ASSERT(ec == std::errc());
  return std::string(buffer.data(), end);
}

std::string FormatPoint(const Vec2& point) {
  return "[" + FormatNumber(point.x()) + ", " + FormatNumber(point.y()) + "]";
}

std::string FormatMetres(double metres) {
  return FormatNumber(std::round(metres * 1000.0) / 1000.0) + " m";
}

}  // namespace tauwalk
