#include "cottl/eval/error_kind.hpp"

#include <gtest/gtest.h>

#include "cottl/eval/runner.hpp"
#include "cottl/ltl/parse.hpp"

namespace cottl::eval {
namespace {

struct row {
  const char* prediction;
  const char* gold;
  error_kind expected;
};

// The classification table: one case per kind, and near misses between kinds.
const row table[] = {
    {"F blue", "F red", error_kind::wrong_proposition},
    {"F (b & F a)", "F (a & F b)", error_kind::wrong_proposition},
    {"a U c", "a U b", error_kind::wrong_proposition},
    {"G a", "F a", error_kind::wrong_operator},
    {"a W b", "a U b", error_kind::wrong_operator},
    {"a | b", "a & b", error_kind::wrong_operator},
    {"F a | G b", "F a & G b", error_kind::wrong_operator},
    {"G a & F b", "F a & G b", error_kind::wrong_proposition},
    {"F a & F b", "F (a & F b)", error_kind::wrong_nesting},
    {"G F a", "F G a", error_kind::wrong_operator},
    {"F (a & G b)", "F a & G b", error_kind::wrong_nesting},
    {"F a", "F a & G !b", error_kind::missing_constraint},
    {"F b", "F (a & F b)", error_kind::missing_constraint},
    {"F a & G !b", "F a", error_kind::extra_constraint},
    {"F a", "G !a", error_kind::other},
    {"X a", "F b", error_kind::other},
};

TEST(error_kind, classification_table) {
  const checker check = automata_checker();
  for (const row& r : table) {
    const auto p = ltl::parse_formula(r.prediction);
    const auto g = ltl::parse_formula(r.gold);
    ASSERT_TRUE(p && g) << r.prediction << " / " << r.gold;
    EXPECT_EQ(classify(*p, *g, check.implies), r.expected)
        << r.prediction << " for " << r.gold << ": got " << to_string(classify(*p, *g, check.implies));
  }
}

TEST(error_kind, without_implication_check_the_semantic_kinds_are_never_chosen) {
  const auto p = ltl::parse_formula("F a");
  const auto g = ltl::parse_formula("F a & G !b");
  EXPECT_EQ(classify(*p, *g, {}), error_kind::other);
}

TEST(error_kind, names_round_trip) {
  for (int k = 0; k <= static_cast<int>(error_kind::other); ++k) {
    const auto kind = static_cast<error_kind>(k);
    EXPECT_EQ(error_kind_from_string(to_string(kind)), kind);
  }
  EXPECT_EQ(error_kind_from_string("nonsense"), error_kind::other);
}

}  // namespace
}  // namespace cottl::eval
