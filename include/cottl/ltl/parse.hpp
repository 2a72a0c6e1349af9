#pragma once
// Parsers for LTL: Spot's infix syntax and the prefix (Polish) notation of the CleanUp and
// pick-and-place datasets. They never print: every problem comes back as a diagnostic.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "cottl/base/error.hpp"
#include "cottl/ltl/formula.hpp"

namespace cottl::ltl {

enum class syntax : std::uint8_t {
  infix,      ///< Spot's syntax: `F (a & X b)`, `GFa`, `"Elm St" U b`
  prefix,     ///< Polish notation: `F & B F C`, `G & U S ! A F A`
  automatic,  ///< infix first, then prefix
};

/// One problem found in the input, with its 1-based column (in bytes).
struct diagnostic {
  std::size_t column = 1;
  std::string message;
};

struct parse_options {
  syntax notation = syntax::infix;
  /// Known proposition names. When given, these win over operator letters (`R`, `X`, `F` may be
  /// propositions) and may contain spaces or apostrophes (`Joe's Diner`), written unquoted.
  std::vector<std::string> propositions;
  /// Deepest nesting accepted before a clear error (guards the stack).
  std::size_t max_depth = 2000;
};

struct parse_result {
  formula value;                        ///< null when parsing failed
  std::vector<diagnostic> diagnostics;  ///< every problem found, in column order
  syntax used = syntax::infix;          ///< with `automatic`: the syntax that succeeded
  explicit operator bool() const noexcept { return value.valid(); }
};

/// Parses one formula. Never throws on bad input, never prints.
[[nodiscard]] parse_result parse(std::string_view text, const parse_options& options = {});

/// `parse`, with the first diagnostic as an `errc::parse` error whose `where` is
/// "column N" (so callers can propagate it with COTTL_ASSIGN_OR_RETURN).
[[nodiscard]] result<formula> parse_formula(std::string_view text,
                                            const parse_options& options = {});

/// "infix", "prefix" or "auto" to a syntax; nullopt-like failure as errc::invalid_input.
[[nodiscard]] result<syntax> syntax_from_string(std::string_view name);

}  // namespace cottl::ltl
