#pragma once
// Assertions for bugs: a broken invariant aborts with the place and a message.

#include <cstdlib>

namespace cottl::detail {
[[noreturn]] void assertion_failed(const char* condition, const char* message, const char* file,
                                   int line) noexcept;
}  // namespace cottl::detail

/// Aborts with a message when `cond` is false; for invariants, never for user input.
#define COTTL_ASSERT(cond, message)                                                 \
  do {                                                                              \
    if (!(cond)) ::cottl::detail::assertion_failed(#cond, message, __FILE__, __LINE__); \
  } while (0)
