#pragma once
// Small text utilities shared by parsers and the command line.

#include <string>
#include <string_view>
#include <vector>

namespace cottl {

/// Splits on a separator character; keeps empty fields.
[[nodiscard]] std::vector<std::string_view> split(std::string_view text, char separator);

/// Removes leading and trailing ASCII white space.
[[nodiscard]] std::string_view trim(std::string_view text) noexcept;

/// True when `text` is well-formed UTF-8; on failure `bad_offset` gets the first bad byte.
[[nodiscard]] bool valid_utf8(std::string_view text, std::size_t* bad_offset = nullptr) noexcept;

/// A JSON-safe, printable rendering of a possibly binary string for error messages
/// (non-printable and non-UTF-8 bytes as \xNN), cut to `max_length` characters.
[[nodiscard]] std::string printable(std::string_view text, std::size_t max_length = 80);

}  // namespace cottl
