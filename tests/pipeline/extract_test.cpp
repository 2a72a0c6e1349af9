// Final-formula extraction: a table of completions in the shapes models produce.

#include "cottl/pipeline/extract.hpp"

#include <gtest/gtest.h>

namespace cottl::pipeline {
namespace {

struct row {
  const char* completion;
  const char* expected;  ///< nullptr: none
};

TEST(Extract, Table) {
  const row rows[] = {
      {"Reasoning:\n1. goal\nFinal formula: F ( red_room )\nFINISH", "F ( red_room )"},
      {"Final formula: F ( red_room )", "F ( red_room )"},
      {"final formula:   `G & U S ! A F A`  ", "G & U S ! A F A"},
      {"**Final formula:** F a & G b.", "F a & G b"},
      {"**Final formula**: $F a$", "F a"},
      {"So the answer is F & R F Y.", "F & R F Y"},
      {"So the answer is: F ( b )", "F ( b )"},
      {"The answer is `F C`", "F C"},
      {"Answer: F B FINISH and some junk", "F B"},
      {"Final formula:\n\n  F ( a & F ( b ) )\n", "F ( a & F ( b ) )"},
      {"Formula: F x\nFinal formula: F y", "F y"},  // the most specific marker wins
      {"Final formula: F x\n...\nFinal formula: F z", "F z"},  // the last one
      {"I think it is `F ( blue_room )` here.", "F ( blue_room )"},
      {"F ( a )\n", "F ( a )"},
      {"LTL formula: \"Elm St\" U b", "\"Elm St\" U b"},
      {"Final formula: \"F a\"", "F a"},
      {"", nullptr},
      {"   \n \nFINISH", nullptr},
  };
  for (const row& r : rows) {
    const auto got = extract_formula(r.completion);
    if (r.expected == nullptr) {
      EXPECT_FALSE(got.has_value()) << r.completion << " -> " << got.value_or("");
    } else {
      ASSERT_TRUE(got.has_value()) << r.completion;
      EXPECT_EQ(*got, r.expected) << r.completion;
    }
  }
}

}  // namespace
}  // namespace cottl::pipeline
