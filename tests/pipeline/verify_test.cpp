// The answer checker: syntax, propositions, satisfiability, validity, and its messages.

#include "cottl/pipeline/verify.hpp"

#include <gtest/gtest.h>

#include "pipeline/test_domain.hpp"

namespace cottl::pipeline {
namespace {

TEST(Verify, AcceptsAGoodFormula) {
  const auto d = testing::rooms_domain();
  const auto r = check_answer(d, "F ( red_room & F ( blue_room ) )");
  EXPECT_EQ(r.kind, check_kind::ok);
  EXPECT_TRUE(r.accepted());
  EXPECT_TRUE(r.value.valid());
  EXPECT_EQ(r.message, "ok");
}

TEST(Verify, RejectsWithMessagesForTheModel) {
  const auto d = testing::rooms_domain();
  struct row {
    const char* answer;
    check_kind kind;
    const char* says;
  };
  const row rows[] = {
      {"", check_kind::no_formula, "Final formula"},
      {"F ( red_room & ", check_kind::syntax, "does not parse"},
      {"F ( red_room & F ( kitchen ) )", check_kind::unknown_prop, "unknown proposition: kitchen"},
      {"F ( attic ) & F ( kitchen )", check_kind::unknown_prop, "attic, kitchen"},
      {"G ( red_room ) & F ( ! red_room )", check_kind::unsatisfiable, "unsatisfiable"},
      {"F ( blue_room ) | G ( ! blue_room )", check_kind::tautology, "tautology"},
  };
  for (const row& r : rows) {
    const auto got = check_answer(d, r.answer);
    EXPECT_EQ(got.kind, r.kind) << r.answer << ": " << got.message;
    EXPECT_FALSE(got.accepted()) << r.answer;
    EXPECT_NE(got.message.find(r.says), std::string::npos) << got.message;
  }
  // Unknown propositions name the allowed ones.
  EXPECT_NE(check_answer(d, "F kitchen").message.find("use only red_room, blue_room, green_room"),
            std::string::npos);
}

TEST(Verify, NoCheckSkipsTheSemanticChecks) {
  const auto d = testing::rooms_domain();
  const auto r = check_answer(d, "G ( red_room ) & F ( ! red_room )", {.semantic = false});
  EXPECT_EQ(r.kind, check_kind::ok);
  EXPECT_EQ(check_answer(d, "F ( kitchen )", {.semantic = false}).kind, check_kind::unknown_prop);
}

TEST(Verify, PrefixDomainsParsePrefix) {
  const auto d = testing::letters_domain();
  EXPECT_EQ(check_answer(d, "F & R F Y").kind, check_kind::ok);
  EXPECT_EQ(check_answer(d, "F ( R & F ( Y ) )").kind, check_kind::syntax);
  EXPECT_EQ(check_answer(d, "& F R G ! R").kind, check_kind::unsatisfiable);
}

}  // namespace
}  // namespace cottl::pipeline
