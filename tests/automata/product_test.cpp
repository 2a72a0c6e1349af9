#include "cottl/automata/product.hpp"

#include <gtest/gtest.h>

#include "cottl/automata/translate.hpp"
#include "cottl/ltl/lasso.hpp"
#include "cottl/ltl/parse.hpp"

namespace cottl::automata {
namespace {

tgba automaton(std::string_view s) {
  auto f = ltl::parse_formula(s);
  EXPECT_TRUE(f.has_value()) << s;
  auto a = translate(*f);
  EXPECT_TRUE(a.has_value()) << s;
  return *a;
}

// A 4-room corridor: 0 (start) - 1 (red) - 2 (blue) - 3 (green), moves to neighbours or stay.
labelled_graph corridor() {
  labelled_graph g;
  g.labels = {{}, {"red"}, {"blue"}, {"green"}};
  g.succ = {{0, 1}, {0, 1, 2}, {1, 2, 3}, {2, 3}};
  g.initial = {0};
  return g;
}

// The word a graph lasso reads, for checking with the reference semantics.
ltl::lasso word(const labelled_graph& g, const graph_lasso& p) {
  ltl::lasso w;
  for (auto n : p.prefix) w.prefix.push_back(g.labels[n]);
  for (auto n : p.cycle) w.loop.push_back(g.labels[n]);
  return w;
}

void expect_valid_path(const labelled_graph& g, const graph_lasso& p) {
  ASSERT_FALSE(p.cycle.empty());
  std::vector<std::uint32_t> all = p.prefix;
  all.insert(all.end(), p.cycle.begin(), p.cycle.end());
  EXPECT_NE(std::find(g.initial.begin(), g.initial.end(), all.front()), g.initial.end());
  auto edge = [&](std::uint32_t a, std::uint32_t b) {
    return std::find(g.succ[a].begin(), g.succ[a].end(), b) != g.succ[a].end();
  };
  for (std::size_t i = 0; i + 1 < all.size(); ++i) EXPECT_TRUE(edge(all[i], all[i + 1]));
  EXPECT_TRUE(edge(p.cycle.back(), p.cycle.front()));
}

TEST(Product, FindsPlansThatSatisfyTheFormula) {
  const labelled_graph g = corridor();
  for (const char* s : {"F green", "F (blue & F red)", "G F red & G F green", "!blue U green",
                        "F G blue", "G (red -> F green)"}) {
    const tgba a = automaton(s);
    auto p = find_accepting_path(a, g);
    ASSERT_TRUE(p.has_value()) << s;
    if (std::string_view(s) == "!blue U green") {
      EXPECT_FALSE(p->has_value()) << "green is only reachable through blue";
      continue;
    }
    ASSERT_TRUE(p->has_value()) << s;
    expect_valid_path(g, **p);
    EXPECT_TRUE(ltl::holds(*ltl::parse_formula(s), word(g, **p))) << s;
  }
}

TEST(Product, ReachablePartAndErrors) {
  const labelled_graph g = corridor();
  auto p = make_product(automaton("F green"), g);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->initial.size(), 1u);
  EXPECT_GE(p->states.size(), 4u);
  EXPECT_EQ(p->states[p->initial[0]], (product_state{0, 0}));
  labelled_graph bad = g;
  bad.succ[1].push_back(9);
  auto e = make_product(automaton("F green"), bad);
  ASSERT_FALSE(e.has_value());
  EXPECT_EQ(e.error().code, errc::invalid_input);
  auto lim = find_accepting_path(automaton("G F red & G F green"), g, limits{.max_states = 2});
  ASSERT_FALSE(lim.has_value());
  EXPECT_EQ(lim.error().code, errc::limit_exceeded);
}

TEST(Product, LassoMembership) {
  const tgba a = automaton("G F a & F G !b");
  EXPECT_TRUE(accepts(a, ltl::lasso{{{"b"}}, {{"a"}, {}}}));
  EXPECT_FALSE(accepts(a, ltl::lasso{{}, {{"a", "b"}, {}}}));
  EXPECT_FALSE(accepts(a, ltl::lasso{{{"a"}}, {{}}}));
  // Propositions the automaton does not know are ignored.
  EXPECT_TRUE(accepts(a, ltl::lasso{{}, {{"a", "zzz"}}}));
}

}  // namespace
}  // namespace cottl::automata
