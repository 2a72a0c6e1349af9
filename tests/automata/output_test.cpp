#include "cottl/automata/dot.hpp"
#include "cottl/automata/emptiness.hpp"
#include "cottl/automata/hoa.hpp"

#include <gtest/gtest.h>

#include "cottl/automata/translate.hpp"
#include "cottl/ltl/lasso.hpp"
#include "cottl/ltl/parse.hpp"

namespace cottl::automata {
namespace {

tgba automaton(std::string_view s) {
  auto a = translate(*ltl::parse_formula(s), {}, translate_options{.state_names = true});
  EXPECT_TRUE(a.has_value());
  return *a;
}

TEST(Hoa, GeneralizedBuchiHeaderAndBody) {
  const tgba a = automaton("G F a & G F b");
  const std::string h = to_hoa(a, "GF a & GF b");
  EXPECT_EQ(h.rfind("HOA: v1\n", 0), 0u);
  EXPECT_NE(h.find("States: " + std::to_string(a.num_states()) + "\n"), std::string::npos);
  EXPECT_NE(h.find("Start: 0\n"), std::string::npos);
  EXPECT_NE(h.find("AP: 2 \"a\" \"b\"\n"), std::string::npos);
  EXPECT_NE(h.find("acc-name: generalized-Buchi 2\n"), std::string::npos);
  EXPECT_NE(h.find("Acceptance: 2 Inf(0)&Inf(1)\n"), std::string::npos);
  EXPECT_NE(h.find("--BODY--\nState: 0"), std::string::npos);
  EXPECT_NE(h.find("[0&1] 0 {0 1}\n"), std::string::npos);
  EXPECT_NE(h.find("--END--\n"), std::string::npos);
}

TEST(Hoa, BuchiAndAllAndLabels) {
  EXPECT_NE(to_hoa(automaton("F a")).find("acc-name: Buchi\nAcceptance: 1 Inf(0)\n"),
            std::string::npos);
  EXPECT_NE(to_hoa(automaton("G a")).find("acc-name: all\nAcceptance: 0 t\n"), std::string::npos);
  EXPECT_EQ(hoa_label(cube{}), "t");
  EXPECT_EQ(hoa_label(cube{0b101, 0b010}), "0&!1&2");
}

TEST(Dot, Digraph) {
  const std::string d = to_dot(automaton("a U b"));
  EXPECT_EQ(d.rfind("digraph tgba {", 0), 0u);
  EXPECT_NE(d.find("init -> 0;"), std::string::npos);
  EXPECT_NE(d.find("label=\"b"), std::string::npos);
  EXPECT_NE(d.find("0 -> 0 [label=\"a\"]"), std::string::npos);
  EXPECT_EQ(d.back(), '\n');
}

TEST(Emptiness, RunsAreAcceptingAndWordsHold) {
  for (const char* s : {"G F a & G F b & G F !a", "F G (a & !b)", "a U (b & X c)", "G a"}) {
    const tgba a = automaton(s);
    auto r = find_accepting_run(a);
    ASSERT_TRUE(r.has_value() && r->has_value()) << s;
    std::uint32_t acc = 0;
    std::uint32_t at = a.initial;
    for (const auto& st : (*r)->prefix) {
      ASSERT_EQ(st.src, at);
      at = a.out[st.src][st.edge].dst;
    }
    const std::uint32_t loop_start = at;
    for (const auto& st : (*r)->cycle) {
      ASSERT_EQ(st.src, at);
      acc |= a.out[st.src][st.edge].acc;
      at = a.out[st.src][st.edge].dst;
    }
    EXPECT_EQ(at, loop_start) << s;
    EXPECT_EQ(acc & a.all_acc(), a.all_acc()) << s;
    EXPECT_TRUE(ltl::holds(*ltl::parse_formula(s), word_of(a, **r))) << s;
  }
  EXPECT_TRUE(*is_empty(automaton("F a & G !a")));
  EXPECT_TRUE(*is_empty(automaton("G F a & F G !a")));
}

}  // namespace
}  // namespace cottl::automata
