// The printers. spot, utf8 and latex share one minimal-parentheses infix writer that differs
// only in its symbols; spaced follows the drone dataset; prefix is Polish notation.

#include "cottl/ltl/print.hpp"

#include <algorithm>

#include "cottl/base/assert.hpp"
#include "cottl/base/text.hpp"
#include "cottl/ltl/parse.hpp"
#include "ltl/parse_internal.hpp"

namespace cottl::ltl {

namespace {

// Binding strength, lowest first, as the infix parser reads it.
int precedence(formula f) {
  switch (f.kind()) {
    case op::iff:
    case op::exclusive_or: return 1;
    case op::implies: return 2;
    case op::disj: return 3;
    case op::conj: return 4;
    case op::until:
    case op::release:
    case op::weak_until:
    case op::strong_release: return 5;
    case op::neg:
    case op::next:
    case op::eventually:
    case op::always: return 6;
    default: return 7;
  }
}

bool right_assoc(op k) {
  return k == op::implies || k == op::until || k == op::release || k == op::weak_until ||
         k == op::strong_release;
}

// Whether operand i of the binary or n-ary `f` needs parentheses. Minimal for & | U R W M;
// an operand of -> <-> xor that is itself binary is always parenthesised, so the text means
// the same whatever precedence a reader gives to these three (Spot's grammar and others differ).
bool needs_parens(formula f, std::size_t i) {
  const int p = precedence(f);
  const int q = precedence(f[i]);
  if (q >= 6) return false;
  if (p <= 2) return true;
  if (q != p) return q < p;
  const bool left_side = i + 1 < f.arity();
  return left_side ? right_assoc(f.kind()) : !right_assoc(f.kind());
}

bool is_keyword(std::string_view name) {
  static constexpr std::string_view words[] = {"xor", "U", "R", "V", "W", "M", "X", "F", "G"};
  return std::find(std::begin(words), std::end(words), name) != std::end(words);
}

bool lower_equals(std::string_view a, std::string_view lower) {
  if (a.size() != lower.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const char c = (a[i] >= 'A' && a[i] <= 'Z') ? static_cast<char>(a[i] - 'A' + 'a') : a[i];
    if (c != lower[i]) return false;
  }
  return true;
}

bool identifier(std::string_view name) {
  if (name.empty() || !detail::is_ident_start(name.front())) return false;
  return std::all_of(name.begin(), name.end(), detail::is_ident_char);
}

// A prefix-notation token that reads back as the proposition `name`.
bool prefix_bare_ok(std::string_view name) {
  return identifier(name) && !is_keyword(name) && !lower_equals(name, "true") &&
         !lower_equals(name, "false");
}

struct symbols {
  std::string_view tt, ff, neg, next, eventually, always;
  std::string_view conj, disj, implies, iff, exclusive_or, until, release, weak_until,
      strong_release;
  std::string_view open, close;
  bool latex_names;
};

constexpr symbols spot_symbols{"1",     "0",     "!",      "X",     "F",    "G",
                               " & ",   " | ",   " -> ",   " <-> ", " xor ", " U ",
                               " R ",   " W ",   " M ",    "(",     ")",    false};
constexpr symbols utf8_symbols{"\u22A4", "\u22A5", "\u00AC",   "\u25CB",   "\u25C7",
                               "\u25A1", " \u2227 ", " \u2228 ", " \u2192 ", " \u2194 ",
                               " \u2295 ", " U ", " R ", " W ", " M ", "(", ")", false};
constexpr symbols latex_symbols{"\\top",
                                "\\bot",
                                "\\lnot ",
                                "\\bigcirc ",
                                "\\Diamond ",
                                "\\Box ",
                                " \\land ",
                                " \\lor ",
                                " \\rightarrow ",
                                " \\leftrightarrow ",
                                " \\oplus ",
                                " \\mathbin{\\mathcal{U}} ",
                                " \\mathbin{\\mathcal{R}} ",
                                " \\mathbin{\\mathcal{W}} ",
                                " \\mathbin{\\mathcal{M}} ",
                                "(",
                                ")",
                                true};

std::string_view symbol(const symbols& s, op k) {
  switch (k) {
    case op::tt: return s.tt;
    case op::ff: return s.ff;
    case op::neg: return s.neg;
    case op::next: return s.next;
    case op::eventually: return s.eventually;
    case op::always: return s.always;
    case op::conj: return s.conj;
    case op::disj: return s.disj;
    case op::implies: return s.implies;
    case op::iff: return s.iff;
    case op::exclusive_or: return s.exclusive_or;
    case op::until: return s.until;
    case op::release: return s.release;
    case op::weak_until: return s.weak_until;
    case op::strong_release: return s.strong_release;
    case op::ap: break;
  }
  return "?";
}

std::string latex_name(std::string_view name) {
  std::string out = "\\mathit{";
  for (const char c : name) {
    switch (c) {
      case '_': case '#': case '$': case '%': case '&': case '{': case '}':
        out += '\\';
        out += c;
        break;
      case ' ': out += "\\ "; break;
      case '\\': out += "\\backslash{}"; break;
      case '~': out += "\\textasciitilde{}"; break;
      case '^': out += "\\textasciicircum{}"; break;
      default: out += c;
    }
  }
  out += '}';
  return out;
}

class printer {
 public:
  printer(const std::vector<std::string>* known, std::string& out) : known_(known), out_(out) {}

  void name(std::string_view n, bool prefix_style) {
    const bool bare = prefix_style ? prefix_bare_ok(n) : bare_name_ok(n);
    if (bare || is_known(n)) {
      out_ += n;
    } else {
      out_ += detail::quote(n);
    }
  }

  void infix(formula f, const symbols& s) {
    switch (f.kind()) {
      case op::tt:
      case op::ff: out_ += symbol(s, f.kind()); return;
      case op::ap:
        if (s.latex_names) {
          out_ += latex_name(f.name());
        } else {
          name(f.name(), false);
        }
        return;
      case op::neg:
      case op::next:
      case op::eventually:
      case op::always:
        out_ += symbol(s, f.kind());
        child(f[0], precedence(f[0]) < 6, s);
        return;
      default: break;
    }
    for (std::size_t i = 0; i < f.arity(); ++i) {
      if (i > 0) out_ += symbol(s, f.kind());
      child(f[i], needs_parens(f, i), s);
    }
  }

  // The drone dataset's style: every temporal operand in spaced parentheses.
  void spaced(formula f) {
    switch (f.kind()) {
      case op::tt: out_ += "true"; return;
      case op::ff: out_ += "false"; return;
      case op::ap: name(f.name(), false); return;
      case op::neg:
        out_ += "! ";
        if (f[0].is(op::ap)) {
          spaced(f[0]);
        } else {
          group(f[0]);
        }
        return;
      case op::next:
      case op::eventually:
      case op::always:
        out_ += symbol(spot_symbols, f.kind());
        out_ += ' ';
        group(f[0]);
        return;
      case op::until:
      case op::release:
      case op::weak_until:
      case op::strong_release:
        for (std::size_t i = 0; i < 2; ++i) {
          if (i == 1) out_ += symbol(spot_symbols, f.kind());
          if (f[i].is(op::neg)) {
            out_ += "! ";
            group(f[i][0]);
          } else {
            group(f[i]);
          }
        }
        return;
      default: break;
    }
    for (std::size_t i = 0; i < f.arity(); ++i) {
      if (i > 0) out_ += symbol(spot_symbols, f.kind());
      if (needs_parens(f, i)) {
        group(f[i]);
      } else {
        spaced(f[i]);
      }
    }
  }

  void prefix(formula f) {
    switch (f.kind()) {
      case op::tt: out_ += "true"; return;
      case op::ff: out_ += "false"; return;
      case op::ap: name(f.name(), true); return;
      default: break;
    }
    std::string_view sym = trim(symbol(spot_symbols, f.kind()));
    // n-ary `&`/`|` as a right-nested chain of binary operators.
    for (std::size_t i = 0; i < std::max<std::size_t>(f.arity(), 2) - 1; ++i) {
      out_ += sym;
      out_ += ' ';
    }
    for (std::size_t i = 0; i < f.arity(); ++i) {
      if (i > 0) out_ += ' ';
      prefix(f[i]);
    }
  }

 private:
  bool is_known(std::string_view n) const {
    return known_ != nullptr && std::find(known_->begin(), known_->end(), n) != known_->end();
  }

  void child(formula f, bool parens, const symbols& s) {
    if (parens) out_ += s.open;
    infix(f, s);
    if (parens) out_ += s.close;
  }

  void group(formula f) {
    out_ += "( ";
    spaced(f);
    out_ += " )";
  }

  const std::vector<std::string>* known_;
  std::string& out_;
};

std::string render(formula f, notation style, const std::vector<std::string>* known) {
  COTTL_ASSERT(f.valid(), "print() of a null formula");
  std::string out;
  printer p(known, out);
  switch (style) {
    case notation::spot: p.infix(f, spot_symbols); break;
    case notation::utf8: p.infix(f, utf8_symbols); break;
    case notation::latex: p.infix(f, latex_symbols); break;
    case notation::spaced: p.spaced(f); break;
    case notation::prefix: p.prefix(f); break;
  }
  return out;
}

}  // namespace

std::string print(formula f, notation style) { return render(f, style, nullptr); }

std::string print(formula f, notation style, const std::vector<std::string>& propositions) {
  if (propositions.empty() || style == notation::latex) return render(f, style, nullptr);
  // Only names that are one word are written bare ("R", "red_room"); "Joe's Diner" keeps its
  // quotes, which Spot and a reader need.
  std::vector<std::string> words;
  for (const std::string& n : propositions) {
    if (identifier(n)) words.push_back(n);
  }
  if (words.empty()) return render(f, style, nullptr);
  std::string out = render(f, style, &words);
  // Bare known names are only safe when they read back as printed; otherwise quote as usual.
  const parse_options options{
      .notation = style == notation::prefix ? syntax::prefix : syntax::infix,
      .propositions = propositions,
      .max_depth = 4 * f.depth() + 8};  // a level may print as an operator and two parentheses
  if (const parse_result r = parse(out, options); r && r.value == f) return out;
  return render(f, style, nullptr);
}

result<notation> notation_from_string(std::string_view name) {
  if (name == "spot") return notation::spot;
  if (name == "prefix") return notation::prefix;
  if (name == "spaced") return notation::spaced;
  if (name == "latex") return notation::latex;
  if (name == "utf8") return notation::utf8;
  return fail(errc::invalid_input, "unknown notation '" + printable(name) +
                                       "' (expected spot, prefix, spaced, latex or utf8)");
}

bool bare_name_ok(std::string_view name) {
  if (!identifier(name)) return false;
  // Spot splits an identifier starting with F, G or X into that operator and the rest.
  if (name.front() == 'F' || name.front() == 'G' || name.front() == 'X') return false;
  return !is_keyword(name) && !lower_equals(name, "true") && !lower_equals(name, "false");
}

}  // namespace cottl::ltl
