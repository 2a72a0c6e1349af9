// Printer tables, and the property that every printer except latex reads back as the same
// formula, on thousands of seeded random formulas.

#include "cottl/ltl/print.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "cottl/ltl/parse.hpp"
#include "cottl/ltl/random.hpp"

namespace cottl::ltl {
namespace {

using F = formula;

F p(std::string_view text) {
  const parse_result r = parse(text);
  EXPECT_TRUE(r) << text;
  return r.value;
}

TEST(Print, SpotMinimalParentheses) {
  const struct {
    const char* in;
    const char* out;
  } table[] = {
      {"F(a & F b)", "F(a & Fb)"},
      {"G F a", "GFa"},
      {"!a U b", "!a U b"},
      {"!(a U b)", "!(a U b)"},
      {"a U (b U c)", "a U b U c"},
      {"(a U b) U c", "(a U b) U c"},
      {"a -> b -> c", "a -> (b -> c)"},
      {"(a -> b) -> c", "(a -> b) -> c"},
      {"(a <-> b) <-> c", "(a <-> b) <-> c"},
      {"a & b -> c | d", "(a & b) -> (c | d)"},
      {"F a -> !b", "Fa -> !b"},
      {"a <-> (b <-> c)", "a <-> (b <-> c)"},
      {"a | b & c", "a | b & c"},
      {"(a | b) & c", "c & (a | b)"},
      {"a U b & c", "c & a U b"},
      {"X(a | b)", "X(a | b)"},
      {"G!\"Elm St\"", "G!\"Elm St\""},
      {"a xor b", "a xor b"},
      {"a W b | a M b", "a W b | a M b"},
      {"true", "1"},
      {"false", "0"},
      {"\"R\" & \"X\" & \"Fb\" & \"true\" & \"2a\" & \"Joe's\"",
       "\"2a\" & \"Fb\" & \"Joe's\" & \"R\" & \"X\" & \"true\""},
  };
  for (const auto& row : table) EXPECT_EQ(print(p(row.in)), row.out) << row.in;
}

TEST(Print, SpacedMatchesTheDroneDataStyle) {
  const struct {
    const char* in;
    const char* out;
  } table[] = {
      {"F(red_room & F blue_room)", "F ( red_room & F ( blue_room ) )"},
      {"!orange_room U landmark_2", "! ( orange_room ) U ( landmark_2 )"},
      {"F landmark_1 & G first_floor", "F ( landmark_1 ) & G ( first_floor )"},
      {"F(third_floor & !green_room)", "F ( ! green_room & third_floor )"},
      {"F landmark_1", "F ( landmark_1 )"},
      {"!a", "! a"},
      {"!(a | b)", "! ( a | b )"},
      {"(a | b) & c", "c & ( a | b )"},
      {"a -> b -> c", "a -> ( b -> c )"},
      {"a | b & c", "a | b & c"},
  };
  for (const auto& row : table) EXPECT_EQ(print(p(row.in), notation::spaced), row.out) << row.in;
}

TEST(Print, PrefixLatexUtf8) {
  const F f = p("G((a U !b) & F c) | (a -> X b)");
  EXPECT_EQ(print(f, notation::prefix), "| G & F c U a ! b -> a X b");
  EXPECT_EQ(print(p("a & b & c"), notation::prefix), "& & a b c");
  EXPECT_EQ(print(p("\"R\" U \"x y\""), notation::prefix), "U \"R\" \"x y\"");
  EXPECT_EQ(print(p("F(a & G!b)"), notation::utf8), "\u25C7(a \u2227 \u25A1\u00ACb)");
  EXPECT_EQ(print(p("a_1 U X b"), notation::latex),
            "\\mathit{a\\_1} \\mathbin{\\mathcal{U}} \\bigcirc \\mathit{b}");
  EXPECT_EQ(print(p("F(a & G b)"), notation::latex),
            "\\Diamond (\\mathit{a} \\land \\Box \\mathit{b})");
}

TEST(Print, KnownNamesStayBare) {
  const std::vector<std::string> rooms = {"B", "C", "R", "Y", "X", "Z"};
  const F f = F::eventually(F::conj(F::ap("R"), F::eventually(F::ap("X"))));
  EXPECT_EQ(print(f, notation::prefix, rooms), "F & R F X");
  EXPECT_EQ(print(f, notation::spot, rooms), "F(R & FX)");
  EXPECT_EQ(print(f, notation::spot), "F(\"R\" & F\"X\")");
  const std::vector<std::string> city = {"Fox Theatre", "Joe's Diner"};
  // Names of several words keep their quotes (Spot and a reader need them).
  EXPECT_EQ(print(F::until(F::ap("Fox Theatre"), F::ap("Joe's Diner")), notation::spot, city),
            "\"Fox Theatre\" U \"Joe's Diner\"");
  // A bare name that would be misread falls back to quoting.
  const std::vector<std::string> clash = {"a", "a & b"};
  const F g = F::conj(F::ap("a & b"), F::ap("c"));
  parse_options po;
  po.propositions = clash;
  EXPECT_EQ(parse(print(g, notation::spot, clash), po).value, g);
}

TEST(Print, BareNames) {
  for (const char* yes : {"a", "red_room", "landmark_2", "Red", "_x", "aF"}) {
    EXPECT_TRUE(bare_name_ok(yes)) << yes;
  }
  for (const char* no : {"", "Fa", "Gx", "X", "R", "U", "W", "M", "V", "xor", "true", "FALSE",
                         "2a", "a b", "Joe's", "a-b", "\u00e9"}) {
    EXPECT_FALSE(bare_name_ok(no)) << no;
  }
  EXPECT_EQ(*notation_from_string("spaced"), notation::spaced);
  EXPECT_FALSE(notation_from_string("dot"));
}

// Every printer but latex: parse(print(f)) == f.
TEST(Print, RoundTripOnRandomFormulas) {
  std::mt19937_64 rng(20240611);
  random_options o;
  o.propositions = {"a", "b", "c", "R", "X", "Fa", "Elm St", "Joe's Diner", "x\"y", "true", "1"};
  int checked = 0;
  for (int i = 0; i < 3000; ++i) {
    o.size = 1 + i % 25;
    const F f = random_formula(rng, o);
    for (const notation n : {notation::spot, notation::prefix, notation::spaced, notation::utf8}) {
      const std::string text = print(f, n);
      parse_options po;
      po.notation = n == notation::prefix ? syntax::prefix : syntax::infix;
      const parse_result r = parse(text, po);
      ASSERT_TRUE(r) << text << ": " << r.diagnostics.front().message;
      ASSERT_EQ(r.value, f) << text << " read back as " << print(r.value);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 12000);
}

bool uses_a_name_as_operator(F f, const std::vector<std::string>& names) {
  const auto known = [&](const char* n) {
    return std::find(names.begin(), names.end(), n) != names.end();
  };
  if (f.is(op::next) && known("X")) return true;
  if (f.is(op::release) && known("R")) return true;
  for (const F g : f.operands()) {
    if (uses_a_name_as_operator(g, names)) return true;
  }
  return false;
}

TEST(Print, RoundTripWithKnownNames) {
  int fallbacks = 0;
  std::mt19937_64 rng(7);
  random_options o;
  o.propositions = {"B", "C", "R", "Y", "X", "Z", "Fox Theatre", "Xavier Hall", "Joe's Diner"};
  for (int i = 0; i < 1000; ++i) {
    o.size = 1 + i % 20;
    const F f = random_formula(rng, o);
    for (const notation n : {notation::spot, notation::prefix, notation::spaced, notation::utf8}) {
      const std::string text = print(f, n, o.propositions);
      parse_options po;
      po.notation = n == notation::prefix ? syntax::prefix : syntax::infix;
      po.propositions = o.propositions;
      const parse_result r = parse(text, po);
      if (r && r.value == f) continue;
      // With R and X known, the operators R and X cannot be written: the printer falls back to
      // the quoted form, which reads back without the names.
      ASSERT_EQ(text, print(f, n)) << text;
      ASSERT_TRUE(uses_a_name_as_operator(f, o.propositions)) << text;
      po.propositions.clear();
      ASSERT_EQ(parse(text, po).value, f) << text;
      ++fallbacks;
    }
  }
  EXPECT_GT(fallbacks, 0);  // the case does occur with these names
  EXPECT_LT(fallbacks, 4000);
}

}  // namespace
}  // namespace cottl::ltl
