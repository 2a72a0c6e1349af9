// Tokenisation of noisy text: contractions written apart, stray punctuation, capitals, UTF-8.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cottl/nlp/ground.hpp"

namespace {

using cottl::nlp::tokenize;

std::string norms(std::string_view text) {
  std::string out;
  for (const auto& t : tokenize(text)) out += (out.empty() ? "" : " ") + t.norm;
  return out;
}

std::string lemmas(std::string_view text) {
  std::string out;
  for (const auto& t : tokenize(text)) out += (out.empty() ? "" : " ") + t.lemma;
  return out;
}

struct norm_case {
  const char* text;
  const char* norms;
};

class tokenize_norms : public ::testing::TestWithParam<norm_case> {};

TEST_P(tokenize_norms, table) { EXPECT_EQ(norms(GetParam().text), GetParam().norms); }

INSTANTIATE_TEST_SUITE_P(
    cases, tokenize_norms,
    ::testing::Values(
        norm_case{"Go to the Blue Room.", "go to the blue room ."},
        norm_case{"do n't enter", "do not enter"}, norm_case{"don't enter", "do not enter"},
        norm_case{"don t enter", "do not enter"}, norm_case{"dont enter", "do not enter"},
        norm_case{"it isn't blue", "it is not blue"},
        norm_case{"blocks that aren t red", "blocks that are not red"},
        norm_case{"you can't stay", "you can not stay"}, norm_case{"won't go", "will not go"},
        norm_case{"landmark one , then two", "landmark 1 , then 2"},
        norm_case{"room/landmark three", "room / landmark 3"},
        norm_case{"non-blue blocks", "non blue blocks"}, norm_case{"go -- now!!", "go -- now !!"},
        norm_case{"wait...then go", "wait ... then go"}, norm_case{"Joe's Diner", "joe's diner"},
        norm_case{"\u2018quoted\u2019 words", "quoted words"},
        norm_case{"Joe\u2019s diner", "joe's diner"},
        norm_case{"go \u201Cthere\u201D \u2014 fast", "go \u201C there \u201D \u2014 fast"},
        norm_case{"\u00C9COLE caf\u00E9", "ecole cafe"},
        norm_case{"na\u00EFve \u00F8ra \u00E6on", "naive ora \u00E6on"},
        norm_case{"No. 2 road, no 3 gate. No.", "number 2 road , number 3 gate . no ."},
        norm_case{"the 1st and 3rd floor", "the 1st and 3rd floor"}, norm_case{"  \t\n ", ""},
        norm_case{"", ""}));

TEST(tokenize, offsets_point_into_the_input) {
  const std::string text = "Don't  enter the RED room, ok?";
  const auto tokens = tokenize(text);
  ASSERT_FALSE(tokens.empty());
  for (const auto& t : tokens) {
    ASSERT_LE(t.begin, t.end);
    ASSERT_LE(t.end, text.size());
    EXPECT_EQ(text.substr(t.begin, t.end - t.begin), t.text);
  }
  EXPECT_EQ(tokens[0].text, "Do");
  EXPECT_EQ(tokens[1].text, "n't");
  EXPECT_EQ(tokens[1].norm, "not");
  EXPECT_TRUE(tokens[6].punct);  // ","
  EXPECT_EQ(tokens.back().norm, "?");
}

TEST(tokenize, lemmas) {
  EXPECT_EQ(lemmas("rooms floors boxes carries"), "room floor box carry");
  EXPECT_EQ(lemmas("going went moving entering avoiding visited stopped"),
            "go go move enter avoid visit stop");
  EXPECT_EQ(lemmas("taking placed leaving ignoring picking staying"),
            "take place leave ignore pick stay");
  EXPECT_EQ(lemmas("always red speed pass is was"), "always red speed pass be be");
  EXPECT_EQ(lemmas("colour theatre Grey"), "color theater gray");
}

TEST(tokenize, invalid_utf8_and_control_bytes_do_not_break_it) {
  const std::string text = std::string("go \xff\xfe to \x01 red") + '\0' + "room \xe2\x82";
  const auto tokens = tokenize(text);
  std::size_t covered = 0;
  for (const auto& t : tokens) {
    EXPECT_LE(t.end, text.size());
    covered += t.end - t.begin;
  }
  EXPECT_GT(covered, 0U);
  EXPECT_EQ(tokens.front().norm, "go");
}

}  // namespace
