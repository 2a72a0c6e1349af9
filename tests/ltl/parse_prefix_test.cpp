// Tables for the prefix (Polish) notation of the CleanUp and pick-and-place data.

#include <gtest/gtest.h>

#include "cottl/ltl/parse.hpp"

namespace cottl::ltl {
namespace {

using F = formula;

parse_result pp(std::string_view text, std::vector<std::string> names = {}) {
  parse_options o;
  o.notation = syntax::prefix;
  o.propositions = std::move(names);
  return parse(text, o);
}

F ok(std::string_view text, std::vector<std::string> names = {}) {
  const parse_result r = pp(text, std::move(names));
  EXPECT_TRUE(r) << text << ": " << (r.diagnostics.empty() ? "" : r.diagnostics.front().message);
  EXPECT_EQ(r.used, syntax::prefix);
  return r.value;
}

TEST(ParsePrefix, Table) {
  const F a = F::ap("a"), b = F::ap("b"), c = F::ap("c");
  const F B = F::ap("B"), C = F::ap("C"), S = F::ap("S"), A = F::ap("A");
  const struct {
    const char* text;
    F expected;
  } table[] = {
      {"a", a},
      {"! a", F::neg(a)},
      {"F & B F C", F::eventually(F::conj(B, F::eventually(C)))},
      {"G & U S ! A F A", F::always(F::conj(F::until(S, F::neg(A)), F::eventually(A)))},
      {"| a & b c", F::disj(a, F::conj(b, c))},
      {"-> a b", F::implies(a, b)},
      {"<-> a b", F::iff(a, b)},
      {"xor a b", F::exclusive_or(a, b)},
      {"X a", F::next(a)},
      {"R a b", F::release(a, b)},
      {"W a b", F::weak_until(a, b)},
      {"M a b", F::strong_release(a, b)},
      {"U a b", F::until(a, b)},
      {"& true a", a},
      {"| false a", a},
      {"& \"Elm St\" a", F::conj(F::ap("Elm St"), a)},
      {"  F   a  ", F::eventually(a)},
      {"!a", F::neg(a)},
      {"Fa", F::ap("Fa")},  // no F/G/X splitting in prefix: tokens are space separated
  };
  for (const auto& row : table) EXPECT_EQ(ok(row.text), row.expected) << row.text;
}

TEST(ParsePrefix, KnownNamesAreProposition) {
  const std::vector<std::string> rooms = {"B", "C", "R", "Y", "X", "Z"};
  const F R = F::ap("R"), X = F::ap("X");
  EXPECT_EQ(ok("F & R F X", rooms), F::eventually(F::conj(R, F::eventually(X))));
  EXPECT_EQ(ok("& F C G ! R", rooms),
            F::conj(F::eventually(F::ap("C")), F::always(F::neg(R))));
  // Without the names, R and X are operators and the formula is incomplete.
  EXPECT_FALSE(pp("F & R F X"));
  EXPECT_EQ(ok("U Fox Theatre Joe's Diner", {"Fox Theatre", "Joe's Diner"}),
            F::until(F::ap("Fox Theatre"), F::ap("Joe's Diner")));
}

TEST(ParsePrefix, Diagnostics) {
  const struct {
    const char* text;
    std::size_t column;
    const char* message_part;
  } table[] = {
      {"& a", 1, "missing an operand"},
      {"F & B", 3, "missing an operand"},
      {"U", 1, "missing its operands"},
      {"a b", 3, "after a complete formula"},
      {"F ( a )", 3, "no parentheses"},
      {"& a #", 5, "unexpected character '#'"},
      {"& a <<", 5, "unknown token '<<'"},
      {"& a \"b", 5, "unterminated"},
  };
  for (const auto& row : table) {
    const parse_result r = pp(row.text);
    ASSERT_FALSE(r) << row.text;
    ASSERT_FALSE(r.diagnostics.empty());
    EXPECT_EQ(r.diagnostics[0].column, row.column) << row.text << ": " << r.diagnostics[0].message;
    EXPECT_NE(r.diagnostics[0].message.find(row.message_part), std::string::npos)
        << row.text << ": " << r.diagnostics[0].message;
  }
}

}  // namespace
}  // namespace cottl::ltl
