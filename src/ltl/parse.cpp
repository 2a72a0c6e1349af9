// Parser dispatch and the helpers the two notations share.

#include "cottl/ltl/parse.hpp"

#include <algorithm>
#include <cstdio>

#include "cottl/base/text.hpp"
#include "ltl/parse_internal.hpp"

namespace cottl::ltl {

namespace detail {

name_matcher::name_matcher(const std::vector<std::string>& names) {
  for (const std::string& n : names) {
    if (!n.empty()) names_.push_back(n);
  }
  std::sort(names_.begin(), names_.end(), [](const std::string& a, const std::string& b) {
    return a.size() != b.size() ? a.size() > b.size() : a < b;
  });
  names_.erase(std::unique(names_.begin(), names_.end()), names_.end());
}

std::size_t name_matcher::match(std::string_view text, std::size_t pos) const noexcept {
  const std::string_view rest = text.substr(pos);
  for (const std::string& n : names_) {
    if (!rest.starts_with(n)) continue;
    const std::size_t end = pos + n.size();
    if (is_ident_char(n.back()) && end < text.size() && is_ident_char(text[end])) continue;
    return n.size();
  }
  return 0;
}

bool check_utf8(std::string_view text, std::vector<diagnostic>& out) {
  std::size_t bad = 0;
  if (valid_utf8(text, &bad)) return true;
  char buf[96];
  std::snprintf(buf, sizeof buf, "invalid UTF-8 byte 0x%02X",
                static_cast<unsigned>(static_cast<unsigned char>(text[bad])));
  out.push_back({bad + 1, buf});
  return false;
}

bool read_quoted(std::string_view text, std::size_t& pos, std::string& name,
                 std::vector<diagnostic>& out) {
  const std::size_t start = pos;
  name.clear();
  std::size_t i = pos + 1;
  while (i < text.size() && text[i] != '"') {
    if (text[i] == '\\' && i + 1 < text.size() && (text[i + 1] == '"' || text[i + 1] == '\\')) {
      ++i;
    }
    name += text[i];
    ++i;
  }
  if (i >= text.size()) {
    out.push_back({start + 1, "unterminated quoted proposition (missing closing \")"});
    pos = text.size();
    return false;
  }
  pos = i + 1;
  if (name.empty()) {
    out.push_back({start + 1, "empty quoted proposition \"\""});
    return false;
  }
  return true;
}

std::string quote(std::string_view name) {
  std::string out = "\"";
  for (const char c : name) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  out += '"';
  return out;
}

}  // namespace detail

namespace {

std::size_t first_column(const parse_result& r) {
  return r.diagnostics.empty() ? 0 : r.diagnostics.front().column;
}

}  // namespace

parse_result parse(std::string_view text, const parse_options& options) {
  parse_result r;
  r.used = options.notation == syntax::prefix ? syntax::prefix : syntax::infix;
  if (!detail::check_utf8(text, r.diagnostics)) return r;
  if (trim(text).empty()) {
    r.diagnostics.push_back({1, "empty formula"});
    return r;
  }
  switch (options.notation) {
    case syntax::infix: return detail::parse_infix(text, options);
    case syntax::prefix: return detail::parse_prefix(text, options);
    case syntax::automatic: break;
  }
  parse_result infix = detail::parse_infix(text, options);
  if (infix) return infix;
  parse_result prefix = detail::parse_prefix(text, options);
  if (prefix) return prefix;
  // Both failed: report the reading that got further, infix on a tie.
  return first_column(prefix) > first_column(infix) ? prefix : infix;
}

result<formula> parse_formula(std::string_view text, const parse_options& options) {
  parse_result r = parse(text, options);
  if (r) return r.value;
  const diagnostic d = r.diagnostics.empty() ? diagnostic{1, "cannot parse"} : r.diagnostics.front();
  return fail(errc::parse, d.message, "column " + std::to_string(d.column));
}

result<syntax> syntax_from_string(std::string_view name) {
  if (name == "infix") return syntax::infix;
  if (name == "prefix") return syntax::prefix;
  if (name == "auto" || name == "automatic") return syntax::automatic;
  return fail(errc::invalid_input,
              "unknown syntax '" + printable(name) + "' (expected infix, prefix or auto)");
}

}  // namespace cottl::ltl
