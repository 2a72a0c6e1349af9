// Every pair of gold formulas within each dataset dev file: equivalence decided without error,
// gold formulas grouped into equivalence classes (the counts are printed).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cottl/automata/check.hpp"
#include "cottl/ltl/lasso.hpp"
#include "cottl/ltl/parse.hpp"
#include "cottl/ltl/print.hpp"

namespace cottl::automata {
namespace {

struct dataset {
  const char* file;
  ltl::syntax notation;
  std::vector<std::string> propositions;
};

std::string trimmed(std::string s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

class Datasets : public ::testing::TestWithParam<dataset> {};

TEST_P(Datasets, GoldFormulasFallIntoEquivalenceClasses) {
  const dataset& d = GetParam();
  const std::filesystem::path path = std::filesystem::path(COTTL_DATASETS_DIR) / d.file;
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "datasets not found at " << path;
  std::ifstream in(path);
  ltl::parse_options po;
  po.notation = d.notation;
  po.propositions = d.propositions;
  std::vector<ltl::formula> distinct;
  std::size_t lines = 0, unparsable = 0;
  std::string line;
  while (std::getline(in, line)) {
    if (trimmed(line).empty()) continue;
    ++lines;
    const auto semi = line.rfind(';');
    auto f = ltl::parse_formula(trimmed(semi == std::string::npos ? line : line.substr(semi + 1)), po);
    if (!f) {
      ++unparsable;
      continue;
    }
    if (std::find(distinct.begin(), distinct.end(), *f) == distinct.end()) distinct.push_back(*f);
  }
  std::vector<std::vector<ltl::formula>> classes;
  std::size_t checks = 0;
  for (const ltl::formula f : distinct) {
    bool placed = false;
    for (auto& c : classes) {
      auto e = equivalent(f, c.front());
      ++checks;
      ASSERT_TRUE(e.has_value()) << ltl::to_string(f) << " vs " << ltl::to_string(c.front())
                                 << ": " << e.error().what();
      if (e->equivalent) {
        c.push_back(f);
        placed = true;
        break;
      }
      ASSERT_TRUE(e->witness.has_value());
      ASSERT_NE(ltl::holds(f, *e->witness), ltl::holds(c.front(), *e->witness));
    }
    if (!placed) classes.push_back({f});
  }
  std::printf("[ dataset  ] %s: %zu lines, %zu gold unparsable, %zu distinct gold formulas, "
              "%zu equivalence classes (%zu equivalence checks)\n",
              d.file, lines, unparsable, distinct.size(), classes.size(), checks);
  for (const auto& c : classes) {
    if (c.size() > 1) {
      std::printf("             class of %zu: %s", c.size(), ltl::to_string(c[0]).c_str());
      for (std::size_t i = 1; i < c.size() && i < 4; ++i) {
        std::printf("  ==  %s", ltl::to_string(c[i]).c_str());
      }
      std::printf("\n");
    }
  }
  EXPECT_GT(classes.size(), 1u);
  EXPECT_LT(unparsable, lines / 10 + 1);
}

INSTANTIATE_TEST_SUITE_P(
    Dev, Datasets,
    ::testing::Values(dataset{"drone_plan.txt", ltl::syntax::infix, {}},
                      dataset{"clean_up.txt", ltl::syntax::prefix, {"B", "C", "R", "Y", "X", "Z"}},
                      dataset{"pick_and_place.txt", ltl::syntax::prefix,
                              {"S", "A", "R", "Y", "C", "B"}}),
    [](const auto& info) {
      std::string n = info.param.file;
      return n.substr(0, n.find('.'));
    });

}  // namespace
}  // namespace cottl::automata
