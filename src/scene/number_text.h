// Private: numbers as text, for error messages and the scene writer.
#pragma once

#include <string>

#include "tauwalk/core/vec.h"

namespace tauwalk::scene {

// The shortest text that reads back as exactly `value` ("0.2", "8", "1e-09"), independent of the
// locale; "inf", "-inf" and "nan" for non-finite values.
std::string FormatNumber(double value);

// "[3, 0]".
std::string FormatPoint(const Vec2& point);

}  // namespace tauwalk::scene
