#include "common_input.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>

namespace cottl::cli {

result<std::vector<input_line>> read_lines(const std::string& path) {
  std::ifstream file;
  std::istream* in = &std::cin;
  if (path != "-") {
    file.open(path, std::ios::binary);
    if (!file) return fail(errc::io, std::string("cannot open: ") + std::strerror(errno), path);
    in = &file;
  }
  std::vector<input_line> lines;
  std::string text;
  std::size_t number = 0;
  while (std::getline(*in, text)) {
    ++number;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    lines.push_back({number, std::move(text)});
  }
  if (in->bad()) return fail(errc::io, "read error", path);
  return lines;
}

std::string_view instruction_part(std::string_view line) {
  const std::size_t at = line.rfind(';');
  return at == std::string_view::npos ? line : line.substr(0, at);
}

}  // namespace cottl::cli
