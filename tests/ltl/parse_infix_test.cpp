// Tables of infix inputs and the formula each must read as (Spot's syntax and precedence).

#include <gtest/gtest.h>

#include "cottl/ltl/parse.hpp"
#include "cottl/ltl/print.hpp"

namespace cottl::ltl {
namespace {

using F = formula;
const F a = F::ap("a");
const F b = F::ap("b");
const F c = F::ap("c");
const F d = F::ap("d");

F p(std::string_view text, std::vector<std::string> names = {}) {
  parse_options o;
  o.propositions = std::move(names);
  const parse_result r = parse(text, o);
  EXPECT_TRUE(r) << text << ": "
                 << (r.diagnostics.empty() ? "" : r.diagnostics.front().message);
  EXPECT_EQ(r.used, syntax::infix);
  return r.value;
}

diagnostic first_error(std::string_view text) {
  const parse_result r = parse(text);
  EXPECT_FALSE(r) << text;
  EXPECT_FALSE(r.diagnostics.empty()) << text;
  return r.diagnostics.empty() ? diagnostic{0, ""} : r.diagnostics.front();
}

TEST(ParseInfix, OperatorsAndAliases) {
  const struct {
    const char* text;
    F expected;
  } table[] = {
      {"a", a},
      {"true", F::tt()},
      {"1", F::tt()},
      {"false", F::ff()},
      {"0", F::ff()},
      {"!a", F::neg(a)},
      {"~a", F::neg(a)},
      {"a & b", F::conj(a, b)},
      {"a && b", F::conj(a, b)},
      {"a /\\ b", F::conj(a, b)},
      {"a | b", F::disj(a, b)},
      {"a || b", F::disj(a, b)},
      {"a \\/ b", F::disj(a, b)},
      {"a -> b", F::implies(a, b)},
      {"a => b", F::implies(a, b)},
      {"a <-> b", F::iff(a, b)},
      {"a <=> b", F::iff(a, b)},
      {"a xor b", F::exclusive_or(a, b)},
      {"a ^ b", F::exclusive_or(a, b)},
      {"X a", F::next(a)},
      {"F a", F::eventually(a)},
      {"<> a", F::eventually(a)},
      {"G a", F::always(a)},
      {"[] a", F::always(a)},
      {"a U b", F::until(a, b)},
      {"a R b", F::release(a, b)},
      {"a V b", F::release(a, b)},
      {"a W b", F::weak_until(a, b)},
      {"a M b", F::strong_release(a, b)},
      {"((a))", a},
      {"\"Elm St\"", F::ap("Elm St")},
      {"\"a\\\"b\"", F::ap("a\"b")},
      {"  a\t&\nb  ", F::conj(a, b)},
      {"\u25A1\u25C7a \u2227 \u00ACb", F::conj(F::always(F::eventually(a)), F::neg(b))},
      {"a \u2192 b \u2194 c \u2295 d", F::exclusive_or(F::iff(F::implies(a, b), c), d)},
      {"\u25CBa \u2228 \u22A4", F::tt()},
      {"\u22A5 \u2228 a", a},
  };
  for (const auto& row : table) EXPECT_EQ(p(row.text), row.expected) << row.text;
}

TEST(ParseInfix, Precedence) {
  const struct {
    const char* text;
    F expected;
  } table[] = {
      // & binds tighter than |, | tighter than ->, -> tighter than <-> and xor.
      {"a | b & c", F::disj(a, F::conj(b, c))},
      {"a -> b | c", F::implies(a, F::disj(b, c))},
      {"a <-> b -> c", F::iff(a, F::implies(b, c))},
      {"a xor b -> c", F::exclusive_or(a, F::implies(b, c))},
      // -> is right associative, <-> and xor left associative.
      {"a -> b -> c", F::implies(a, F::implies(b, c))},
      {"a <-> b <-> c", F::iff(F::iff(a, b), c)},
      {"a <-> b xor c", F::exclusive_or(F::iff(a, b), c)},
      // The binary temporal operators bind tighter than &, and are right associative.
      {"a U b & c", F::conj(F::until(a, b), c)},
      {"a & b U c", F::conj(a, F::until(b, c))},
      {"a U b U c", F::until(a, F::until(b, c))},
      {"a U b R c", F::until(a, F::release(b, c))},
      {"a W b M c", F::weak_until(a, F::strong_release(b, c))},
      // Unary operators bind tightest.
      {"!a U b", F::until(F::neg(a), b)},
      {"! ( a ) U ( b )", F::until(F::neg(a), b)},
      {"F a & G b", F::conj(F::eventually(a), F::always(b))},
      {"X a U b", F::until(F::next(a), b)},
      {"!F a", F::neg(F::eventually(a))},
      {"F (a & F b)", F::eventually(F::conj(a, F::eventually(b)))},
      {"(a | b) & c", F::conj(F::disj(a, b), c)},
      {"a & b & c & a", F::conj({a, b, c})},
  };
  for (const auto& row : table) EXPECT_EQ(p(row.text), row.expected) << row.text;
}

TEST(ParseInfix, SpotSplitsIdentifiersStartingWithFGX) {
  EXPECT_EQ(p("GFa"), F::always(F::eventually(a)));
  EXPECT_EQ(p("Ffirst_floor"), F::eventually(F::ap("first_floor")));
  EXPECT_EQ(p("G!\"Elm St\""), F::always(F::neg(F::ap("Elm St"))));
  EXPECT_EQ(p("XXa"), F::next(F::next(a)));
  EXPECT_EQ(p("F(a & Fb)"), F::eventually(F::conj(a, F::eventually(b))));
  EXPECT_EQ(p("Xfoo U bar"), F::until(F::next(F::ap("foo")), F::ap("bar")));
  // Other capitals are ordinary propositions unless they are exactly an operator.
  EXPECT_EQ(p("Red U Blue"), F::until(F::ap("Red"), F::ap("Blue")));
  EXPECT_EQ(p("a1_b2"), F::ap("a1_b2"));
}

TEST(ParseInfix, KnownNamesWinOverOperatorLetters) {
  const std::vector<std::string> city = {"Elm St", "Joe's Diner", "Fox Theatre", "Gas Station",
                                         "Xavier Hall"};
  const F elm = F::ap("Elm St");
  const F joe = F::ap("Joe's Diner");
  const F fox = F::ap("Fox Theatre");
  const F gas = F::ap("Gas Station");
  const F xav = F::ap("Xavier Hall");
  EXPECT_EQ(p("Fox Theatre U Joe's Diner", city), F::until(fox, joe));
  EXPECT_EQ(p("F Gas Station & G !Elm St", city),
            F::conj(F::eventually(gas), F::always(F::neg(elm))));
  EXPECT_EQ(p("FXavier Hall", city), F::eventually(xav));
  EXPECT_EQ(p("GFox Theatre", city), F::always(fox));
  EXPECT_EQ(p("\"Elm St\" U Xavier Hall", city), F::until(elm, xav));
  // Single letters: R and X as propositions (the CleanUp domain).
  const std::vector<std::string> rooms = {"B", "C", "R", "Y", "X", "Z"};
  EXPECT_EQ(p("F (R & F X)", rooms), F::eventually(F::conj(F::ap("R"), F::eventually(F::ap("X")))));
  EXPECT_EQ(p("F(R & FX)", rooms), F::eventually(F::conj(F::ap("R"), F::eventually(F::ap("X")))));
  // A known name must end at a word boundary: `Ra` is not R followed by a.
  EXPECT_EQ(p("Ra", rooms), F::ap("Ra"));
  // Longest name first.
  EXPECT_EQ(p("Elm St & Elm", {"Elm", "Elm St"}), F::conj(F::ap("Elm"), elm));
}

TEST(ParseInfix, Diagnostics) {
  const struct {
    const char* text;
    std::size_t column;
    const char* message_part;
  } table[] = {
      {"a &", 3, "missing its operand"},
      {"F", 1, "missing its operand"},
      {"(a", 1, "unclosed '('"},
      {"a)", 2, "unmatched ')'"},
      {"()", 1, "empty parentheses"},
      {"a b", 3, "expected an operator"},
      {"F ( second_floor s& ! purple_room )", 18, "proposition 's'"},
      {"a # b", 3, "unexpected character '#'"},
      {"\"abc", 1, "unterminated"},
      {"a & 7", 5, "unexpected number"},
      {"& a", 1, "expected a formula"},
      {"a U U b", 5, "expected a formula"},
      {"", 1, "empty formula"},
      {"   ", 1, "empty formula"},
  };
  for (const auto& row : table) {
    const diagnostic d = first_error(row.text);
    EXPECT_EQ(d.column, row.column) << row.text << ": " << d.message;
    EXPECT_NE(d.message.find(row.message_part), std::string::npos) << row.text << ": " << d.message;
  }
}

TEST(ParseInfix, ReportsFurtherProblemsToo) {
  const parse_result r = parse("(a & # ) | (b");
  ASSERT_FALSE(r);
  ASSERT_GE(r.diagnostics.size(), 2u);
  EXPECT_EQ(r.diagnostics[0].column, 6u);
  EXPECT_EQ(r.diagnostics.back().column, 12u);
  for (std::size_t i = 1; i < r.diagnostics.size(); ++i) {
    EXPECT_LT(r.diagnostics[i - 1].column, r.diagnostics[i].column);
  }
}

}  // namespace
}  // namespace cottl::ltl
