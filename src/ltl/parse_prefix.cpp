// Prefix (Polish) notation, as the CleanUp and pick-and-place datasets write it:
// `F & B F C`, `G & U S ! A F A`. Read with an explicit stack of open operators.

#include <cstdio>
#include <string>
#include <vector>

#include "ltl/parse_internal.hpp"

namespace cottl::ltl::detail {

namespace {

struct frame {
  op oper;
  std::size_t arity;
  std::size_t column;
  std::string spelling;
  std::vector<formula> operands;
};

struct keyword {
  std::string_view spelling;
  op oper;
  std::size_t arity;  // 0 for constants
};

constexpr keyword keywords[] = {
    {"!", op::neg, 1},           {"~", op::neg, 1},
    {"X", op::next, 1},          {"F", op::eventually, 1},
    {"<>", op::eventually, 1},   {"G", op::always, 1},
    {"[]", op::always, 1},       {"&", op::conj, 2},
    {"&&", op::conj, 2},         {"/\\", op::conj, 2},
    {"|", op::disj, 2},          {"||", op::disj, 2},
    {"\\/", op::disj, 2},        {"->", op::implies, 2},
    {"=>", op::implies, 2},      {"<->", op::iff, 2},
    {"<=>", op::iff, 2},         {"xor", op::exclusive_or, 2},
    {"^", op::exclusive_or, 2},  {"U", op::until, 2},
    {"R", op::release, 2},       {"V", op::release, 2},
    {"W", op::weak_until, 2},    {"M", op::strong_release, 2},
    {"true", op::tt, 0},         {"1", op::tt, 0},
    {"false", op::ff, 0},        {"0", op::ff, 0},
};

bool is_symbol_char(char c) {
  return c == '!' || c == '~' || c == '&' || c == '|' || c == '-' || c == '<' || c == '>' ||
         c == '=' || c == '^' || c == '/' || c == '\\' || c == '[' || c == ']';
}

class parser {
 public:
  parser(std::string_view text, const parse_options& options)
      : text_(text), names_(options.propositions), max_depth_(options.max_depth) {}

  parse_result run() {
    parse_result r;
    r.used = syntax::prefix;
    formula f = parse();
    if (f.valid() && diags_.empty()) {
      r.value = f;
    } else {
      r.diagnostics = std::move(diags_);
    }
    return r;
  }

 private:
  void error(std::size_t column, std::string message) {
    diags_.push_back({column, std::move(message)});
  }

  // Attaches a finished operand to the open operators, closing every one that is complete.
  bool attach(formula f, std::size_t column) {
    for (;;) {
      if (stack_.empty()) {
        if (done_.valid()) {
          error(column, "unexpected operand after a complete formula (missing operator?)");
          return false;
        }
        done_ = f;
        return true;
      }
      frame& top = stack_.back();
      top.operands.push_back(f);
      if (top.operands.size() < top.arity) return true;
      f = top.arity == 1 ? formula::unary(top.oper, top.operands[0])
                         : formula::binary(top.oper, top.operands[0], top.operands[1]);
      if (f.depth() > max_depth_) {
        error(top.column, "formula nested deeper than " + std::to_string(max_depth_) + " levels");
        return false;
      }
      column = top.column;
      stack_.pop_back();
    }
  }

  formula parse() {
    std::size_t pos = 0;
    for (;;) {
      while (pos < text_.size() && is_space(text_[pos])) ++pos;
      if (pos >= text_.size()) break;
      const std::size_t column = pos + 1;
      if (done_.valid()) {
        error(column, "unexpected text after a complete formula (missing operator?)");
        return {};
      }
      if (const std::size_t n = names_.match(text_, pos); n > 0) {
        if (!attach(formula::ap(text_.substr(pos, n)), column)) return {};
        pos += n;
        continue;
      }
      const char c = text_[pos];
      if (c == '"') {
        std::string name;
        if (!read_quoted(text_, pos, name, diags_)) return {};
        if (!attach(formula::ap(name), column)) return {};
        continue;
      }
      if (c == '(' || c == ')') {
        error(column, std::string("unexpected '") + c +
                          "' (prefix notation has no parentheses)");
        return {};
      }
      std::size_t end = pos;
      if (is_ident_char(c)) {
        while (end < text_.size() && is_ident_char(text_[end])) ++end;
      } else if (is_symbol_char(c)) {
        while (end < text_.size() && is_symbol_char(text_[end])) ++end;
      } else {
        const auto u = static_cast<unsigned char>(c);
        char shown[8];
        std::snprintf(shown, sizeof shown, (u >= 0x20 && u < 0x7F) ? "%c" : "\\x%02X", u);
        error(column, std::string("unexpected character '") + shown + "'");
        return {};
      }
      const std::string_view word = text_.substr(pos, end - pos);
      pos = end;
      const keyword* k = nullptr;
      for (const keyword& kw : keywords) {
        if (kw.spelling == word) k = &kw;
      }
      if (k == nullptr && (is_ident_start(word.front()))) {
        if (!attach(formula::ap(word), column)) return {};
        continue;
      }
      if (k == nullptr) {
        error(column, "unknown token '" + std::string(word) + "'");
        return {};
      }
      if (k->arity == 0) {
        if (!attach(k->oper == op::tt ? formula::tt() : formula::ff(), column)) return {};
        continue;
      }
      if (stack_.size() >= max_depth_) {
        error(column, "formula nested deeper than " + std::to_string(max_depth_) + " levels");
        return {};
      }
      stack_.push_back({k->oper, k->arity, column, std::string(word), {}});
    }
    if (!stack_.empty()) {
      const frame& top = stack_.back();
      const std::size_t missing = top.arity - top.operands.size();
      error(top.column, "operator '" + top.spelling + "' is missing " +
                            (missing == 1 ? std::string("an operand") : "its operands"));
      return {};
    }
    if (!done_.valid()) error(1, "empty formula");
    return done_;
  }

  std::string_view text_;
  name_matcher names_;
  std::size_t max_depth_;
  std::vector<frame> stack_;
  formula done_;
  std::vector<diagnostic> diags_;
};

}  // namespace

parse_result parse_prefix(std::string_view text, const parse_options& options) {
  parser p(text, options);
  return p.run();
}

}  // namespace cottl::ltl::detail
