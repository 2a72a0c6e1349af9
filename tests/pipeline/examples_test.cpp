// The few-shot examples of the built-in domains: six each, every formula valid for the checker,
// and together they cover every formula structure of the development data.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "cottl/ltl/parse.hpp"
#include "cottl/nlp/domain.hpp"
#include "cottl/pipeline/verify.hpp"

namespace cottl::pipeline {
namespace {

/// A formula's structure: every proposition written `p`, `&`/`|` operands in sorted order
/// (so that the canonical operand order of different names does not split a structure).
std::string shape(ltl::formula f) {
  if (f.is(ltl::op::ap)) return "p";
  std::vector<std::string> parts;
  for (ltl::formula g : f.operands()) parts.push_back(shape(g));
  if (f.is(ltl::op::conj) || f.is(ltl::op::disj)) std::sort(parts.begin(), parts.end());
  std::string s = std::string("(") + ltl::to_string(f.kind());
  for (const auto& x : parts) s += " " + x;
  return s + ")";
}

class BuiltInExamples : public ::testing::TestWithParam<const char*> {};

TEST_P(BuiltInExamples, SixValidExamplesWithReasoning) {
  auto d = nlp::load_domain(GetParam());
  ASSERT_TRUE(d) << d.error().what();
  ASSERT_EQ(d->examples.size(), 6u);
  for (const auto& e : d->examples) {
    const auto c = check_answer(*d, e.formula);
    EXPECT_EQ(c.kind, check_kind::ok) << e.instruction << ": " << c.message;
    EXPECT_FALSE(e.roles.empty()) << e.instruction;
    EXPECT_FALSE(e.subgoals.empty()) << e.instruction;
    EXPECT_FALSE(e.explanation.empty()) << e.instruction;
    EXPECT_FALSE(e.rationale.empty()) << e.instruction;
  }
}

TEST_P(BuiltInExamples, CoverEveryFrequentStructureOfTheDevData) {
  const auto file = std::filesystem::path(COTTL_DATASETS_DIR) / (std::string(GetParam()) + ".txt");
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "datasets not found at " << COTTL_DATASETS_DIR;
  auto d = nlp::load_domain(GetParam());
  ASSERT_TRUE(d) << d.error().what();
  std::set<std::string> covered;
  for (const auto& e : d->examples) {
    auto f = ltl::parse_formula(e.formula, d->parse_options());
    ASSERT_TRUE(f) << e.formula;
    covered.insert(shape(*f));
  }
  std::map<std::string, std::size_t> seen;
  std::size_t lines = 0;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    const auto semi = line.rfind(';');
    if (semi == std::string::npos) continue;
    auto f = ltl::parse_formula(line.substr(semi + 1), d->parse_options());
    if (!f) continue;  // the data has a few gold formulas that do not parse
    ++seen[shape(*f)];
    ++lines;
  }
  ASSERT_GT(lines, 0u);
  for (const auto& [s, n] : seen) {
    if (n * 100 >= lines) {
      EXPECT_TRUE(covered.count(s)) << s << " (" << n << " of " << lines << " lines)";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Domains, BuiltInExamples,
                         ::testing::Values("drone_plan", "clean_up", "pick_and_place"));

}  // namespace
}  // namespace cottl::pipeline
