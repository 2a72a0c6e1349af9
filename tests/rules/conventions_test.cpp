#include "cottl/rules/conventions.hpp"

#include <gtest/gtest.h>

namespace cottl::rules {
namespace {

nlp::domain small(std::map<std::string, std::string> conv) {
  nlp::domain d;
  d.name = "test";
  d.syntax = ltl::syntax::prefix;
  d.style = ltl::notation::prefix;
  d.propositions = {{"S", {"scan"}}, {"A", {"all blocks"}}, {"R", {"red"}}, {"B", {"blue"}}};
  d.conventions = std::move(conv);
  return d;
}

TEST(conventions, defaults_are_the_natural_readings) {
  auto c = read_conventions(small({}));
  ASSERT_TRUE(c) << c.error().what();
  EXPECT_EQ(c->avoid, avoid_reading::always);
  EXPECT_FALSE(c->ordered_and);
  EXPECT_FALSE(c->path_and_either);
  EXPECT_FALSE(c->task_template.valid());
  EXPECT_EQ(c->avoid_origin, "default");
}

TEST(conventions, read_from_the_domain) {
  auto c = read_conventions(small({{"avoid", "at_goal"},
                                   {"ordered_and", "true"},
                                   {"path_and", "either"},
                                   {"task_template", "G & U S ! slot F slot"},
                                   {"task_default", "A"}}));
  ASSERT_TRUE(c) << c.error().what();
  EXPECT_EQ(c->avoid, avoid_reading::at_goal);
  EXPECT_EQ(c->avoid_origin, "domain");
  EXPECT_TRUE(c->ordered_and);
  EXPECT_TRUE(c->path_and_either);
  ASSERT_TRUE(c->task_template.valid());
  EXPECT_EQ(c->task_default, "A");
}

TEST(conventions, errors_name_the_key) {
  for (const auto& [key, value] : std::map<std::string, std::string>{
           {"avoid", "sometimes"},
           {"ordered_and", "maybe"},
           {"path_and", "both"},
           {"task_template", "G & U S"},
           {"task_default", "Q"},
           {"no_such_key", "x"}}) {
    auto c = read_conventions(small({{key, value}}));
    ASSERT_FALSE(c) << key;
    EXPECT_NE(c.error().where.find(key), std::string::npos) << c.error().where;
  }
  auto no_slot = read_conventions(small({{"task_template", "G & U S ! A F A"}}));
  ASSERT_FALSE(no_slot);
  EXPECT_NE(no_slot.error().message.find("slot"), std::string::npos);
}

}  // namespace
}  // namespace cottl::rules
