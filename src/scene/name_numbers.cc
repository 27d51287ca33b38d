#include "scene/name_numbers.h"

#include <charconv>
#include <system_error>

namespace tauwalk::scene {

bool ParsePlainDecimal(std::string_view text, double lo, double hi, double* out) {
  if (text.empty() || text.find_first_not_of("0123456789.") != std::string_view::npos) {
    return false;
  }
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || value < lo || value > hi) {
    return false;
  }
  *out = value;
  return true;
}

}  // namespace tauwalk::scene
