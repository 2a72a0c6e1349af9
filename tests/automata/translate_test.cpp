#include "cottl/automata/translate.hpp"

#include <gtest/gtest.h>

#include <random>

#include "cottl/automata/product.hpp"
#include "cottl/ltl/lasso.hpp"
#include "cottl/ltl/parse.hpp"
#include "cottl/ltl/print.hpp"
#include "cottl/ltl/random.hpp"

namespace cottl::automata {
namespace {

ltl::formula parse(std::string_view s) {
  auto r = ltl::parse_formula(s);
  EXPECT_TRUE(r.has_value()) << s;
  return *r;
}

TEST(Translate, SmallAutomata) {
  struct row {
    const char* f;
    std::size_t states;
    unsigned acc;
  };
  for (const row& r : {row{"a", 2, 0}, row{"G a", 1, 0}, row{"F a", 2, 1}, row{"a U b", 2, 1},
                       row{"GF a", 1, 1}, row{"false", 1, 0}, row{"true", 1, 0}}) {
    auto a = translate(parse(r.f));
    ASSERT_TRUE(a.has_value()) << r.f;
    EXPECT_EQ(a->num_states(), r.states) << r.f;
    EXPECT_EQ(a->acc_sets, r.acc) << r.f;
  }
}

TEST(Translate, TooManyPropositions) {
  std::vector<ltl::formula> ps;
  for (int i = 0; i < 65; ++i) ps.push_back(ltl::formula::ap("p" + std::to_string(i)));
  auto a = translate(ltl::formula::eventually(ltl::formula::conj(ps)));
  ASSERT_FALSE(a.has_value());
  EXPECT_EQ(a.error().code, errc::limit_exceeded);
  EXPECT_NE(a.error().message.find("64"), std::string::npos);
}

TEST(Translate, StateLimit) {
  // F(a & X F(b & X F(c ...))) nested gives many states; allow only 3.
  auto a = translate(parse("F(a & X F(b & X F(c & X F d)))"), limits{.max_states = 3});
  ASSERT_FALSE(a.has_value());
  EXPECT_EQ(a.error().code, errc::limit_exceeded);
}

// The automaton of f accepts a random lasso exactly when f holds on it (10,000 formulas).
TEST(Translate, DifferentialAgainstLassoSemantics) {
  std::mt19937_64 rng(20261213);
  ltl::random_options opts;
  const std::vector<std::string> aps = {"a", "b", "c"};
  opts.propositions = aps;
  std::size_t accepted = 0, total = 0;
  for (int i = 0; i < 10000; ++i) {
    opts.size = 4 + static_cast<std::size_t>(i % 12);
    const ltl::formula f = ltl::random_formula(rng, opts);
    auto a = translate(f);
    ASSERT_TRUE(a.has_value()) << ltl::to_string(f) << ": " << a.error().what();
    for (int k = 0; k < 4; ++k) {
      const ltl::lasso w = ltl::random_lasso(rng, aps, 3, 3);
      const bool expected = ltl::holds(f, w);
      ASSERT_EQ(accepts(*a, w), expected) << ltl::to_string(f) << " on " << ltl::to_string(w);
      accepted += expected;
      ++total;
    }
  }
  // Both answers occur often (the test would be vacuous otherwise).
  EXPECT_GT(accepted, total / 5);
  EXPECT_LT(accepted, total - total / 5);
}

TEST(Translate, ReductionsKeepTheLanguage) {
  std::mt19937_64 rng(7);
  ltl::random_options opts;
  for (int i = 0; i < 500; ++i) {
    opts.size = 10;
    const ltl::formula f = ltl::random_formula(rng, opts);
    auto raw = translate(f, {}, translate_options{.simplify = false, .reduce = false});
    auto red = translate(f);
    ASSERT_TRUE(raw && red);
    EXPECT_LE(red->num_states(), raw->num_states());
    for (int k = 0; k < 5; ++k) {
      const ltl::lasso w = ltl::random_lasso(rng, opts.propositions, 3, 3);
      ASSERT_EQ(accepts(*raw, w), accepts(*red, w)) << ltl::to_string(f);
    }
  }
}

}  // namespace
}  // namespace cottl::automata
