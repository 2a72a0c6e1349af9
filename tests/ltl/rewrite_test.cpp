// NNF, propositions, substitution, renaming and lifting: tables, and semantic checks of NNF
// and of the construction rewrites on random lassos.

#include "cottl/ltl/rewrite.hpp"

#include <gtest/gtest.h>

#include <random>

#include "cottl/ltl/lasso.hpp"
#include "cottl/ltl/parse.hpp"
#include "cottl/ltl/print.hpp"
#include "cottl/ltl/random.hpp"

namespace cottl::ltl {
namespace {

using F = formula;
F p(std::string_view text) { return parse(text).value; }

bool in_nnf(F f) {
  switch (f.kind()) {
    case op::neg: return f[0].is(op::ap);
    case op::implies:
    case op::iff:
    case op::exclusive_or: return false;
    default: break;
  }
  for (const F g : f.operands()) {
    if (!in_nnf(g)) return false;
  }
  return true;
}

TEST(Rewrite, NnfTable) {
  const struct {
    const char* in;
    const char* out;
  } table[] = {
      {"!(a U b)", "!a R !b"},       {"!(a R b)", "!a U !b"},
      {"!(a W b)", "!a M !b"},       {"!(a M b)", "!a W !b"},
      {"!F a", "G!a"},               {"!G a", "F!a"},
      {"!X a", "X!a"},               {"!(a & b)", "!a | !b"},
      {"a -> b", "!a | b"},          {"!(a -> b)", "a & !b"},
      {"a <-> b", "(a & b) | (!a & !b)"}, {"a xor b", "(a & !b) | (!a & b)"},
      {"!(a <-> b)", "(a & !b) | (!a & b)"}, {"!!a", "a"},
  };
  for (const auto& row : table) EXPECT_EQ(nnf(p(row.in)), p(row.out)) << row.in;
}

TEST(Rewrite, NnfKeepsTheTruthValue) {
  std::mt19937_64 rng(1234);
  random_options o;
  for (int i = 0; i < 2000; ++i) {
    o.size = 1 + i % 15;
    const F f = random_formula(rng, o);
    const F g = nnf(f);
    ASSERT_TRUE(in_nnf(g)) << print(f) << " -> " << print(g);
    for (int k = 0; k < 5; ++k) {
      const lasso w = random_lasso(rng, o.propositions);
      ASSERT_EQ(holds_at(f, w), holds_at(g, w)) << print(f) << " vs " << print(g) << " on "
                                                 << to_string(w);
    }
  }
}

// Builds the formula without any rewriting, as a lasso evaluator would see the raw syntax, by
// evaluating operands separately: the construction must agree with the operator's definition.
TEST(Rewrite, ConstructionRewritesKeepTheTruthValue) {
  std::mt19937_64 rng(99);
  random_options o;
  o.size = 4;
  const op kinds[] = {op::conj, op::disj, op::implies, op::iff, op::exclusive_or, op::until,
                      op::release, op::weak_until, op::strong_release};
  for (int i = 0; i < 3000; ++i) {
    // Operands drawn from a small pool so that a == b, constants and negations are frequent.
    const F pool[] = {F::tt(), F::ff(), F::ap("a"), F::neg(F::ap("a")), F::ap("b"),
                      random_formula(rng, o), F::eventually(F::ap("a")), F::always(F::ap("b"))};
    const F x = pool[rng() % 8];
    const F y = pool[rng() % 8];
    const op k = kinds[rng() % 9];
    const F built = F::binary(k, x, y);
    const F un_x = F::unary(op::neg, x);
    for (int t = 0; t < 3; ++t) {
      const lasso w = random_lasso(rng, {"a", "b", "c"}, 2, 3);
      const auto vx = holds_at(x, w);
      const auto vy = holds_at(y, w);
      const auto vb = holds_at(built, w);
      const auto nx = holds_at(un_x, w);
      const auto fx = holds_at(F::eventually(x), w);
      const auto gx = holds_at(F::always(x), w);
      const auto xx = holds_at(F::next(x), w);
      const auto ffx = holds_at(F::eventually(F::eventually(x)), w);
      const auto ggx = holds_at(F::always(F::always(x)), w);
      ASSERT_EQ(fx, ffx);
      ASSERT_EQ(gx, ggx);
      const std::size_t n = vx.size(), s = w.prefix.size();
      for (std::size_t j = 0; j < n; ++j) {
        ASSERT_EQ(nx[j], !vx[j]) << print(x);
        ASSERT_EQ(xx[j], vx[j + 1 < n ? j + 1 : s]) << print(x);
        bool expect = false;
        switch (k) {
          case op::conj: expect = vx[j] && vy[j]; break;
          case op::disj: expect = vx[j] || vy[j]; break;
          case op::implies: expect = !vx[j] || vy[j]; break;
          case op::iff: expect = vx[j] == vy[j]; break;
          case op::exclusive_or: expect = vx[j] != vy[j]; break;
          default: {
            // The temporal operators by their definition over the next n positions.
            bool found_b = false, found_not_a = false;
            for (std::size_t step = 0, pos = j; step <= n; ++step, pos = pos + 1 < n ? pos + 1 : s) {
              const bool hold_b = (k == op::until || k == op::weak_until) ? vy[pos] : !vy[pos];
              const bool hold_a = (k == op::until || k == op::weak_until) ? vx[pos] : !vx[pos];
              if (hold_b) { found_b = true; break; }
              if (!hold_a) { found_not_a = true; break; }
            }
            const bool u = found_b;                        // x U y   (or !x U !y)
            const bool g = !found_b && !found_not_a;       // G x     (or G !x)
            if (k == op::until) expect = u;
            if (k == op::weak_until) expect = u || g;
            if (k == op::release) expect = !u;             // x R y = !(!x U !y)
            if (k == op::strong_release) expect = !u && !g;  // x M y = x R y & F x
          }
        }
        ASSERT_EQ(vb[j], expect) << to_string(k) << "(" << print(x) << ", " << print(y)
                                 << ") = " << print(built) << " at " << j << " on " << to_string(w);
      }
    }
  }
}

TEST(Rewrite, AtomicPropositionsInOrderOfFirstAppearance) {
  EXPECT_EQ(atomic_propositions(p("F(red & F blue)")), (std::vector<std::string>{"red", "blue"}));
  EXPECT_EQ(atomic_propositions(p("x U (y | x)")), (std::vector<std::string>{"x", "y"}));
  EXPECT_TRUE(atomic_propositions(F::tt()).empty());
}

TEST(Rewrite, SubstituteAndRename) {
  EXPECT_EQ(substitute(p("F a & G b"), {{"a", p("c U d")}}), p("F(c U d) & G b"));
  EXPECT_EQ(substitute(p("a & b"), {{"a", F::ff()}}), F::ff());
  EXPECT_EQ(rename(p("a U b"), {{"a", "b"}, {"b", "a"}}), p("b U a"));  // simultaneous
  EXPECT_EQ(rename(p("a & !b"), {{"b", "a"}}), F::ff());  // construction rules apply
  EXPECT_EQ(rename(p("a"), {{"z", "y"}}), p("a"));
}

TEST(Rewrite, LiftSharesTheStructure) {
  const lifted x = lift(p("F(red & F blue)"));
  const lifted y = lift(p("F(green & F yellow)"));
  EXPECT_EQ(x.shape, y.shape);
  EXPECT_EQ(placeholder(0), "p1");
  EXPECT_EQ(placeholder(11), "p12");
  EXPECT_EQ(unlift(x), p("F(red & F blue)"));
  EXPECT_EQ(unlift(y), p("F(green & F yellow)"));
  EXPECT_NE(lift(p("F(a & F b)")).shape, lift(p("F a & G b")).shape);
  std::mt19937_64 rng(5);
  random_options o;
  o.propositions = {"a", "b", "c", "d", "p1", "p2"};
  for (int i = 0; i < 1000; ++i) {
    o.size = 1 + i % 20;
    const F f = random_formula(rng, o);
    const lifted l = lift(f);
    ASSERT_EQ(unlift(l), f) << print(f);
    ASSERT_EQ(l.names, atomic_propositions(f));
  }
}

}  // namespace
}  // namespace cottl::ltl
