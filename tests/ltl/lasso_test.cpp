// The reference semantics: tables of hand-checked cases, and a differential check against a
// naive evaluator that expands each operator's definition over explicit positions.

#include "cottl/ltl/lasso.hpp"

#include <gtest/gtest.h>

#include <random>

#include "cottl/ltl/parse.hpp"
#include "cottl/ltl/print.hpp"
#include "cottl/ltl/random.hpp"

namespace cottl::ltl {
namespace {

formula p(std::string_view text) { return parse(text).value; }

lasso w(std::vector<letter> prefix, std::vector<letter> loop) { return {std::move(prefix), std::move(loop)}; }

TEST(Lasso, Table) {
  const lasso ab_then_c = w({{"a"}, {"a", "b"}}, {{"c"}});
  const lasso alternate = w({}, {{"a"}, {"b"}});
  const struct {
    const char* formula;
    const lasso& word;
    bool expected;
  } table[] = {
      {"a", ab_then_c, true},          {"b", ab_then_c, false},
      {"X b", ab_then_c, true},        {"F c", ab_then_c, true},
      {"G c", ab_then_c, false},       {"F G c", ab_then_c, true},
      {"a U b", ab_then_c, true},      {"a U c", ab_then_c, true},
      {"b U c", ab_then_c, false},     {"a W d", ab_then_c, false},
      {"G a", alternate, false},       {"G F a", alternate, true},
      {"G (a -> X b)", alternate, true}, {"G (a <-> !b)", alternate, true},
      {"a xor b", alternate, true},    {"F G a", alternate, false},
      {"b R a", alternate, false},     {"a R a", alternate, true},
      {"c W a", alternate, true},      {"c W b", alternate, false},
      {"b M a", alternate, false},     {"G(a | b)", alternate, true},
      {"(a | b) R (a | b)", alternate, true}, {"a M (a | b)", alternate, true},
      {"(a | b) U c", ab_then_c, true}, {"true", alternate, true},
      {"false", alternate, false},     {"F d", alternate, false},
  };
  for (const auto& row : table) {
    EXPECT_EQ(holds(p(row.formula), row.word), row.expected)
        << row.formula << " on " << to_string(row.word);
  }
}

TEST(Lasso, WeakOperatorsOnAnEndlessLoop) {
  const lasso only_a = w({}, {{"a"}});
  EXPECT_TRUE(holds(p("a W b"), only_a));
  EXPECT_FALSE(holds(p("a U b"), only_a));
  EXPECT_TRUE(holds(p("b R a"), only_a));
  EXPECT_FALSE(holds(p("b M a"), only_a));
}

TEST(Lasso, HoldsAtEveryPosition) {
  const lasso word = w({{"a"}, {}}, {{"b"}, {}});
  EXPECT_EQ(holds_at(p("X b"), word), (std::vector<bool>{false, true, false, true}));
  EXPECT_EQ(holds_at(p("F a"), word), (std::vector<bool>{true, false, false, false}));
  EXPECT_EQ(holds_at(p("G F b"), word), (std::vector<bool>{true, true, true, true}));
}

TEST(Lasso, ToString) {
  EXPECT_EQ(to_string(w({{"a", "b"}, {}}, {{"c"}})), "{a,b} {} ({c})^w");
  EXPECT_EQ(to_string(w({}, {{"c"}, {}})), "({c} {})^w");
}

// The naive evaluator: position i of the infinite word, each operator by its definition.
// A search over |prefix| + |loop| positions past i visits every distinct suffix.
class naive {
 public:
  explicit naive(const lasso& w) : w_(w), n_(w.prefix.size() + w.loop.size()) {}

  bool at(formula f, std::size_t i) const {
    i = norm(i);
    switch (f.kind()) {
      case op::tt: return true;
      case op::ff: return false;
      case op::ap: return letter_at(i).count(f.name()) > 0;
      case op::neg: return !at(f[0], i);
      case op::next: return at(f[0], i + 1);
      case op::conj:
        for (const formula g : f.operands()) if (!at(g, i)) return false;
        return true;
      case op::disj:
        for (const formula g : f.operands()) if (at(g, i)) return true;
        return false;
      case op::implies: return !at(f[0], i) || at(f[1], i);
      case op::iff: return at(f[0], i) == at(f[1], i);
      case op::exclusive_or: return at(f[0], i) != at(f[1], i);
      case op::eventually: return until(formula::tt(), f[0], i);
      case op::always: return !until(formula::tt(), formula::neg(f[0]), i);
      case op::until: return until(f[0], f[1], i);
      // a R b = !(!a U !b); a W b = (a U b) | G a; a M b = (a R b) & F a.
      case op::release: return !until(formula::neg(f[0]), formula::neg(f[1]), i);
      case op::weak_until:
        return until(f[0], f[1], i) || !until(formula::tt(), formula::neg(f[0]), i);
      case op::strong_release:
        return !until(formula::neg(f[0]), formula::neg(f[1]), i) && until(formula::tt(), f[0], i);
    }
    return false;
  }

 private:
  bool until(formula a, formula b, std::size_t i) const {
    for (std::size_t j = i; j <= i + n_; ++j) {
      if (at(b, j)) return true;
      if (!at(a, j)) return false;
    }
    return false;
  }
  std::size_t norm(std::size_t i) const {
    const std::size_t s = w_.prefix.size();
    return i < n_ ? i : s + (i - s) % w_.loop.size();
  }
  const letter& letter_at(std::size_t i) const {
    return i < w_.prefix.size() ? w_.prefix[i] : w_.loop[i - w_.prefix.size()];
  }
  const lasso& w_;
  std::size_t n_;
};

TEST(Lasso, AgreesWithTheNaiveEvaluator) {
  std::mt19937_64 rng(42);
  random_options o;
  int checked = 0;
  for (int i = 0; i < 3000; ++i) {
    o.size = 1 + i % 12;
    const formula f = random_formula(rng, o);
    const lasso word = random_lasso(rng, o.propositions, 3, 4);
    const naive oracle(word);
    const std::vector<bool> all = holds_at(f, word);
    ASSERT_EQ(all.size(), word.prefix.size() + word.loop.size());
    for (std::size_t pos = 0; pos < all.size(); ++pos) {
      ASSERT_EQ(all[pos], oracle.at(f, pos)) << print(f) << " at " << pos << " on " << to_string(word);
      ++checked;
    }
  }
  EXPECT_GT(checked, 3000 * 2);
}

}  // namespace
}  // namespace cottl::ltl
