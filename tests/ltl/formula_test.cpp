#include "cottl/ltl/formula.hpp"

#include <gtest/gtest.h>

namespace cottl::ltl {
namespace {

const formula a = formula::ap("a");
const formula b = formula::ap("b");
const formula c = formula::ap("c");

TEST(Formula, HashConsing) {
  EXPECT_EQ(formula::ap("a"), a);
  EXPECT_EQ(formula::until(a, b), formula::until(a, b));
  EXPECT_NE(formula::until(a, b), formula::until(b, a));
}

TEST(Formula, ConjunctionIsFlatSortedAndDeduplicated) {
  EXPECT_EQ(formula::conj(b, a), formula::conj(a, b));
  const formula abc = formula::conj({c, formula::conj(b, a), a});
  ASSERT_TRUE(abc.is(op::conj));
  ASSERT_EQ(abc.arity(), 3u);
  EXPECT_EQ(abc[0], a);
  EXPECT_EQ(abc[1], b);
  EXPECT_EQ(abc[2], c);
  EXPECT_EQ(formula::disj({a, formula::disj(c, b)}), formula::disj({c, b, a}));
}

TEST(Formula, ConstantsAndTrivialRewrites) {
  const formula t = formula::tt();
  const formula f = formula::ff();
  EXPECT_EQ(formula::neg(formula::neg(a)), a);
  EXPECT_EQ(formula::eventually(formula::eventually(a)), formula::eventually(a));
  EXPECT_EQ(formula::always(formula::always(a)), formula::always(a));
  EXPECT_EQ(formula::conj(a, f), f);
  EXPECT_EQ(formula::conj(a, t), a);
  EXPECT_EQ(formula::disj(a, t), t);
  EXPECT_EQ(formula::disj(a, f), a);
  EXPECT_EQ(formula::conj(a, formula::neg(a)), f);
  EXPECT_EQ(formula::disj(a, formula::neg(a)), t);
  EXPECT_EQ(formula::conj(std::vector<formula>{}), t);
  EXPECT_EQ(formula::until(t, a), formula::eventually(a));
  EXPECT_EQ(formula::release(f, a), formula::always(a));
  EXPECT_EQ(formula::weak_until(a, f), formula::always(a));
  EXPECT_EQ(formula::strong_release(a, t), formula::eventually(a));
  EXPECT_EQ(formula::strong_release(t, a), a);
  EXPECT_EQ(formula::next(t), t);
  EXPECT_EQ(formula::implies(a, f), formula::neg(a));
}

TEST(Formula, LiteralsSortNextToTheirProposition) {
  const formula g = formula::conj({formula::eventually(c), formula::neg(b), a});
  ASSERT_EQ(g.arity(), 3u);
  EXPECT_EQ(g[0], a);
  EXPECT_EQ(g[1], formula::neg(b));
  EXPECT_EQ(g[2], formula::eventually(c));
}

TEST(Formula, LengthAndDepth) {
  const formula g = formula::eventually(formula::conj(a, formula::eventually(b)));
  EXPECT_EQ(g.length(), 5u);
  EXPECT_EQ(g.depth(), 4u);
  EXPECT_TRUE(formula::conj(a, formula::neg(b)).is_boolean());
  EXPECT_FALSE(g.is_boolean());
}

}  // namespace
}  // namespace cottl::ltl
