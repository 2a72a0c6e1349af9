// The phrase compiler, match keys and the capped edit distance behind typo tolerance.

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

#include "nlp/lexicon_internal.hpp"

namespace {

using namespace cottl::nlp::detail;

TEST(lexicon, edit_distance_table) {
  EXPECT_EQ(edit_distance("purple", "purple", 2), 0U);
  EXPECT_EQ(edit_distance("purpel", "purple", 2), 1U);        // transposition
  EXPECT_EQ(edit_distance("rectanglular", "rectangular", 2), 1U);
  EXPECT_EQ(edit_distance("yelow", "yellow", 2), 1U);
  EXPECT_EQ(edit_distance("grene", "green", 2), 1U);          // transposition
  EXPECT_EQ(edit_distance("grwwn", "green", 2), 2U);          // two substitutions
  EXPECT_EQ(edit_distance("kitten", "sitting", 5), 3U);
  EXPECT_EQ(edit_distance("", "abc", 5), 3U);
  EXPECT_EQ(edit_distance("abcdefgh", "zzzzzzzz", 2), 3U);    // capped: cap + 1
  EXPECT_EQ(edit_distance("a", "abcdef", 1), 2U);
}

TEST(lexicon, match_keys) {
  EXPECT_EQ(match_key("first"), "1st");
  EXPECT_EQ(match_key("1st"), "1st");
  EXPECT_EQ(match_key("onest"), "1st");
  EXPECT_EQ(match_key("threerd"), "3rd");
  EXPECT_EQ(match_key("twond"), "2nd");
  EXPECT_EQ(match_key("second"), "2nd");
  EXPECT_EQ(match_key("room"), "room");
  EXPECT_EQ(match_key("honest"), "honest");  // not "ho" + "nest"
  EXPECT_TRUE(numeric_key("12"));
  EXPECT_TRUE(numeric_key("3rd"));
  EXPECT_FALSE(numeric_key("r2d2"));
  EXPECT_FALSE(numeric_key(""));
  EXPECT_TRUE(function_word("the"));
  EXPECT_FALSE(function_word("kitchen"));
}

TEST(lexicon, compile_phrase_forms) {
  auto plain = compile_phrase("Blue Rooms");
  ASSERT_TRUE(plain);
  EXPECT_TRUE(plain->context.empty());
  ASSERT_EQ(plain->body.size(), 2U);
  EXPECT_EQ(plain->body[0], slot_words{"blue"});
  EXPECT_EQ(plain->body[1], slot_words{"room"});

  auto alt = compile_phrase("landmark|marker one");
  ASSERT_TRUE(alt);
  EXPECT_EQ(alt->body[0], (slot_words{"landmark", "marker"}));
  EXPECT_EQ(alt->body[1], slot_words{"1"});

  auto ctx = compile_phrase("except|not ... blue room");
  ASSERT_TRUE(ctx);
  ASSERT_EQ(ctx->context.size(), 1U);
  EXPECT_EQ(ctx->context[0], (slot_words{"except", "not"}));
  EXPECT_EQ(ctx->body.size(), 2U);

  EXPECT_EQ(ctx->window, 6U);
  auto wide = compile_phrase("chair ...10 green room");
  ASSERT_TRUE(wide);
  EXPECT_EQ(wide->window, 10U);
  EXPECT_FALSE(compile_phrase("chair ...0 green"));
  EXPECT_FALSE(compile_phrase("chair ...99 green"));
  EXPECT_FALSE(compile_phrase("chair ...x green"));

  auto underscored = compile_phrase("red_room");
  ASSERT_TRUE(underscored);
  EXPECT_EQ(underscored->body.size(), 2U);

  EXPECT_FALSE(compile_phrase(""));
  EXPECT_FALSE(compile_phrase("... blue"));
  EXPECT_FALSE(compile_phrase("not ..."));
  EXPECT_FALSE(compile_phrase("a ... b ... c"));
  EXPECT_FALSE(compile_phrase("a|don't"));  // an alternative of two words
  EXPECT_FALSE(compile_phrase("a||b"));
}

TEST(lexicon, derived_words_and_users) {
  auto d = cottl::nlp::parse_domain(R"(name = "t"
syntax = "infix"
[[proposition]]
name = "red_room"
[[proposition]]
name = "blue_room"
[[proposition]]
name = "landmark_1"
)",
                                    "t.toml");
  ASSERT_TRUE(d) << d.error().what();
  const lexicon lex(*d);
  std::set<std::string> derived;
  for (const auto& e : lex.entries) {
    if (!e.derived) continue;
    derived.insert(e.phrase);
    EXPECT_NE(e.phrase, "room");  // shared by two propositions
    EXPECT_NE(e.phrase, "1");     // a short number never stands alone
  }
  // the distinctive words, and the names run together; "rr" are red room's initials (and
  // "br", though WordNet lists it, only where one goes: two letters WordNet lists are mostly
  // abbreviations); the numbered name with an ordinal, alone after an article, as letter and
  // number, and by the parts of its compound ("land mark 1", "lm1"), and with its number
  // first ("1 landmark", "number 1 landmark")
  for (const char* w : {"red", "blue", "landmark", "redroom", "blueroom", "rr", "1st landmark",
                        "l1", "lm1", "land mark 1", "1 landmark", "number 1 landmark"}) {
    EXPECT_TRUE(derived.contains(w)) << w;
  }
  for (const auto& e : lex.entries) {
    if (e.phrase == "br") EXPECT_TRUE(e.located);
  }
  EXPECT_TRUE(std::any_of(derived.begin(), derived.end(), [](const std::string& w) {
    return w.starts_with("the|") && w.ends_with(" 1st");
  }));
  // ("landmark" clipped before its number: "lan 1", "landm 1"; not "land 1", a verb of the
  // function words)
  EXPECT_TRUE(derived.contains("lan 1"));
  EXPECT_FALSE(derived.contains("land 1"));
  EXPECT_LE(derived.size(), 17U);
  const auto* room = lex.find("room");
  ASSERT_NE(room, nullptr);
  EXPECT_EQ(lex.users[*room].size(), 2U);
}

}  // namespace
