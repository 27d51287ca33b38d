#include "scene/json_reader.h"

#include <algorithm>
#include <charconv>
#include <optional>
#include <utility>

namespace tauwalk::scene {
namespace {

// nlohmann's number-overflow error: a finite-looking literal that does not fit a double.
constexpr int kNumberOverflowId = 406;

// A SAX handler that builds an ordered_json DOM while tracking the JSON pointer of the value being
// read, so that repeated keys and overflowing numbers can be reported with their path.
class DomBuilder {
 public:
  explicit DomBuilder(Json* root) : root_(root) {}

  bool null() { return Put(Json(nullptr)); }
  bool boolean(bool value) { return Put(Json(value)); }
  bool number_integer(Json::number_integer_t value) { return Put(Json(value)); }
  bool number_unsigned(Json::number_unsigned_t value) { return Put(Json(value)); }
  bool number_float(Json::number_float_t value, const Json::string_t& /*text*/) {
    return Put(Json(value));
  }
  bool string(Json::string_t& value) { return Put(Json(std::move(value))); }
  bool binary(Json::binary_t& value) { return Put(Json::binary(std::move(value))); }

  bool start_object(std::size_t /*size*/) { return Open(Json::object()); }
  bool key(Json::string_t& key) {
    Frame& top = frames_.back();
    if (top.value->contains(key)) {
      repeated_key_paths_.push_back(ParentPath() + "/" + PointerToken(key));
    }
    top.key = std::move(key);
    return true;
  }
  bool end_object() { return Close(); }
  bool start_array(std::size_t /*size*/) { return Open(Json::array()); }
  bool end_array() { return Close(); }

  bool parse_error(std::size_t position, const std::string& last_token,
                   const Json::exception& error) {
    position_ = position;
    last_token_ = last_token;
    message_ = error.what();
    if (error.id == kNumberOverflowId) overflow_path_ = ValuePath();
    return false;
  }

  std::size_t position() const { return position_; }
  const std::string& last_token() const { return last_token_; }
  const std::string& message() const { return message_; }
  const std::optional<std::string>& overflow_path() const { return overflow_path_; }
  const std::vector<std::string>& repeated_key_paths() const { return repeated_key_paths_; }

 private:
  struct Frame {
    Json* value;
    std::string key;  // objects: the key whose value comes next
  };

  // Where the next value goes: the root, the pending key of an object, or a new array element. Only
  // the innermost container grows while its children are built, so the frame pointers stay valid.
  Json* Slot() {
    if (frames_.empty()) return root_;
    Frame& top = frames_.back();
    if (top.value->is_object()) return &(*top.value)[top.key];
    top.value->push_back(Json());
    return &top.value->back();
  }
  bool Put(Json value) {
    *Slot() = std::move(value);
    return true;
  }
  bool Open(Json container) {
    Json* slot = Slot();
    *slot = std::move(container);
    frames_.push_back({slot, {}});
    return true;
  }
  bool Close() {
    frames_.pop_back();
    return true;
  }

  // The pointer of the innermost open container.
  std::string ParentPath() const {
    std::string path;
    for (std::size_t i = 0; i + 1 < frames_.size(); ++i) {
      const Frame& frame = frames_[i];
      path += '/';
      path += frame.value->is_object() ? PointerToken(frame.key)
                                       : std::to_string(frame.value->size() - 1);
    }
    return path;
  }
  // The pointer of the value being read now (not yet stored).
  std::string ValuePath() const {
    if (frames_.empty()) return "";
    const Frame& top = frames_.back();
    return ParentPath() + "/" +
           (top.value->is_object() ? PointerToken(top.key) : std::to_string(top.value->size()));
  }

  Json* root_;
  std::vector<Frame> frames_;
  std::vector<std::string> repeated_key_paths_;
  std::size_t position_ = 0;
  std::string last_token_;
  std::string message_;
  std::optional<std::string> overflow_path_;
};

// "parse error at line 3, column 8: syntax error while parsing value - invalid literal; ..." ->
// the part after the position, which nlohmann counts its own way.
std::string SyntaxDetail(const std::string& what) {
  const std::size_t column = what.find("column ");
  if (column != std::string::npos) {
    const std::size_t colon = what.find(": ", column);
    if (colon != std::string::npos) return what.substr(colon + 2);
  }
  const std::size_t bracket = what.find("] ");
  return bracket == std::string::npos ? what : what.substr(bracket + 2);
}

// Where the error is: the byte index of the offending character, or of the start of the offending
// token. nlohmann's position is the number of bytes read, so it points at the last byte of the
// token it could not use; for a whole string or number (or true, false, null) read in the wrong
// place, the start of that token is the place to look. `last_token` is then that token's text when
// it is a string or number (the lexer restarts its token text at each of those).
std::size_t OffendingIndex(std::size_t position, const std::string& last_token,
                           const std::string& detail) {
  std::size_t length = 1;
  if (detail.find("unexpected string literal") != std::string::npos ||
      detail.find("unexpected number literal") != std::string::npos) {
    length = std::max<std::size_t>(last_token.size(), 1);
  } else if (detail.find("unexpected true literal") != std::string::npos ||
             detail.find("unexpected null literal") != std::string::npos) {
    length = 4;
  } else if (detail.find("unexpected false literal") != std::string::npos) {
    length = 5;
  }
  return position >= length ? position - length : 0;
}

// Lines are counted by '\n'; the column counts UTF-8 characters (what an editor shows), both
// from 1.
Error SyntaxError(std::string_view text, std::size_t position, const std::string& last_token,
                  const std::string& what, const std::string& source_name) {
  const std::string detail = SyntaxDetail(what);
  const std::size_t offending = std::min(OffendingIndex(position, last_token, detail), text.size());
  const std::string_view before = text.substr(0, offending);
  const std::size_t line =
      1 + static_cast<std::size_t>(std::count(before.begin(), before.end(), '\n'));
  const std::size_t last_newline = before.rfind('\n');
  const std::size_t line_start = last_newline == std::string_view::npos ? 0 : last_newline + 1;
  // nlohmann skips a UTF-8 byte order mark; editors do not show it, so it is not a column either.
  const bool bom = line_start == 0 && text.starts_with("\xEF\xBB\xBF") && offending >= 3;
  std::size_t column = 1;
  for (std::size_t i = bom ? 3 : line_start; i < offending; ++i) {
    if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) ++column;  // not a continuation byte
  }
  Error error;
  error.code = ErrorCode::kSyntax;
  error.file = source_name;
  error.message = "malformed JSON at line " + std::to_string(line) + ", column " +
                  std::to_string(column) + ": " + detail;
  return error;
}

std::string UnescapeToken(std::string_view token) {
  std::string out;
  out.reserve(token.size());
  for (std::size_t i = 0; i < token.size(); ++i) {
    if (token[i] == '~' && i + 1 < token.size()) {
      out += token[i + 1] == '1' ? '/' : '~';
      ++i;
    } else {
      out += token[i];
    }
  }
  return out;
}

}  // namespace

Result<JsonDocument> ReadJson(std::string_view text, const std::string& source_name) {
  JsonDocument document;
  // Each overflowing literal ends a parse; it is recorded, overwritten in a copy of the text by a 0
  // padded with spaces to the same length (so later positions, and syntax error columns, do not
  // move), and the text parsed again. A literal cannot overflow twice, so this ends.
  std::string patched(text);
  for (;;) {
    Json root;
    DomBuilder builder(&root);
    const bool parsed = Json::sax_parse(patched, &builder, nlohmann::json::input_format_t::json,
                                        /*strict=*/true, /*ignore_comments=*/false);
    if (parsed) {
      document.root = std::move(root);
      for (const std::string& path : builder.repeated_key_paths()) {
        const std::string key = UnescapeToken(path.substr(path.rfind('/') + 1));
        Error error;
        error.code = ErrorCode::kSchema;
        error.file = source_name;
        error.path = path;
        error.message =
            "key \"" + key + "\" appears more than once (expected each key at most once)";
        document.repeated_keys.push_back(std::move(error));
      }
      return document;
    }
    const std::string& token = builder.last_token();
    const std::size_t end = builder.position();
    const bool can_patch = builder.overflow_path().has_value() && !token.empty() &&
                           end <= patched.size() && end >= token.size() &&
                           patched.compare(end - token.size(), token.size(), token) == 0;
    if (!can_patch) return SyntaxError(text, end, token, builder.message(), source_name);
    document.overflow_literals[*builder.overflow_path()] = token;
    patched.replace(end - token.size(), token.size(), "0" + std::string(token.size() - 1, ' '));
  }
}

std::string PointerToken(std::string_view key) {
  std::string out;
  out.reserve(key.size());
  for (const char c : key) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

std::vector<std::size_t> DocumentPosition(const Json& root, std::string_view pointer) {
  std::vector<std::size_t> position;
  const Json* node = &root;
  std::size_t start = 0;
  while (start < pointer.size() && pointer[start] == '/') {
    const std::size_t next = std::min(pointer.find('/', start + 1), pointer.size());
    const std::string_view token = pointer.substr(start + 1, next - start - 1);
    start = next;
    if (node->is_object()) {
      const auto it = node->find(UnescapeToken(token));
      if (it == node->end()) {
        position.push_back(node->size());
        break;
      }
      position.push_back(static_cast<std::size_t>(std::distance(node->begin(), it)));
      node = &*it;
    } else if (node->is_array()) {
      std::size_t index = 0;
      const auto [rest, ec] = std::from_chars(token.data(), token.data() + token.size(), index);
      if (ec != std::errc() || rest != token.data() + token.size() || index >= node->size()) {
        position.push_back(node->size());
        break;
      }
      position.push_back(index);
      node = &(*node)[index];
    } else {
      break;
    }
  }
  return position;
}

}  // namespace tauwalk::scene
