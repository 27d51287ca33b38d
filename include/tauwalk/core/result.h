// Errors as values: the library never throws across its API, never prints and never exits.
#pragma once

#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "tauwalk/core/assert.h"

namespace tauwalk {

enum class ErrorCode {
  kIo,            // a file could not be read or written
  kSyntax,        // the text is not well-formed (JSON, XML)
  kSchema,        // a key is unknown, missing or of the wrong type
  kInvalidValue,  // a value is out of range, not finite, or repeats an id
  kInvalidScene,  // the values are fine one by one but the scene is not (start inside a box)
  kUnsupported,   // well-formed input the reader does not handle
};

// One thing wrong, and where. `file` and `path` may be empty when they do not apply.
struct Error {
  ErrorCode code = ErrorCode::kInvalidValue;
  std::string file;     // the input file, as the user named it
  std::string path;     // JSON pointer (RFC 6901) into the file, e.g. "/obstacles/3/height"
  std::string message;  // what was expected and what was found

  // "street.json: /obstacles/3/height: expected a number > 0, got -0.2"
  std::string ToString() const;
};

// A value, or one or more errors (validation reports every problem it finds, not just the first).
template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : state_(std::move(value)) {}  // NOLINT(google-explicit-constructor)
  Result(Error error) : state_(std::vector<Error>{std::move(error)}) {}  // NOLINT
  Result(std::vector<Error> errors) : state_(std::move(errors)) {        // NOLINT
    TAUWALK_ASSERT(!std::get<std::vector<Error>>(state_).empty());
  }

  bool ok() const { return std::holds_alternative<T>(state_); }
  explicit operator bool() const { return ok(); }

  const T& value() const& {
    TAUWALK_ASSERT(ok());
    return std::get<T>(state_);
  }
  T& value() & {
    TAUWALK_ASSERT(ok());
    return std::get<T>(state_);
  }
  T&& value() && {
    TAUWALK_ASSERT(ok());
    return std::get<T>(std::move(state_));
  }
  const T* operator->() const { return &value(); }
  T* operator->() { return &value(); }

  const std::vector<Error>& errors() const {
    TAUWALK_ASSERT(!ok());
    return std::get<std::vector<Error>>(state_);
  }

 private:
  std::variant<T, std::vector<Error>> state_;
};

// A result with no value: ok, or the errors.
class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(Error error) : errors_{std::move(error)} {}                 // NOLINT
  Status(std::vector<Error> errors) : errors_(std::move(errors)) {}  // NOLINT
  bool ok() const { return errors_.empty(); }
  explicit operator bool() const { return ok(); }
  const std::vector<Error>& errors() const { return errors_; }

 private:
  std::vector<Error> errors_;
};

}  // namespace tauwalk
