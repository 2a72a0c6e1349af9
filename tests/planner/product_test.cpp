#include "cottl/planner/product.hpp"

#include <gtest/gtest.h>

#include "cottl/ltl/lasso.hpp"
#include "cottl/ltl/parse.hpp"

namespace cottl::planner {
namespace {

using automata::cube;
using automata::tgba;

// s --1-- b --2-- a --1-- c --1-- s, and s --3-- a; d is an island.
constexpr const char* toy = R"(
start = "s"
[[region]]
id = "s"
[[region]]
id = "a"
propositions = ["a"]
[[region]]
id = "b"
propositions = ["b"]
[[region]]
id = "c"
propositions = ["c"]
[[region]]
id = "d"
propositions = ["d"]
[[move]]
from = "s"
to = "b"
[[move]]
from = "b"
to = "a"
cost = 2
[[move]]
from = "a"
to = "c"
[[move]]
from = "c"
to = "s"
[[move]]
from = "s"
to = "a"
cost = 3
)";

map toy_map() {
  auto m = parse_map(toy, "toy");
  EXPECT_TRUE(m) << m.error().what();
  return *m;
}

cube lit(unsigned i, bool positive = true) {
  return positive ? cube{std::uint64_t{1} << i, 0} : cube{0, std::uint64_t{1} << i};
}
cube both(cube x, cube y) { return {x.pos | y.pos, x.neg | y.neg}; }

// F p: wait in 0, then an accepting sink.
tgba eventually(const std::string& p) {
  tgba a;
  a.aps = {p};
  a.acc_sets = 1;
  a.out = {{{0, cube{}, 0}, {1, lit(0), 0}}, {{1, cube{}, 1}}};
  return a;
}

// F(p & F q).
tgba sequence(const std::string& p, const std::string& q) {
  tgba a;
  a.aps = {p, q};
  a.acc_sets = 1;
  a.out = {{{0, cube{}, 0}, {1, lit(0), 0}, {2, both(lit(0), lit(1)), 0}},
           {{1, cube{}, 0}, {2, lit(1), 0}},
           {{2, cube{}, 1}}};
  return a;
}

// !avoid U goal (with `global`: G !avoid & F goal).
tgba avoid_until(const std::string& avoid, const std::string& goal, bool global) {
  tgba a;
  a.aps = {avoid, goal};
  a.acc_sets = 1;
  const cube after = global ? lit(0, false) : cube{};
  a.out = {{{0, lit(0, false), 0}, {1, both(lit(1), global ? lit(0, false) : cube{}), 0}},
           {{1, after, 1}}};
  return a;
}

// G F p & G F q: one state, two acceptance sets.
tgba patrol(const std::string& p, const std::string& q) {
  tgba a;
  a.aps = {p, q};
  a.acc_sets = 2;
  a.out = {{{0, cube{}, 0}, {0, lit(0), 1}, {0, lit(1), 2}}};
  return a;
}

std::vector<std::string> ids(const map& m, const std::vector<std::uint32_t>& regions) {
  std::vector<std::string> out;
  for (std::uint32_t r : regions) out.push_back(m.regions[r].id);
  return out;
}

void expect_holds(const map& m, const region_lasso& run, std::string_view formula) {
  auto f = ltl::parse_formula(formula);
  ASSERT_TRUE(f) << f.error().what();
  EXPECT_TRUE(ltl::holds(*f, word_of(m, run))) << formula << " on " << ltl::to_string(word_of(m, run));
}

TEST(cheapest_lasso, reach_takes_the_cheapest_route) {
  const map m = toy_map();
  auto run = cheapest_lasso(m, eventually("a"));
  ASSERT_TRUE(run) << run.error().what();
  ASSERT_TRUE(run->found);
  EXPECT_EQ(ids(m, run->prefix), (std::vector<std::string>{"s", "c"}));
  EXPECT_EQ(ids(m, run->loop), (std::vector<std::string>{"a"}));
  EXPECT_DOUBLE_EQ(run->cost, 2.0);  // s-c, c-a, and a stay (free)
  expect_holds(m, *run, "F a");
}

TEST(cheapest_lasso, ordered_visits) {
  const map m = toy_map();
  auto run = cheapest_lasso(m, sequence("b", "a"));
  ASSERT_TRUE(run && run->found);
  EXPECT_EQ(ids(m, run->prefix), (std::vector<std::string>{"s", "b"}));
  EXPECT_EQ(ids(m, run->loop), (std::vector<std::string>{"a"}));
  EXPECT_DOUBLE_EQ(run->cost, 3.0);
  expect_holds(m, *run, "F (b & F a)");
  // The other order: a first (s-c-a, 2), then b (a-b, 2).
  auto back = cheapest_lasso(m, sequence("a", "b"));
  ASSERT_TRUE(back && back->found);
  EXPECT_EQ(ids(m, back->prefix), (std::vector<std::string>{"s", "c", "a"}));
  EXPECT_EQ(ids(m, back->loop), (std::vector<std::string>{"b"}));
  EXPECT_DOUBLE_EQ(back->cost, 4.0);
  expect_holds(m, *back, "F (a & F b)");
}

TEST(cheapest_lasso, avoid_until_and_global_avoidance) {
  const map m = toy_map();
  // Avoiding c until a: the direct move s-a (3) beats s-b-a (3, but two moves).
  auto until = cheapest_lasso(m, avoid_until("c", "a", false));
  ASSERT_TRUE(until && until->found);
  EXPECT_EQ(ids(m, until->prefix), (std::vector<std::string>{"s"}));
  EXPECT_EQ(ids(m, until->loop), (std::vector<std::string>{"a"}));
  EXPECT_DOUBLE_EQ(until->cost, 3.0);
  expect_holds(m, *until, "!c U a");
  auto global = cheapest_lasso(m, avoid_until("c", "a", true));
  ASSERT_TRUE(global && global->found);
  EXPECT_DOUBLE_EQ(global->cost, 3.0);
  for (std::uint32_t r : global->prefix) EXPECT_NE(m.regions[r].id, "c");
  for (std::uint32_t r : global->loop) EXPECT_NE(m.regions[r].id, "c");
  expect_holds(m, *global, "G !c & F a");
}

TEST(cheapest_lasso, patrol_two_rooms_forever) {
  const map m = toy_map();
  auto run = cheapest_lasso(m, patrol("a", "b"));
  ASSERT_TRUE(run && run->found);
  // s-b (1), then b-a-b (4) forever: 5, three moves.
  EXPECT_EQ(ids(m, run->prefix), (std::vector<std::string>{"s"}));
  EXPECT_EQ(ids(m, run->loop), (std::vector<std::string>{"b", "a"}));
  EXPECT_DOUBLE_EQ(run->cost, 5.0);
  EXPECT_EQ(run->moves, 3u);
  expect_holds(m, *run, "G F a & G F b");
}

TEST(cheapest_lasso, patrol_with_a_loop_through_the_start) {
  // Start in the loop: a-b and b-s are cheap, a-s dear. The best loop passes through s, so the
  // plan has no steps before the loop.
  map m;
  for (const char* id : {"s", "a", "b"}) m.regions.push_back(region{.id = id});
  m.regions[1].propositions = {"a"};
  m.regions[2].propositions = {"b"};
  m.moves = {{0, 1, 1.0, false}, {1, 2, 1.0, false}, {2, 0, 1.0, false}};
  ASSERT_TRUE(m.finish());
  auto run = cheapest_lasso(m, patrol("a", "b"));
  ASSERT_TRUE(run && run->found);
  EXPECT_DOUBLE_EQ(run->cost, 3.0);
  EXPECT_TRUE(run->prefix.empty());
  ASSERT_EQ(run->loop.size(), 3u);
  EXPECT_EQ(run->loop.front(), 0u);
  expect_holds(m, *run, "G F a & G F b");
}

TEST(cheapest_lasso, impossible_when_unreachable) {
  const map m = toy_map();
  auto run = cheapest_lasso(m, eventually("d"));
  ASSERT_TRUE(run);
  EXPECT_FALSE(run->found);
  EXPECT_EQ(run->stats.accepting_sccs, 0u);
  // Patrolling needs a move back: with directed moves only one way there is no loop.
  map one_way;
  for (const char* id : {"s", "a", "b"}) one_way.regions.push_back(region{.id = id});
  one_way.regions[1].propositions = {"a"};
  one_way.regions[2].propositions = {"b"};
  one_way.moves = {{0, 1, 1.0, true}, {1, 2, 1.0, true}};
  ASSERT_TRUE(one_way.finish());
  auto none = cheapest_lasso(one_way, patrol("a", "b"));
  ASSERT_TRUE(none);
  EXPECT_FALSE(none->found);
  // ...but reaching b is fine: stay there.
  auto reach = cheapest_lasso(one_way, sequence("a", "b"));
  ASSERT_TRUE(reach && reach->found);
  EXPECT_DOUBLE_EQ(reach->cost, 2.0);
}

TEST(cheapest_lasso, without_stays_an_ending_task_needs_a_real_loop) {
  const map m = toy_map();
  search_options o;
  o.allow_stay = false;
  auto run = cheapest_lasso(m, eventually("a"), o);
  ASSERT_TRUE(run && run->found);
  // s, then c-a back and forth: s-c, c-a, a-c (3); staying at a is not a move any more.
  EXPECT_EQ(ids(m, run->prefix), (std::vector<std::string>{"s"}));
  EXPECT_EQ(ids(m, run->loop), (std::vector<std::string>{"c", "a"}));
  EXPECT_DOUBLE_EQ(run->cost, 3.0);
  expect_holds(m, *run, "F a");
}

TEST(cheapest_lasso, product_limit_is_an_error) {
  const map g = grid_map(30, 30);
  search_options o;
  o.bounds.max_states = 100;
  auto run = cheapest_lasso(g, eventually("x"), o);
  ASSERT_FALSE(run);
  EXPECT_EQ(run.error().code, errc::limit_exceeded);
}

TEST(cheapest_lasso, grid_patrol_is_exact) {
  map g = grid_map(12, 9);
  label(g, 11, 8, "a");
  label(g, 11, 5, "b");
  auto run = cheapest_lasso(g, patrol("a", "b"));
  ASSERT_TRUE(run && run->found);
  // 11+5 to reach b, then 3 there and 3 back.
  EXPECT_DOUBLE_EQ(run->cost, 16.0 + 6.0);
  expect_holds(g, *run, "G F a & G F b");
  EXPECT_LT(run->stats.cycle_searches, run->stats.product_states);
}

}  // namespace
}  // namespace cottl::planner
