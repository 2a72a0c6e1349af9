#pragma once
// Pieces shared by the infix and prefix parsers: character classes, the longest-match
// recogniser of caller-given proposition names, and the two parser entry points.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "cottl/ltl/parse.hpp"

namespace cottl::ltl::detail {

inline bool is_space(char c) noexcept {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}
inline bool is_alpha(char c) noexcept {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}
inline bool is_digit(char c) noexcept { return c >= '0' && c <= '9'; }
/// Characters of an unquoted proposition name (after the first, which is a letter or `_`).
inline bool is_ident_char(char c) noexcept { return is_alpha(c) || is_digit(c) || c == '_'; }
inline bool is_ident_start(char c) noexcept { return is_alpha(c) || c == '_'; }

/// Recognises caller-given proposition names at a position, longest name first. A match must
/// end at a word boundary: a name ending in a letter, digit or `_` may not be followed by one.
class name_matcher {
 public:
  explicit name_matcher(const std::vector<std::string>& names);
  /// Length of the longest known name that starts at `pos` of `text` (0 when none).
  [[nodiscard]] std::size_t match(std::string_view text, std::size_t pos) const noexcept;
  [[nodiscard]] bool empty() const noexcept { return names_.empty(); }

 private:
  std::vector<std::string> names_;  // longest first
};

/// A diagnostic for the first invalid UTF-8 byte, if any.
[[nodiscard]] bool check_utf8(std::string_view text, std::vector<diagnostic>& out);

/// Reads a double-quoted name starting at text[pos] == '"'. On success returns true, stores the
/// name and moves `pos` past the closing quote; `\"` and `\\` are escapes.
[[nodiscard]] bool read_quoted(std::string_view text, std::size_t& pos, std::string& name,
                               std::vector<diagnostic>& out);

/// Quotes a name for the parsers: `"..."` with `"` and `\` escaped.
[[nodiscard]] std::string quote(std::string_view name);

[[nodiscard]] parse_result parse_infix(std::string_view text, const parse_options& options);
[[nodiscard]] parse_result parse_prefix(std::string_view text, const parse_options& options);

}  // namespace cottl::ltl::detail
