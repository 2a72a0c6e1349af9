#include "cottl/automata/check.hpp"

#include <gtest/gtest.h>

#include <random>

#include "cottl/ltl/lasso.hpp"
#include "cottl/ltl/parse.hpp"
#include "cottl/ltl/print.hpp"
#include "cottl/ltl/random.hpp"

namespace cottl::automata {
namespace {

ltl::formula parse(std::string_view s) {
  auto r = ltl::parse_formula(s);
  EXPECT_TRUE(r.has_value()) << s << ": " << (r ? "" : r.error().what());
  return r ? *r : ltl::formula::tt();
}

void expect_witness(ltl::formula f, ltl::formula g, const equivalence& e) {
  ASSERT_FALSE(e.equivalent);
  ASSERT_TRUE(e.witness.has_value());
  ASSERT_FALSE(e.witness->loop.empty());
  const bool hf = ltl::holds(f, *e.witness);
  const bool hg = ltl::holds(g, *e.witness);
  EXPECT_NE(hf, hg) << ltl::to_string(f) << " vs " << ltl::to_string(g) << " on "
                    << ltl::to_string(*e.witness);
  EXPECT_EQ(e.left_holds, hf);
}

struct row {
  const char* left;
  const char* right;
  bool equivalent;
};

const row table[] = {
    {"a U b", "b | (a & X(a U b))", true},
    {"G a", "!F !a", true},
    {"a W b", "(a U b) | G a", true},
    {"!(a U b)", "!b W (!a & !b)", true},
    {"a R b", "!(!a U !b)", true},
    {"a M b", "b U (a & b)", true},
    {"a R b", "b W (a & b)", true},
    {"a W b", "b R (a | b)", true},
    {"F F a", "F a", true},
    {"G F G F a", "G F a", true},
    {"F G F a", "G F a", true},
    {"X F a", "F X a", true},
    {"X (a U b)", "X a U X b", true},
    {"G (a & b)", "G a & G b", true},
    {"F (a | b)", "F a | F b", true},
    {"X (a & b)", "X a & X b", true},
    {"!X a", "X !a", true},
    {"F a", "true U a", true},
    {"G a", "false R a", true},
    {"a -> b", "!a | b", true},
    {"a <-> b", "(a -> b) & (b -> a)", true},
    {"a xor b", "!(a <-> b)", true},
    {"F G a & F G b", "F G (a & b)", true},
    {"G F a | G F b", "G F (a | b)", true},
    {"a U (a U b)", "a U b", true},
    {"(a U b) U b", "a U b", true},
    {"F (a U b)", "F b", true},
    {"G (a W b)", "G (a | b)", true},
    {"X G a", "G X a", true},
    {"a & X G a", "G a", true},
    {"F a", "a | X F a", true},
    {"G (a -> F b) & G F b", "G F b", true},
    {"F (a & F b)", "F a & F b", false},
    {"G F a & G F b", "G F (a & b)", false},
    {"a U b", "a W b", false},
    {"F G a", "G F a", false},
    {"X a", "a", false},
    {"G (a -> F b)", "G (a -> X b)", false},
    {"a U b", "b U a", false},
    {"F a", "G a", false},
    {"a R b", "a U b", false},
    {"a M b", "a W b", false},
    {"G (a | b)", "G a | G b", false},
    {"F (a & b)", "F a & F b", false},
    {"true", "false", false},
    {"G F a", "F a", false},
    {"!(a U b)", "!a U !b", false},
    {"F (a & X (b & X c))", "F (a & X b & X X c) & G !d", false},
};

TEST(Equivalent, TableOfKnownAnswers) {
  for (const row& r : table) {
    const ltl::formula f = parse(r.left);
    const ltl::formula g = parse(r.right);
    auto e = equivalent(f, g);
    ASSERT_TRUE(e.has_value()) << r.left << " vs " << r.right;
    EXPECT_EQ(e->equivalent, r.equivalent) << r.left << " vs " << r.right;
    if (!e->equivalent) expect_witness(f, g, *e);
    // Symmetric, and the witness side flips.
    auto back = equivalent(g, f);
    ASSERT_TRUE(back.has_value());
    EXPECT_EQ(back->equivalent, r.equivalent);
    if (!back->equivalent) expect_witness(g, f, *back);
  }
}

TEST(Check, SatisfiableValidImplies) {
  EXPECT_TRUE(*satisfiable(parse("F a & G !b")));
  EXPECT_FALSE(*satisfiable(parse("F a & G !a")));
  EXPECT_FALSE(*satisfiable(parse("G F a & F G !a")));
  EXPECT_FALSE(*satisfiable(parse("a U b & G !b")));
  EXPECT_TRUE(*valid(parse("G a | F !a")));
  EXPECT_TRUE(*valid(parse("(G F a -> F a)")));
  EXPECT_FALSE(*valid(parse("F a")));
  EXPECT_TRUE(*implies(parse("G a"), parse("F a")));
  EXPECT_TRUE(*implies(parse("a U b"), parse("F b")));
  EXPECT_FALSE(*implies(parse("F a"), parse("G a")));
  auto m = find_model(parse("G (a -> X !a) & G F a & F G !b"));
  ASSERT_TRUE(m.has_value() && m->has_value());
  EXPECT_TRUE(ltl::holds(parse("G (a -> X !a) & G F a & F G !b"), **m));
  auto none = find_model(parse("G (a <-> X !a) & G (a <-> X a)"));
  ASSERT_TRUE(none.has_value());
  EXPECT_FALSE(none->has_value());
}

TEST(Check, ModelsOfRandomFormulasHold) {
  std::mt19937_64 rng(11);
  ltl::random_options opts;
  int sat = 0;
  for (int i = 0; i < 2000; ++i) {
    opts.size = 5 + static_cast<std::size_t>(i % 15);
    const ltl::formula f = ltl::random_formula(rng, opts);
    auto m = find_model(f);
    ASSERT_TRUE(m.has_value()) << m.error().what();
    if (m->has_value()) {
      ++sat;
      ASSERT_TRUE(ltl::holds(f, **m)) << ltl::to_string(f) << " on " << ltl::to_string(**m);
    } else {
      // Unsatisfiable: no random lasso satisfies it.
      for (int k = 0; k < 20; ++k) {
        ASSERT_FALSE(ltl::holds(f, ltl::random_lasso(rng, opts.propositions, 3, 3)))
            << ltl::to_string(f);
      }
    }
  }
  EXPECT_GT(sat, 200);
  EXPECT_LT(sat, 1950);
}

// Every lasso over `aps` with |prefix| + |loop| <= max_len.
std::vector<ltl::lasso> all_lassos(const std::vector<std::string>& aps, std::size_t max_len) {
  std::vector<ltl::letter> letters;
  for (std::uint32_t v = 0; v < (1u << aps.size()); ++v) {
    ltl::letter l;
    for (std::size_t i = 0; i < aps.size(); ++i) {
      if ((v >> i) & 1u) l.insert(aps[i]);
    }
    letters.push_back(l);
  }
  std::vector<ltl::lasso> out;
  for (std::size_t len = 1; len <= max_len; ++len) {
    std::size_t words = 1;
    for (std::size_t i = 0; i < len; ++i) words *= letters.size();
    for (std::size_t code = 0; code < words; ++code) {
      std::vector<ltl::letter> w;
      std::size_t c = code;
      for (std::size_t i = 0; i < len; ++i) {
        w.push_back(letters[c % letters.size()]);
        c /= letters.size();
      }
      for (std::size_t p = 0; p < len; ++p) {
        out.push_back(ltl::lasso{{w.begin(), w.begin() + static_cast<std::ptrdiff_t>(p)},
                                 {w.begin() + static_cast<std::ptrdiff_t>(p), w.end()}});
      }
    }
  }
  return out;
}

// A formula equivalent to `f` but (usually) not syntactically: random known identities applied
// to random subformulas.
ltl::formula disguise(ltl::formula f, std::mt19937_64& rng) {
  using F = ltl::formula;
  using ltl::op;
  std::vector<F> ops;
  for (const F g : f.operands()) ops.push_back(disguise(g, rng));
  F r = f;
  if (f.is(op::conj) || f.is(op::disj)) {
    r = F::nary(f.kind(), ops);
  } else if (f.arity() == 1) {
    r = F::unary(f.kind(), ops[0]);
  } else if (f.arity() == 2) {
    r = F::binary(f.kind(), ops[0], ops[1]);
  }
  if (rng() % 3 != 0) return r;
  switch (r.kind()) {
    case op::until: return F::disj(r[1], F::conj(r[0], F::next(r)));
    case op::release: return F::neg(F::until(F::neg(r[0]), F::neg(r[1])));
    case op::weak_until: return F::disj(F::until(r[0], r[1]), F::always(r[0]));
    case op::strong_release: return F::until(r[1], F::conj(r[0], r[1]));
    case op::eventually: return F::disj(r[0], F::next(r));
    case op::always: return F::conj(r[0], F::next(r));
    case op::next: return F::neg(F::next(F::neg(r[0])));
    case op::implies: return F::disj(F::neg(r[0]), r[1]);
    default: return F::neg(F::neg(F::disj(r, F::conj(r, F::ap("b")))));
  }
}

// `equivalent` agrees with brute force over all short lassos on random pairs.
TEST(Equivalent, AgreesWithBruteForceOnShortLassos) {
  std::mt19937_64 rng(2026);
  const std::vector<std::string> two = {"a", "b"};
  const std::vector<std::string> three = {"a", "b", "c"};
  const auto lassos2 = all_lassos(two, 4);
  const auto lassos3 = all_lassos(three, 3);
  int equivalent_pairs = 0, different = 0;
  for (int i = 0; i < 400; ++i) {
    const bool small = i % 2 == 0;
    ltl::random_options opts;
    opts.propositions = small ? two : three;
    opts.size = 3 + static_cast<std::size_t>(i % 6);
    const ltl::formula f = ltl::random_formula(rng, opts);
    const ltl::formula g = i % 3 == 0 ? disguise(f, rng) : ltl::random_formula(rng, opts);
    auto e = equivalent(f, g);
    ASSERT_TRUE(e.has_value());
    bool brute_differs = false;
    for (const ltl::lasso& w : small ? lassos2 : lassos3) {
      if (ltl::holds(f, w) != ltl::holds(g, w)) {
        brute_differs = true;
        break;
      }
    }
    if (e->equivalent) {
      ++equivalent_pairs;
      EXPECT_FALSE(brute_differs) << ltl::to_string(f) << " vs " << ltl::to_string(g);
    } else {
      ++different;
      expect_witness(f, g, *e);
    }
    if (brute_differs) {
      EXPECT_FALSE(e->equivalent);
    }
  }
  EXPECT_GT(equivalent_pairs, 120);
  EXPECT_GT(different, 150);
}

// Conjunctions of response properties: 2^n states whose edges would multiply as 3^n cubes
// (n = 5 here; n = 7 takes seconds, see the module limitations).
TEST(Check, ManyResponsesStayFast) {
  std::string many;
  for (int i = 1; i <= 5; ++i) {
    many += (i > 1 ? " & " : "") + std::string("G(a") + std::to_string(i) + " -> F b" +
            std::to_string(i) + ")";
  }
  const ltl::formula f = parse(many);
  const ltl::formula g = parse(many + " & G(a1 -> X F b1)");
  auto e = equivalent(f, g, limits{.time = std::chrono::seconds(20)});
  ASSERT_TRUE(e.has_value()) << e.error().what();
  expect_witness(f, g, *e);
  auto same = equivalent(f, parse("G(a5 -> F b5) & " + many));
  ASSERT_TRUE(same.has_value());
  EXPECT_TRUE(same->equivalent);
}

TEST(Check, LimitsGiveClearErrors) {
  // A counter-like formula with many states, under a tiny state limit.
  const ltl::formula f = parse("G F a & G F b & G F c & G (a -> X (b U c)) & F G (d | X e)");
  auto r = satisfiable(f, limits{.max_states = 1});
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().code, errc::limit_exceeded);
  EXPECT_NE(r.error().message.find("state limit"), std::string::npos);
  auto t = equivalent(f, parse("G F (a & b)"), limits{.time = std::chrono::milliseconds(0)});
  if (!t) {
    EXPECT_EQ(t.error().code, errc::timeout);
  }
}

}  // namespace
}  // namespace cottl::automata
