// Numbers as text for people and files: error messages, the scene writer, navigation's reports.
// The one formatter of the library; independent of the locale.
#pragma once

#include <string>

#include "tauwalk/core/vec.h"

namespace tauwalk {

// The shortest text that reads back as exactly `value` ("0.2", "8", "1e-09"), as std::to_chars
// writes it; "inf", "-inf" and "nan" for non-finite values.
std::string FormatNumber(double value);

// A ground point as FormatNumber writes its coordinates: "[3, 0]".
std::string FormatPoint(const Vec2& point);

// A distance for people, rounded to the millimetre, with its unit: "3.25 m".
std::string FormatMetres(double metres);

}  // namespace tauwalk
