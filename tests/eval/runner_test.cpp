#include "cottl/eval/runner.hpp"

#include <map>
#include <set>

#include <gtest/gtest.h>

#include "cottl/eval/scripted.hpp"
#include "cottl/eval/summary.hpp"
#include "cottl/ltl/parse.hpp"
#include "cottl/ltl/print.hpp"
#include "eval_fixture.hpp"

namespace cottl::eval {
namespace {

struct fixture : ::testing::Test {
  nlp::domain d = testing::rooms_domain();
  nlp::grounder g{d};
  dataset data = *parse_dataset(testing::small_dataset, "small", d.parse_options());
  checker check = automata_checker();

  scripted_translator script() const {
    std::map<std::string, std::string, std::less<>> answers;
    std::string_view text = testing::small_script;
    while (!text.empty()) {
      const auto end = text.find('\n');
      const auto line = text.substr(0, end);
      const auto at = line.rfind(';');
      answers[std::string(line.substr(0, at))] = std::string(line.substr(at + 1));
      text.remove_prefix(end + 1);
    }
    return scripted_translator(std::move(answers), d.parse_options());
  }

  summary figures(const store& db, int runs) const {
    auto s = summarize(data, db, runs);
    EXPECT_TRUE(s) << s.error().what();
    return *s;
  }
};

std::map<std::pair<int, std::size_t>, std::pair<std::string, std::string>> verdicts(const store& db) {
  std::map<std::pair<int, std::size_t>, std::pair<std::string, std::string>> out;
  const auto rows = db.rows();
  for (const auto& r : *rows) out[{r.run, r.line}] = {r.verdict, r.prediction};
  return out;
}

TEST_F(fixture, the_small_dataset_has_exactly_known_figures) {
  const scripted_translator t = script();
  auto db = store::open(":memory:");
  ASSERT_TRUE(db);
  const auto stats = run_evaluation(data, t, &g, *db, check, {.runs = 2});
  ASSERT_TRUE(stats) << stats.error().what();
  EXPECT_EQ(stats->todo, 22u);
  EXPECT_EQ(stats->written, 22u);
  EXPECT_EQ(stats->cache_hits, 4u);        // lines 2 and 11 reuse line 1's lifted answer
  EXPECT_EQ(stats->translator_calls, 18u);
  EXPECT_EQ(t.calls(), 18u);

  const summary s = figures(*db, 2);
  EXPECT_EQ(s.lines, 13u);
  EXPECT_EQ(s.usable, 11u);
  EXPECT_EQ(s.gold_unparseable, 1u);
  EXPECT_EQ(s.malformed, 1u);
  ASSERT_EQ(s.problems.size(), 2u);
  EXPECT_EQ(s.problems[0].line, 8u);
  EXPECT_EQ(s.problems[1].line, 9u);
  ASSERT_EQ(s.runs.size(), 2u);
  for (const run_figures& f : s.runs) {
    EXPECT_EQ(f.correct, 4u);
    EXPECT_EQ(f.wrong, 6u);
    EXPECT_EQ(f.no_answer, 1u);
    EXPECT_EQ(f.undecided, 0u);
    EXPECT_EQ(f.total, 11u);
    EXPECT_EQ(f.cached, 2u);
    EXPECT_DOUBLE_EQ(f.accuracy, 4.0 / 11.0);
  }
  EXPECT_EQ(s.correct, 8u);
  EXPECT_EQ(s.total, 22u);
  EXPECT_DOUBLE_EQ(s.accuracy, 4.0 / 11.0);
  EXPECT_DOUBLE_EQ(s.mean, 4.0 / 11.0);
  EXPECT_DOUBLE_EQ(s.stddev, 0.0);
  EXPECT_TRUE(s.complete);
  EXPECT_EQ(s.cache_saved, 4u);
  EXPECT_EQ(s.distinct_lifted, 9u);

  std::map<std::string, std::size_t> kinds;
  for (const auto& k : s.errors) kinds[k.kind] = k.count;
  EXPECT_EQ(kinds, (std::map<std::string, std::size_t>{{"wrong_nesting", 2},
                                                      {"wrong_operator", 2},
                                                      {"missing_constraint", 2},
                                                      {"wrong_proposition", 2},
                                                      {"extra_constraint", 2},
                                                      {"other", 2}}));
  // Lines 1, 2, 11 and 13 share the structure F p1; 13 is wrong.
  const auto fp1 = std::find_if(s.structures.begin(), s.structures.end(),
                                [](const auto& st) {
                                  return st.shape == ltl::to_string(*ltl::parse_formula("F p1"));
                                });
  ASSERT_NE(fp1, s.structures.end());
  EXPECT_EQ(fp1->total, 8u);
  EXPECT_EQ(fp1->correct, 6u);

  const auto rows = *db->rows(1);
  const auto row4 = std::find_if(rows.begin(), rows.end(), [](const auto& r) { return r.line == 4; });
  ASSERT_NE(row4, rows.end());
  EXPECT_EQ(row4->verdict, verdict_no_answer);
  EXPECT_NE(row4->failure.find("the backend is down"), std::string::npos);
}

TEST_F(fixture, cached_answers_equal_what_the_translator_says_and_no_cache_asks_every_line) {
  const scripted_translator cached_t = script();
  const scripted_translator direct_t = script();
  auto a = store::open(":memory:");
  auto b = store::open(":memory:");
  ASSERT_TRUE(run_evaluation(data, cached_t, &g, *a, check, {.runs = 1}));
  ASSERT_TRUE(run_evaluation(data, direct_t, &g, *b, check, {.runs = 1, .use_cache = false}));
  EXPECT_EQ(cached_t.calls(), 9u);
  EXPECT_EQ(direct_t.calls(), 11u);
  EXPECT_EQ(verdicts(*a), verdicts(*b));
  EXPECT_EQ(figures(*b, 1).cache_saved, 0u);
}

TEST_F(fixture, the_cache_substitutes_the_propositions_of_each_instruction) {
  // A backend that is not compositional: its own answer for the green line would be G green,
  // but the cache serves line 1's lifted answer with green substituted (the design's premise).
  std::map<std::string, std::string, std::less<>> answers{{"go to the red room", "F red"},
                                                          {"go to the green room", "G green"}};
  const scripted_translator t(answers, d.parse_options());
  const auto small = *parse_dataset("go to the red room;F red\ngo to the green room;F green\n",
                                    "two", d.parse_options());
  auto db = store::open(":memory:");
  ASSERT_TRUE(run_evaluation(small, t, &g, *db, check, {.runs = 1}));
  const auto rows = *db->rows();
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].prediction, ltl::to_string(*ltl::parse_formula("F green")));
  EXPECT_TRUE(rows[1].cached);
  EXPECT_NE(rows[1].reasoning.find("line 1"), std::string::npos);
  EXPECT_EQ(t.calls(), 1u);
}

TEST_F(fixture, many_jobs_give_the_same_rows_and_still_ask_once_per_lifted_form) {
  const scripted_translator t1 = script();
  const scripted_translator t4 = script();
  auto a = store::open(":memory:");
  auto b = store::open(":memory:");
  ASSERT_TRUE(run_evaluation(data, t1, &g, *a, check, {.runs = 3, .jobs = 1}));
  ASSERT_TRUE(run_evaluation(data, t4, &g, *b, check, {.runs = 3, .jobs = 4}));
  EXPECT_EQ(verdicts(*a), verdicts(*b));
  EXPECT_EQ(t4.calls(), 27u);
}

TEST_F(fixture, an_interrupted_run_resumes_without_recomputing_and_ends_with_the_same_figures) {
  const scripted_translator whole_t = script();
  auto whole = store::open(":memory:");
  ASSERT_TRUE(run_evaluation(data, whole_t, &g, *whole, check, {.runs = 2}));

  const scripted_translator t = script();
  auto db = store::open(":memory:");
  std::atomic<bool> stop{false};
  // Raise the stop flag from inside the 6th translator call, as Ctrl-C would mid-run.
  struct stopping final : nlp::translator {
    const scripted_translator& inner;
    std::atomic<bool>& stop;
    stopping(const scripted_translator& i, std::atomic<bool>& s) : inner(i), stop(s) {}
    std::string_view name() const noexcept override { return "stopping"; }
    nlp::translation translate(std::string_view text) const override {
      if (inner.calls() == 5) stop = true;
      return inner.translate(text);
    }
  } stopper(t, stop);
  const auto part = run_evaluation(data, stopper, &g, *db, check, {.runs = 2, .stop = &stop});
  ASSERT_TRUE(part);
  EXPECT_TRUE(part->interrupted);
  EXPECT_GE(part->written, 6u);
  EXPECT_LT(part->written, 22u);
  const std::size_t calls_before = t.calls();

  const auto rest = run_evaluation(data, t, &g, *db, check, {.runs = 2});
  ASSERT_TRUE(rest);
  EXPECT_FALSE(rest->interrupted);
  EXPECT_EQ(rest->resumed, part->written);
  EXPECT_EQ(rest->written + part->written, 22u);
  EXPECT_EQ(*db->row_count(), 22u);
  EXPECT_EQ(t.calls(), whole_t.calls());  // nothing asked twice
  EXPECT_GT(t.calls(), calls_before);
  EXPECT_EQ(verdicts(*db), verdicts(*whole));
  const summary s = figures(*db, 2), w = figures(*whole, 2);
  EXPECT_EQ(s.correct, w.correct);
  EXPECT_EQ(s.total, w.total);
  EXPECT_EQ(s.cache_saved, w.cache_saved);

  // A third call has nothing left to do.
  const auto none = run_evaluation(data, t, &g, *db, check, {.runs = 2});
  ASSERT_TRUE(none);
  EXPECT_EQ(none->todo, 0u);
  EXPECT_EQ(none->resumed, 22u);
}

TEST_F(fixture, more_runs_later_only_add_the_new_runs) {
  const scripted_translator t = script();
  auto db = store::open(":memory:");
  ASSERT_TRUE(run_evaluation(data, t, &g, *db, check, {.runs = 1}));
  const auto more = run_evaluation(data, t, &g, *db, check, {.runs = 3});
  ASSERT_TRUE(more);
  EXPECT_EQ(more->resumed, 11u);
  EXPECT_EQ(more->written, 22u);
}

TEST_F(fixture, score_marks_an_exhausted_check_undecided) {
  checker give_up;
  give_up.equivalent = [](ltl::formula, ltl::formula) -> result<bool> {
    return fail(errc::limit_exceeded, "too many states");
  };
  result_row row;
  nlp::translation answer;
  answer.value = *ltl::parse_formula("F red");
  score(row, answer, *ltl::parse_formula("G red"), give_up, ltl::notation::spot);
  EXPECT_EQ(row.verdict, verdict_undecided);
  EXPECT_NE(row.failure.find("too many states"), std::string::npos);
}

}  // namespace
}  // namespace cottl::eval
