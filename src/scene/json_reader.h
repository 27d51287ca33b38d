// Private: JSON text to a document the scene reader walks. nlohmann-json does the lexing; this
// layer adds what the scene format needs and nlohmann's DOM parser does not give: keys kept in
// document order (errors are reported in that order), repeated keys reported instead of silently
// overwritten, and numbers too large for a double reported where they are instead of ending the
// parse.
#pragma once

#include <cstddef>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "tauwalk/core/result.h"

namespace tauwalk::scene {

using Json = nlohmann::ordered_json;

struct JsonDocument {
  Json root;
  // Number literals that overflow a double ("1e999"), by JSON pointer, as written. nlohmann rejects
  // them (out_of_range.406) instead of reading inf; the document holds 0 in their place and the
  // scene reader turns them into ±inf so that validation reports them as non-finite, quoting the
  // literal.
  std::map<std::string, std::string> overflow_literals;
  // One kSchema error per key that repeats within an object (the later value is kept in `root`).
  std::vector<Error> repeated_keys;
};

// Parses `text`. Malformed JSON is a single ErrorCode::kSyntax error, path empty, whose message
// gives the line and column (1-based; the column counts characters) and nlohmann's description.
Result<JsonDocument> ReadJson(std::string_view text, const std::string& source_name);

// A key escaped as a JSON pointer reference token (RFC 6901: "~" -> "~0", "/" -> "~1").
std::string PointerToken(std::string_view key);

// Where `pointer` is in the document, as indices along the way (the i-th key of an object, the i-th
// element of an array), for sorting errors into document order. A reference to something that is
// not there (a missing key) sorts after everything its parent holds.
std::vector<std::size_t> DocumentPosition(const Json& root, std::string_view pointer);

}  // namespace tauwalk::scene
