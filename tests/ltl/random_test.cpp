// The random generators: deterministic for a seed, within their bounds, and varied.

#include "cottl/ltl/random.hpp"

#include <gtest/gtest.h>

#include <set>

#include "cottl/ltl/rewrite.hpp"

namespace cottl::ltl {
namespace {

TEST(Random, DeterministicForASeed) {
  std::mt19937_64 a(17), b(17);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(random_formula(a), random_formula(b));
}

TEST(Random, FormulasUseTheGivenPropositionsAndVary) {
  std::mt19937_64 rng(3);
  random_options o;
  o.propositions = {"x", "y"};
  o.size = 12;
  o.weak_strong = false;
  o.boolean_connectives = false;
  std::set<formula, structural_less> distinct;
  for (int i = 0; i < 500; ++i) {
    const formula f = random_formula(rng, o);
    distinct.insert(f);
    EXPECT_LE(f.length(), 40u);
    for (const std::string& p : atomic_propositions(f)) EXPECT_TRUE(p == "x" || p == "y");
    std::vector<formula> todo = {f};
    while (!todo.empty()) {
      const formula g = todo.back();
      todo.pop_back();
      EXPECT_FALSE(g.is(op::weak_until) || g.is(op::strong_release) || g.is(op::implies) ||
                   g.is(op::iff) || g.is(op::exclusive_or));
      todo.insert(todo.end(), g.operands().begin(), g.operands().end());
    }
  }
  EXPECT_GT(distinct.size(), 300u);
}

TEST(Random, LassosWithinBounds) {
  std::mt19937_64 rng(8);
  std::set<std::size_t> prefix_lengths, loop_lengths;
  for (int i = 0; i < 300; ++i) {
    const lasso w = random_lasso(rng, {"a", "b"}, 2, 3);
    EXPECT_LE(w.prefix.size(), 2u);
    EXPECT_GE(w.loop.size(), 1u);
    EXPECT_LE(w.loop.size(), 3u);
    prefix_lengths.insert(w.prefix.size());
    loop_lengths.insert(w.loop.size());
    for (const auto& l : w.loop) {
      for (const std::string& p : l) EXPECT_TRUE(p == "a" || p == "b");
    }
  }
  EXPECT_EQ(prefix_lengths.size(), 3u);
  EXPECT_EQ(loop_lengths.size(), 3u);
}

}  // namespace
}  // namespace cottl::ltl
