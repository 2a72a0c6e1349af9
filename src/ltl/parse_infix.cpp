// Spot's infix syntax, read by an operator-precedence (shunting-yard) parser: the only stacks
// are explicit vectors, so deep nesting ends in a diagnostic, never in a stack overflow, and
// long `&`/`|` chains are collected into one n-ary node (linear time).

#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

#include "ltl/parse_internal.hpp"

namespace cottl::ltl::detail {

namespace {

enum class tok : std::uint8_t { end, lparen, rparen, unary, binary, constant, prop, error };

struct token {
  tok kind = tok::end;
  op oper = op::tt;        // unary/binary operator, or tt/ff for constants
  std::size_t column = 1;  // 1-based
  std::string text;        // the spelling, or the proposition's name
};

// Precedence, lowest first, as in Spot: <-> xor; ->; |; &; U R W M; unary.
int precedence(op k) {
  switch (k) {
    case op::iff:
    case op::exclusive_or: return 1;
    case op::implies: return 2;
    case op::disj: return 3;
    case op::conj: return 4;
    case op::until:
    case op::release:
    case op::weak_until:
    case op::strong_release: return 5;
    default: return 6;
  }
}

bool right_assoc(op k) { return k == op::implies || precedence(k) == 5; }

class lexer {
 public:
  lexer(std::string_view text, const name_matcher& names, std::vector<diagnostic>& diags)
      : text_(text), names_(names), diags_(diags) {}

  token next() {
    while (pos_ < text_.size() && is_space(text_[pos_])) ++pos_;
    token t;
    t.column = pos_ + 1;
    if (pos_ >= text_.size()) return t;
    if (const std::size_t n = names_.match(text_, pos_); n > 0) {
      t.kind = tok::prop;
      t.text = std::string(text_.substr(pos_, n));
      pos_ += n;
      return t;
    }
    const char c = text_[pos_];
    if (c == '"') {
      t.kind = read_quoted(text_, pos_, t.text, diags_) ? tok::prop : tok::error;
      return t;
    }
    if (is_ident_start(c)) return word(t);
    if (is_digit(c)) {
      std::size_t end = pos_;
      while (end < text_.size() && is_digit(text_[end])) ++end;
      const std::string_view num = text_.substr(pos_, end - pos_);
      pos_ = end;
      if (num == "0" || num == "1") return constant(t, num == "1", num);
      t.kind = tok::error;
      diags_.push_back({t.column, "unexpected number '" + std::string(num) +
                                      "' (only 0 and 1 are formulas; a proposition may not "
                                      "start with a digit unless quoted)"});
      return t;
    }
    struct sym {
      std::string_view spelling;
      tok kind;
      op oper;
    };
    static constexpr sym symbols[] = {
        {"<->", tok::binary, op::iff},     {"<=>", tok::binary, op::iff},
        {"->", tok::binary, op::implies},  {"=>", tok::binary, op::implies},
        {"&&", tok::binary, op::conj},     {"/\\", tok::binary, op::conj},
        {"||", tok::binary, op::disj},     {"\\/", tok::binary, op::disj},
        {"<>", tok::unary, op::eventually}, {"[]", tok::unary, op::always},
        {"&", tok::binary, op::conj},      {"|", tok::binary, op::disj},
        {"^", tok::binary, op::exclusive_or}, {"!", tok::unary, op::neg},
        {"~", tok::unary, op::neg},        {"(", tok::lparen, op::tt},
        {")", tok::rparen, op::tt},
        // The UTF-8 symbols that print(f, notation::utf8) writes.
        {"\u00AC", tok::unary, op::neg},       {"\u2227", tok::binary, op::conj},
        {"\u2228", tok::binary, op::disj},     {"\u2192", tok::binary, op::implies},
        {"\u2194", tok::binary, op::iff},      {"\u2295", tok::binary, op::exclusive_or},
        {"\u25A1", tok::unary, op::always},    {"\u25C7", tok::unary, op::eventually},
        {"\u25CB", tok::unary, op::next},      {"\u22A4", tok::constant, op::tt},
        {"\u22A5", tok::constant, op::ff},
    };
    for (const sym& s : symbols) {
      if (text_.substr(pos_).starts_with(s.spelling)) {
        t.kind = s.kind;
        t.oper = s.oper;
        t.text = std::string(s.spelling);
        pos_ += s.spelling.size();
        return t;
      }
    }
    t.kind = tok::error;
    const auto u = static_cast<unsigned char>(c);
    std::string shown = (u >= 0x20 && u < 0x7F) ? std::string(1, c) : "\\x" + hex(u);
    diags_.push_back({t.column, "unexpected character '" + shown + "'"});
    ++pos_;
    return t;
  }

  [[nodiscard]] std::size_t position() const noexcept { return pos_; }

 private:
  static std::string hex(unsigned char u) {
    static constexpr char digits[] = "0123456789ABCDEF";
    return {digits[u >> 4], digits[u & 15]};
  }

  token constant(token& t, bool value, std::string_view spelling) {
    t.kind = tok::constant;
    t.oper = value ? op::tt : op::ff;
    t.text = std::string(spelling);
    return t;
  }

  // An identifier: a keyword, an operator letter, Spot's F/G/X prefix rule, or a proposition.
  token word(token& t) {
    // Spot's rule: `GFa` is G(F(a)); the rest of the word is lexed again. Decided on the first
    // two characters so that a long `XXXX...a` stays linear.
    const char c = text_[pos_];
    if ((c == 'F' || c == 'G' || c == 'X') && pos_ + 1 < text_.size() &&
        is_ident_char(text_[pos_ + 1])) {
      t.kind = tok::unary;
      t.oper = c == 'F' ? op::eventually : c == 'G' ? op::always : op::next;
      t.text = std::string(1, c);
      pos_ += 1;
      return t;
    }
    std::size_t end = pos_;
    while (end < text_.size() && is_ident_char(text_[end])) ++end;
    const std::string_view w = text_.substr(pos_, end - pos_);
    if (w == "true" || w == "false") {
      pos_ = end;
      return constant(t, w == "true", w);
    }
    struct kw {
      std::string_view spelling;
      tok kind;
      op oper;
    };
    static constexpr kw keywords[] = {
        {"xor", tok::binary, op::exclusive_or}, {"U", tok::binary, op::until},
        {"R", tok::binary, op::release},        {"V", tok::binary, op::release},
        {"W", tok::binary, op::weak_until},     {"M", tok::binary, op::strong_release},
        {"X", tok::unary, op::next},            {"F", tok::unary, op::eventually},
        {"G", tok::unary, op::always},
    };
    for (const kw& k : keywords) {
      if (w == k.spelling) {
        t.kind = k.kind;
        t.oper = k.oper;
        t.text = std::string(w);
        pos_ = end;
        return t;
      }
    }
    t.kind = tok::prop;
    t.text = std::string(w);
    pos_ = end;
    return t;
  }

  std::string_view text_;
  const name_matcher& names_;
  std::vector<diagnostic>& diags_;
  std::size_t pos_ = 0;
};

std::string describe(const token& t) {
  switch (t.kind) {
    case tok::end: return "the end of the formula";
    case tok::prop: return "proposition '" + t.text + "'";
    default: return "'" + t.text + "'";
  }
}

// An operand on the stack; `&`/`|` chains stay open as a list until something else uses them.
struct operand {
  formula value;
  op open = op::tt;  // conj/disj while `parts` collects a chain
  std::vector<formula> parts;
};

struct pending {
  tok kind;  // unary, binary or lparen
  op oper;
  std::size_t column;
};

class parser {
 public:
  parser(std::string_view text, const parse_options& options)
      : names_(options.propositions), lex_(text, names_, diags_), text_(text),
        max_depth_(options.max_depth) {}

  parse_result run() {
    parse_result r;
    r.used = syntax::infix;
    if (std::optional<formula> f = parse(); f && diags_.empty()) {
      r.value = *f;
      return r;
    }
    add_secondary_diagnostics();
    r.diagnostics = std::move(diags_);
    return r;
  }

 private:
  bool error(std::size_t column, std::string message) {
    diags_.push_back({column, std::move(message)});
    return false;
  }

  bool deep(const formula& f, std::size_t column) {
    if (f.depth() <= max_depth_) return false;
    error(column, "formula nested deeper than " + std::to_string(max_depth_) + " levels");
    return true;
  }

  bool close(operand& o, std::size_t column) {
    if (o.open != op::tt) {
      if (o.parts.size() > 64) {  // long chains repeat operands: drop them before the sort
        std::unordered_set<formula> seen;
        std::erase_if(o.parts, [&](formula f) { return !seen.insert(f).second; });
      }
      o.value = formula::nary(o.open, std::move(o.parts));
      o.open = op::tt;
      o.parts.clear();
      if (deep(o.value, column)) return false;
    }
    return true;
  }

  // Applies the operator on top of the stack to the operands on top of theirs.
  bool reduce() {
    const pending p = ops_.back();
    ops_.pop_back();
    if (p.kind == tok::unary) {
      operand& o = values_.back();
      if (!close(o, p.column)) return false;
      o.value = formula::unary(p.oper, o.value);
      return !deep(o.value, p.column);
    }
    operand rhs = std::move(values_.back());
    values_.pop_back();
    operand& lhs = values_.back();
    if (!close(rhs, p.column)) return false;
    if (p.oper == op::conj || p.oper == op::disj) {
      if (lhs.open != p.oper) {
        if (!close(lhs, p.column)) return false;
        lhs.open = p.oper;
        lhs.parts.push_back(lhs.value);
      }
      lhs.parts.push_back(rhs.value);
      return true;
    }
    if (!close(lhs, p.column)) return false;
    lhs.value = formula::binary(p.oper, lhs.value, rhs.value);
    return !deep(lhs.value, p.column);
  }

  bool push(pending p) {
    if (ops_.size() >= max_depth_) {
      return error(p.column, "formula nested deeper than " + std::to_string(max_depth_) +
                                 " levels (too many open parentheses or pending operators)");
    }
    ops_.push_back(p);
    return true;
  }

  std::optional<formula> parse() {
    bool expect_operand = true;
    token last;  // the previous token, for messages
    for (;;) {
      token t = lex_.next();
      if (t.kind == tok::error) return std::nullopt;
      if (expect_operand) {
        switch (t.kind) {
          case tok::unary:
          case tok::lparen:
            if (!push({t.kind, t.oper, t.column})) return std::nullopt;
            break;
          case tok::constant:
            values_.push_back({t.oper == op::tt ? formula::tt() : formula::ff(), op::tt, {}});
            expect_operand = false;
            break;
          case tok::prop:
            values_.push_back({formula::ap(t.text), op::tt, {}});
            expect_operand = false;
            break;
          case tok::end:
            if (last.kind == tok::end) {
              error(t.column, "empty formula");
            } else if (last.kind == tok::lparen) {
              error(last.column, "unclosed '(' (the formula ends after it)");
            } else {
              error(last.column, "operator " + describe(last) + " is missing its operand");
            }
            return std::nullopt;
          case tok::rparen:
            if (last.kind == tok::lparen) {
              error(last.column, "empty parentheses '()'");
            } else if (last.kind == tok::end) {
              error(t.column, "unmatched ')'");
            } else {
              error(last.column, "operator " + describe(last) + " is missing its operand");
            }
            return std::nullopt;
          default:
            error(t.column, "expected a formula, found " + describe(t));
            return std::nullopt;
        }
      } else {
        switch (t.kind) {
          case tok::binary: {
            const int p = precedence(t.oper);
            while (!ops_.empty() && ops_.back().kind != tok::lparen) {
              const int q = precedence(ops_.back().oper);
              if (q < p || (q == p && right_assoc(t.oper))) break;
              if (!reduce()) return std::nullopt;
            }
            if (!push({t.kind, t.oper, t.column})) return std::nullopt;
            expect_operand = true;
            break;
          }
          case tok::rparen:
            while (!ops_.empty() && ops_.back().kind != tok::lparen) {
              if (!reduce()) return std::nullopt;
            }
            if (ops_.empty()) {
              error(t.column, "unmatched ')'");
              return std::nullopt;
            }
            ops_.pop_back();
            break;
          case tok::end:
            while (!ops_.empty()) {
              if (ops_.back().kind == tok::lparen) {
                error(ops_.back().column, "unclosed '(' (missing ')')");
                return std::nullopt;
              }
              if (!reduce()) return std::nullopt;
            }
            if (!close(values_.back(), t.column)) return std::nullopt;
            return values_.back().value;
          default:
            error(t.column, "expected an operator or ')' after " + describe(last) + ", found " +
                                describe(t));
            return std::nullopt;
        }
      }
      last = std::move(t);
    }
  }

  // After the first error: other lexical problems and unbalanced parentheses further on.
  void add_secondary_diagnostics() {
    if (diags_.empty()) return;
    const std::size_t first = diags_.front().column;
    std::vector<diagnostic> extra;
    std::vector<std::size_t> open;
    std::size_t unmatched_close = 0;
    lexer scan(text_, names_, extra);
    for (token t = scan.next(); t.kind != tok::end; t = scan.next()) {
      if (t.kind == tok::lparen) open.push_back(t.column);
      if (t.kind == tok::rparen) {
        if (open.empty()) {
          if (unmatched_close == 0) unmatched_close = t.column;
        } else {
          open.pop_back();
        }
      }
      if (extra.size() > 16) break;
    }
    if (unmatched_close != 0) extra.push_back({unmatched_close, "unmatched ')'"});
    if (!open.empty()) extra.push_back({open.back(), "unclosed '(' (missing ')')"});
    for (diagnostic& d : extra) {
      if (d.column <= first) continue;
      bool seen = false;
      for (const diagnostic& e : diags_) seen = seen || (e.column == d.column);
      if (!seen) diags_.push_back(std::move(d));
    }
    std::stable_sort(diags_.begin(), diags_.end(),
                     [](const diagnostic& a, const diagnostic& b) { return a.column < b.column; });
  }

  std::vector<diagnostic> diags_;
  name_matcher names_;
  lexer lex_;
  std::string_view text_;
  std::size_t max_depth_;
  std::vector<operand> values_;
  std::vector<pending> ops_;
};

}  // namespace

parse_result parse_infix(std::string_view text, const parse_options& options) {
  parser p(text, options);
  return p.run();
}

}  // namespace cottl::ltl::detail
