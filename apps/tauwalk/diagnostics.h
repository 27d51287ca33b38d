// Turning library errors into messages: one `error: ...` line on stderr per error.
#pragma once

#include <string_view>
#include <vector>

#include "tauwalk/core/result.h"

namespace tauwalk::cli {

// Prints every error as "error: <Error::ToString()>", one line each, on stderr.
void PrintErrors(const std::vector<Error>& errors);

// Prints "error: <message>" on stderr.
void PrintError(std::string_view message);

}  // namespace tauwalk::cli
