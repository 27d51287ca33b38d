// Private: numbers inside the names of built-in scenes ("grid-...-w141.4", "bottleneck-1.4").
#pragma once

#include <string_view>

namespace tauwalk::scene {

// A plain decimal ("141.4", "2"; not "inf", "1e3", "-1" or hexadecimal, which from_chars would
// also take) within [lo, hi]: true and `*out` set, or false.
bool ParsePlainDecimal(std::string_view text, double lo, double hi, double* out);

}  // namespace tauwalk::scene
