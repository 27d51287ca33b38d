// Broken invariants (programming errors, not bad input) go through TAUWALK_ASSERT. The default
// handler aborts; an embedding application can install its own (log and break, throw in tests,
// ...).
#pragma once

namespace tauwalk {

using AssertHandler = void (*)(const char* condition, const char* file, int line);

// Installs `handler` and returns the previous one. nullptr restores the default (abort).
AssertHandler SetAssertHandler(AssertHandler handler);

[[noreturn]] void AssertFailed(const char* condition, const char* file, int line);

}  // namespace tauwalk

#define TAUWALK_ASSERT(condition)                              \
  do {                                                         \
    if (!(condition)) {                                        \
      ::tauwalk::AssertFailed(#condition, __FILE__, __LINE__); \
    }                                                          \
  } while (false)
