#include "tauwalk/core/assert.h"

#include <atomic>
#include <cstdlib>

namespace tauwalk {
namespace {

std::atomic<AssertHandler> g_handler{nullptr};

}  // namespace

AssertHandler SetAssertHandler(AssertHandler handler) { return g_handler.exchange(handler); }

void AssertFailed(const char* condition, const char* file, int line) {
  if (AssertHandler handler = g_handler.load()) {
    handler(condition, file, line);
  }
  // The default, and what happens if a handler returns: a broken invariant must not run on.
  std::abort();
}

}  // namespace tauwalk
