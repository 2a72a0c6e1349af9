#include "cottl/eval/dataset.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "cottl/base/text.hpp"

namespace cottl::eval {

const char* to_string(line_status s) noexcept {
  switch (s) {
    case line_status::usable: return "usable";
    case line_status::malformed: return "malformed";
    case line_status::gold_unparseable: return "gold_unparseable";
  }
  return "?";
}

std::size_t dataset::count(line_status s) const noexcept {
  std::size_t n = 0;
  for (const auto& it : items) n += it.status == s ? 1 : 0;
  return n;
}

std::uint64_t fnv1a64(std::string_view bytes) noexcept {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

std::string hash_hex(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

result<dataset> parse_dataset(std::string_view text, std::string_view name,
                              const ltl::parse_options& gold_syntax, std::size_t limit) {
  dataset d;
  d.name = std::string(name);
  d.hash = fnv1a64(text);
  std::size_t number = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (trim(line).empty()) continue;
    std::size_t bad = 0;
    if (!valid_utf8(line, &bad)) {
      return fail(errc::invalid_input, "invalid UTF-8 at byte " + std::to_string(bad + 1),
                  std::string(name) + ":" + std::to_string(number));
    }
    if (limit != 0 && d.items.size() >= limit) break;
    dataset_item item;
    item.line = number;
    const std::size_t at = line.rfind(';');
    if (at == std::string_view::npos) {
      item.status = line_status::malformed;
      item.instruction = std::string(trim(line));
      item.problem = "no ';' between instruction and gold formula";
      d.items.push_back(std::move(item));
      continue;
    }
    item.instruction = std::string(trim(line.substr(0, at)));
    item.gold_text = std::string(trim(line.substr(at + 1)));
    if (item.instruction.empty() || item.gold_text.empty()) {
      item.status = line_status::malformed;
      item.problem = item.instruction.empty() ? "empty instruction" : "empty gold formula";
      d.items.push_back(std::move(item));
      continue;
    }
    ltl::parse_result parsed = ltl::parse(item.gold_text, gold_syntax);
    if (!parsed) {
      item.status = line_status::gold_unparseable;
      if (parsed.diagnostics.empty()) {
        item.problem = "gold formula does not parse";
      } else {
        const auto& diag = parsed.diagnostics.front();
        item.problem = "column " + std::to_string(diag.column) + ": " + diag.message;
      }
    } else {
      item.gold = parsed.value;
    }
    d.items.push_back(std::move(item));
  }
  return d;
}

result<dataset> load_dataset(const std::filesystem::path& path,
                             const ltl::parse_options& gold_syntax, std::size_t limit) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail(errc::io, "cannot open dataset", path.string());
  std::ostringstream buf;
  buf << in.rdbuf();
  if (in.bad()) return fail(errc::io, "read error", path.string());
  COTTL_ASSIGN_OR_RETURN(dataset d, parse_dataset(buf.str(), path.string(), gold_syntax, limit));
  d.name = path.stem().string();
  d.path = path.string();
  return d;
}

}  // namespace cottl::eval
