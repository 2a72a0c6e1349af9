// Voting by equivalence class, ties broken by the confidence score, and --strict ambiguity.

#include "cottl/pipeline/vote.hpp"

#include <gtest/gtest.h>

#include "cottl/ltl/parse.hpp"

namespace cottl::pipeline {
namespace {

std::vector<ltl::formula> parse_all(std::initializer_list<const char*> texts) {
  std::vector<ltl::formula> out;
  for (const char* t : texts) {
    auto f = ltl::parse_formula(t);
    EXPECT_TRUE(f) << t;
    out.push_back(f ? *f : ltl::formula());
  }
  return out;
}

TEST(Vote, ThreeDifferentStringsTwoEquivalent) {
  // G a & G b and G (a & b) differ as strings and as syntax trees but are equivalent.
  const auto answers = parse_all({"F a", "G a & G b", "G (b & a)"});
  ASSERT_NE(answers[1], answers[2]);
  const auto v = vote(answers);
  ASSERT_TRUE(v) << v.error().what();
  ASSERT_EQ(v->classes.size(), 2u);
  EXPECT_FALSE(v->tie);
  const candidate& win = v->classes[v->winner];
  EXPECT_EQ(win.value, answers[1]);
  EXPECT_EQ(win.members, (std::vector<std::size_t>{1, 2}));
  EXPECT_DOUBLE_EQ(win.share, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(v->classes[1].share, 1.0 / 3.0);
}

TEST(Vote, UnanimousIsFullConfidence) {
  const auto answers = parse_all({"!a U b", "(!a) U (b)", "! ( a ) U ( b )"});
  const auto v = vote(answers);
  ASSERT_TRUE(v);
  ASSERT_EQ(v->classes.size(), 1u);
  EXPECT_DOUBLE_EQ(v->classes[0].share, 1.0);
}

TEST(Vote, ConfidenceScoreCountsSymbolsAcrossAnswers) {
  const auto answers = parse_all({"F (a & F c)", "F (a & F b)", "F (b & F a)"});
  // F (a & F b): F in 3/3, & in 3/3, a in 3/3, b in 2/3 -> 11/12.
  EXPECT_NEAR(confidence_score(answers[1], answers), 11.0 / 12.0, 1e-12);
  // F (a & F c): c in 1/3 -> 10/12.
  EXPECT_NEAR(confidence_score(answers[0], answers), 10.0 / 12.0, 1e-12);
  EXPECT_DOUBLE_EQ(confidence_score(answers[0], {}), 0.0);
}

TEST(Vote, TieResolvedByConfidenceScore) {
  // Three classes of one; the first answer has the lowest score and must not win by position.
  const auto answers = parse_all({"F (a & F c)", "F (a & F b)", "F (b & F a)"});
  const auto v = vote(answers);
  ASSERT_TRUE(v) << v.error().what();
  EXPECT_EQ(v->classes.size(), 3u);
  EXPECT_TRUE(v->tie);
  const candidate& win = v->classes[v->winner];
  EXPECT_EQ(win.value, answers[1]);  // ties with answers[2] on score; the earlier one
  EXPECT_NEAR(win.score, 11.0 / 12.0, 1e-12);
  EXPECT_DOUBLE_EQ(win.share, 1.0 / 3.0);
}

TEST(Vote, StrictTieIsAnAmbiguityError) {
  const auto answers = parse_all({"F (a & F c)", "F (a & F b)", "F (b & F a)", "F (a & F b)",
                                  "F (b & F a)"});
  // Two classes of two: {1, 3}, {2, 4}; and one of one.
  const auto relaxed = vote(answers);
  ASSERT_TRUE(relaxed);
  EXPECT_TRUE(relaxed->tie);
  const auto v = vote(answers, {.strict = true});
  ASSERT_FALSE(v);
  EXPECT_EQ(v.error().code, errc::model);
  EXPECT_NE(v.error().message.find("ambiguous"), std::string::npos);
  EXPECT_NE(v.error().message.find("`F(a & Fb)` (40%)"), std::string::npos) << v.error().message;
  EXPECT_NE(v.error().message.find("(20%)"), std::string::npos);
  // A clear plurality is not ambiguous even when strict.
  EXPECT_TRUE(vote(parse_all({"F a", "F a", "F b"}), {.strict = true}));
}

TEST(Vote, NoAnswersIsAnError) { EXPECT_FALSE(vote({})); }

}  // namespace
}  // namespace cottl::pipeline
