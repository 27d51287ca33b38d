#include "diagnostics.h"

#include <fmt/core.h>

#include <cstdio>
#include <string>

namespace tauwalk::cli {
namespace {

// A message that spans lines would break the one-error-per-line contract that scripts rely on.
std::string OneLine(std::string_view text) {
  std::string out(text);
  for (char& c : out) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return out;
}

}  // namespace

void PrintErrors(const std::vector<Error>& errors) {
  for (const Error& error : errors) PrintError(error.ToString());
}

void PrintError(std::string_view message) { fmt::print(stderr, "error: {}\n", OneLine(message)); }

}  // namespace tauwalk::cli
