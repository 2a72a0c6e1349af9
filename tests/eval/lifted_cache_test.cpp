#include "cottl/eval/lifted_cache.hpp"

#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "cottl/ltl/parse.hpp"
#include "eval_fixture.hpp"

namespace cottl::eval {
namespace {

TEST(lift_instruction, replaces_mentions_by_placeholders_in_order_of_first_mention) {
  const auto d = testing::rooms_domain();
  const nlp::grounder g(d);
  const auto a = lift_instruction("Go to the red room, then the blue room and back to red", g);
  const auto b = lift_instruction("go to the green room , then the red and back to green", g);
  EXPECT_EQ(a.names, (std::vector<std::string>{"red", "blue"}));
  EXPECT_EQ(b.names, (std::vector<std::string>{"green", "red"}));
  EXPECT_EQ(a.text, b.text);
  EXPECT_NE(a.text.find("<p1>"), std::string::npos);
  EXPECT_NE(a.text.find("<p2>"), std::string::npos);
  EXPECT_EQ(a.text.find("red"), std::string::npos);
  const auto c = lift_instruction("stay out of the red room", g);
  EXPECT_NE(a.text, c.text);
}

TEST(lift_prediction, round_trips_through_the_placeholders) {
  const auto d = testing::rooms_domain();
  const nlp::grounder g(d);
  const auto red_blue = lift_instruction("go to the red room then the blue room", g);
  const auto green_red = lift_instruction("go to the green room then the red room", g);
  const auto p = ltl::parse_formula("F (red & F blue)");
  ASSERT_TRUE(p);
  const auto shape = lift_prediction(*p, red_blue);
  ASSERT_TRUE(shape);
  EXPECT_EQ(*shape, *ltl::parse_formula("F (p1 & F p2)"));
  EXPECT_EQ(unlift_prediction(*shape, red_blue), *p);
  EXPECT_EQ(unlift_prediction(*shape, green_red), *ltl::parse_formula("F (green & F red)"));
}

TEST(lift_prediction, propositions_the_instruction_does_not_mention_stay) {
  const auto d = testing::rooms_domain();
  const nlp::grounder g(d);
  const auto l = lift_instruction("go to the red room", g);
  const auto shape = lift_prediction(*ltl::parse_formula("F red & G !green"), l);
  ASSERT_TRUE(shape);
  EXPECT_EQ(*shape, *ltl::parse_formula("F p1 & G !green"));
  const auto blue = lift_instruction("go to the blue room", g);
  EXPECT_EQ(unlift_prediction(*shape, blue), *ltl::parse_formula("F blue & G !green"));
  // An unmentioned proposition named like a placeholder would be ambiguous: not cached.
  EXPECT_FALSE(lift_prediction(*ltl::parse_formula("F red & G !p2"), l));
}

TEST(lifted_cache, concurrent_workers_with_one_key_ask_once) {
  lifted_cache cache;
  std::atomic<int> asked{0}, served{0};
  std::vector<std::thread> pool;
  const auto shape = *ltl::parse_formula("F p1");
  for (int i = 0; i < 8; ++i) {
    pool.emplace_back([&] {
      if (auto hit = cache.lookup_or_claim("k", 1)) {
        EXPECT_EQ(hit->shape, shape);
        ++served;
      } else {
        ++asked;
        std::this_thread::yield();
        cache.fulfil("k", 1, cache_hit{shape, "why", 7});
      }
    });
  }
  for (auto& t : pool) t.join();
  EXPECT_EQ(asked.load(), 1);
  EXPECT_EQ(served.load(), 7);
  EXPECT_EQ(cache.size(), 1u);
}

TEST(lifted_cache, an_abandoned_claim_passes_to_the_next_worker_and_runs_are_separate) {
  lifted_cache cache;
  EXPECT_FALSE(cache.lookup_or_claim("k", 1));
  cache.abandon("k", 1);
  EXPECT_FALSE(cache.lookup_or_claim("k", 1));  // claimed again
  cache.fulfil("k", 1, cache_hit{*ltl::parse_formula("G p1"), "", 3});
  EXPECT_TRUE(cache.lookup_or_claim("k", 1));
  EXPECT_FALSE(cache.lookup_or_claim("k", 2));  // run 2 has its own entry
  cache.abandon("k", 2);
}

}  // namespace
}  // namespace cottl::eval
