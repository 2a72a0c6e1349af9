#pragma once
// Error values for expected failures (bad input, I/O, network, a model's nonsense), and the
// macros that propagate them. Bugs abort through COTTL_ASSERT instead (see assert.hpp).

#include <string>
#include <utility>

#include <tl/expected.hpp>

namespace cottl {

/// What kind of failure an error is; the CLI maps every code to exit status 2.
enum class errc : unsigned char {
  invalid_input,   ///< malformed user input: a formula, a file line, an option value
  parse,           ///< a parser rejected its input (see `where` for the column)
  io,              ///< a file could not be read or written
  not_found,       ///< a named thing (domain, file, proposition) does not exist
  limit_exceeded,  ///< a state, size or depth bound was reached
  timeout,         ///< a time bound was reached
  network,         ///< a transport failure talking to a server
  model,           ///< a language model answered with something unusable
  unsupported,     ///< a valid request that this build cannot serve
  internal,        ///< a failure that is neither the user's nor the environment's
};

/// A short stable name for an error code ("parse", "io", ...).
[[nodiscard]] const char* to_string(errc code) noexcept;

/// An expected failure: what went wrong, and where (a file:line, a column, a URL).
struct error {
  errc code = errc::internal;
  std::string message;
  std::string where;

  /// "where: message", or the message alone when there is no place.
  [[nodiscard]] std::string what() const;
};

/// The value-or-error type of every fallible public function.
template <class T>
using result = tl::expected<T, error>;

/// Builds the unexpected branch of a `result`.
[[nodiscard]] inline tl::unexpected<error> fail(errc code, std::string message,
                                                std::string where = {}) {
  return tl::unexpected<error>(error{code, std::move(message), std::move(where)});
}

}  // namespace cottl

#define COTTL_CONCAT_INNER_(a, b) a##b
#define COTTL_CONCAT_(a, b) COTTL_CONCAT_INNER_(a, b)

/// Returns the error of a failed `result` expression from the enclosing function.
#define COTTL_RETURN_IF_ERROR(expr)                                   \
  do {                                                                \
    auto&& cottl_r_ = (expr);                                         \
    if (!cottl_r_) return ::tl::unexpected(std::move(cottl_r_).error()); \
  } while (0)

/// `COTTL_ASSIGN_OR_RETURN(auto x, f());` binds the value of `f()` or returns its error.
#define COTTL_ASSIGN_OR_RETURN(lhs, expr) \
  COTTL_ASSIGN_OR_RETURN_IMPL_(COTTL_CONCAT_(cottl_r_, __LINE__), lhs, expr)
#define COTTL_ASSIGN_OR_RETURN_IMPL_(tmp, lhs, expr)              \
  auto tmp = (expr);                                              \
  if (!tmp) return ::tl::unexpected(std::move(tmp).error());      \
  lhs = std::move(*tmp)
