#pragma once
// Input helpers shared by the subcommands: reading `-F FILE` line by line with line numbers.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "cottl/base/error.hpp"

namespace cottl::cli {

struct input_line {
  std::size_t number = 0;  ///< 1-based
  std::string text;        ///< without the line ending (\n or \r\n)
};

/// Reads every line of `path` ("-" is standard input). Blank lines are kept so that numbers
/// match the file; callers decide whether to skip them. Errors name the file.
[[nodiscard]] result<std::vector<input_line>> read_lines(const std::string& path);

/// The instruction part of a dataset line "instruction;gold" (the whole line if it has no ';').
[[nodiscard]] std::string_view instruction_part(std::string_view line);

}  // namespace cottl::cli
