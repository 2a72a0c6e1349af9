// parse(): dispatch between the notations, `automatic`, and inputs that must end in a
// diagnostic with a column rather than a crash, a hang or a stack overflow.

#include "cottl/ltl/parse.hpp"

#include <gtest/gtest.h>

#include <string>

namespace cottl::ltl {
namespace {

using F = formula;

parse_options with(syntax s, std::size_t max_depth = 2000) {
  parse_options o;
  o.notation = s;
  o.max_depth = max_depth;
  return o;
}

TEST(Parse, AutomaticTriesInfixThenPrefix) {
  const parse_options o = with(syntax::automatic);
  parse_result r = parse("F ( a & F ( b ) )", o);
  ASSERT_TRUE(r);
  EXPECT_EQ(r.used, syntax::infix);
  r = parse("F & B F C", o);
  ASSERT_TRUE(r);
  EXPECT_EQ(r.used, syntax::prefix);
  EXPECT_EQ(r.value, F::eventually(F::conj(F::ap("B"), F::eventually(F::ap("C")))));
  r = parse("a & & b", o);
  EXPECT_FALSE(r);
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_GE(r.diagnostics.front().column, 1u);
}

TEST(Parse, ParseFormulaGivesAnErrorWithTheColumn) {
  const result<formula> ok = parse_formula("a U b");
  ASSERT_TRUE(ok);
  EXPECT_EQ(*ok, F::until(F::ap("a"), F::ap("b")));
  const result<formula> bad = parse_formula("a U");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().code, errc::parse);
  EXPECT_EQ(bad.error().where, "column 3");
}

TEST(Parse, SyntaxNames) {
  EXPECT_EQ(*syntax_from_string("infix"), syntax::infix);
  EXPECT_EQ(*syntax_from_string("prefix"), syntax::prefix);
  EXPECT_EQ(*syntax_from_string("auto"), syntax::automatic);
  EXPECT_FALSE(syntax_from_string("polish"));
}

TEST(Parse, EmptyInput) {
  for (const syntax s : {syntax::infix, syntax::prefix, syntax::automatic}) {
    for (const char* text : {"", " ", "\t\n"}) {
      const parse_result r = parse(text, with(s));
      ASSERT_FALSE(r);
      ASSERT_EQ(r.diagnostics.size(), 1u);
      EXPECT_EQ(r.diagnostics[0].column, 1u);
      EXPECT_EQ(r.diagnostics[0].message, "empty formula");
    }
  }
}

TEST(Parse, NonUtf8NamesTheColumn) {
  for (const syntax s : {syntax::infix, syntax::prefix, syntax::automatic}) {
    const parse_result r = parse(std::string("a & b\xff\xfe"), with(s));
    ASSERT_FALSE(r);
    ASSERT_FALSE(r.diagnostics.empty());
    EXPECT_EQ(r.diagnostics[0].column, 6u);
    EXPECT_NE(r.diagnostics[0].message.find("UTF-8"), std::string::npos);
    EXPECT_NE(r.diagnostics[0].message.find("0xFF"), std::string::npos);
  }
  // Valid UTF-8 that is no operator is an unexpected character, with its column.
  const parse_result r = parse("a & \u00e9");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.diagnostics[0].column, 5u);
}

TEST(Parse, HundredThousandNestedParentheses) {
  const std::string deep = std::string(100000, '(') + "a" + std::string(100000, ')');
  const parse_result r = parse(deep);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.diagnostics[0].column, 2001u);  // the first parenthesis over the default limit
  EXPECT_NE(r.diagnostics[0].message.find("nested deeper than 2000"), std::string::npos);
  // Unbalanced as well: still a diagnostic.
  const parse_result open = parse(std::string(100000, '(') + "a");
  ASSERT_FALSE(open);
  // Within a raised limit it parses.
  const parse_result ok = parse(deep, with(syntax::infix, 200000));
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok.value, F::ap("a"));
}

TEST(Parse, DeepOperatorChainsHitTheLimitNotTheStack) {
  std::string chain;
  for (int i = 0; i < 50000; ++i) chain += (i % 2 ? "a U " : "b U ");
  chain += "c";
  for (const std::string& text : {chain, std::string(200000, '!') + "a",
                                  std::string(100000, 'X') + "a"}) {
    const parse_result r = parse(text);
    ASSERT_FALSE(r);
    EXPECT_NE(r.diagnostics[0].message.find("nested deeper"), std::string::npos);
  }
  std::string prefix;
  for (int i = 0; i < 100000; ++i) prefix += "X ";
  prefix += "a";
  const parse_result r = parse(prefix, with(syntax::prefix));
  ASSERT_FALSE(r);
  EXPECT_NE(r.diagnostics[0].message.find("nested deeper"), std::string::npos);
}

TEST(Parse, TenMegabyteLine) {
  // A long flat conjunction parses (in linear time: the chain is collected, not nested).
  std::string big;
  big.reserve(10'500'000);
  std::size_t n = 0;
  while (big.size() < 10'000'000) {
    big += "p" + std::to_string(n++ % 100000) + " & ";
  }
  big += "q";
  const parse_result r = parse(big);
  ASSERT_TRUE(r);
  EXPECT_EQ(r.value.arity(), 100001u);
  // Broken at the very end: the diagnostic names the last column.
  std::string broken = big + " &";
  const parse_result e = parse(broken);
  ASSERT_FALSE(e);
  EXPECT_EQ(e.diagnostics[0].column, broken.size());
}

TEST(Parse, DanglingOperatorsInBothNotations) {
  for (const char* text : {"a &", "F", "a U", "!", "a ->", "(a | )"}) {
    const parse_result r = parse(text);
    ASSERT_FALSE(r) << text;
    EXPECT_GE(r.diagnostics[0].column, 1u);
  }
  for (const char* text : {"&", "& a", "U a", "F & a"}) {
    const parse_result r = parse(text, with(syntax::prefix));
    ASSERT_FALSE(r) << text;
    EXPECT_NE(r.diagnostics[0].message.find("missing"), std::string::npos) << text;
  }
}

}  // namespace
}  // namespace cottl::ltl
