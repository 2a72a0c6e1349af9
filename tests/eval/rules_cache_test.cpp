// The lifted cache with the offline rules backend on the three development files: every
// answer served from the cache (a lifted translation with the propositions substituted back)
// equals what the rules translator says for that instruction itself.

#include <filesystem>

#include <gtest/gtest.h>

#include "cottl/eval/runner.hpp"
#include "cottl/eval/summary.hpp"
#include "cottl/nlp/domain.hpp"
#include "cottl/rules/translator.hpp"

namespace cottl::eval {
namespace {

class rules_cache : public ::testing::TestWithParam<const char*> {};

TEST_P(rules_cache, cached_answers_equal_direct_answers) {
  const std::filesystem::path file =
      std::filesystem::path(COTTL_DATASETS_DIR) / (std::string(GetParam()) + ".txt");
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "datasets not found at " << COTTL_DATASETS_DIR;
  const auto d = nlp::load_domain(GetParam());
  ASSERT_TRUE(d) << d.error().what();
  const auto data = load_dataset(file, d->parse_options());
  ASSERT_TRUE(data) << data.error().what();
  const auto t = rules::rules_translator::make(*d);
  ASSERT_TRUE(t) << t.error().what();
  const nlp::grounder g(*d);
  const checker check = automata_checker();
  auto cached = store::open(":memory:");
  auto direct = store::open(":memory:");
  const auto a = run_evaluation(*data, **t, &g, *cached, check,
                                {.runs = 1, .jobs = 2, .backend_key = "rules", .style = d->style});
  const auto b = run_evaluation(*data, **t, &g, *direct, check,
                                {.runs = 1, .jobs = 2, .use_cache = false, .style = d->style});
  ASSERT_TRUE(a && b);
  // Every drone instruction names its rooms, so lifting must find shared forms there.
  if (std::string(GetParam()) == "drone_plan") EXPECT_GT(a->cache_hits, 0u);
  RecordProperty("cache_hits", static_cast<int>(a->cache_hits));
  EXPECT_EQ(b->cache_hits, 0u);
  EXPECT_EQ(a->translator_calls + a->cache_hits, b->translator_calls);
  const auto ra = cached->rows();
  const auto rb = direct->rows();
  ASSERT_EQ(ra->size(), rb->size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < ra->size(); ++i) {
    const result_row& x = (*ra)[i];
    const result_row& y = (*rb)[i];
    ASSERT_EQ(x.line, y.line);
    if (x.prediction != y.prediction || x.verdict != y.verdict) {
      ++differ;
      ADD_FAILURE() << GetParam() << ":" << x.line << " \"" << x.instruction << "\" cached "
                    << x.prediction << " (" << x.reasoning.substr(0, 60) << "), direct "
                    << y.prediction;
    }
  }
  EXPECT_EQ(differ, 0u);
}

INSTANTIATE_TEST_SUITE_P(dev, rules_cache,
                         ::testing::Values("drone_plan", "clean_up", "pick_and_place"));

}  // namespace
}  // namespace cottl::eval
