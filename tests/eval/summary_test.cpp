#include "cottl/eval/summary.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace cottl::eval {
namespace {

result_row row(int run, std::size_t line, const char* verdict, const char* structure,
               const char* kind = "") {
  result_row r;
  r.run = run;
  r.line = line;
  r.verdict = verdict;
  r.structure = structure;
  r.error_kind = kind;
  r.instruction = "instruction " + std::to_string(line);
  r.lifted = "lifted " + std::to_string(line % 2);
  return r;
}

TEST(summary, mean_and_sample_stddev_over_runs) {
  // Run 1: 3 of 4 correct; run 2: 1 of 4; run 3: 2 of 4.
  std::vector<result_row> rows;
  const char* v[3][4] = {{"correct", "correct", "correct", "wrong"},
                         {"correct", "wrong", "no_answer", "wrong"},
                         {"correct", "undecided", "correct", "wrong"}};
  for (int r = 0; r < 3; ++r) {
    for (int l = 0; l < 4; ++l) {
      rows.push_back(row(r + 1, static_cast<std::size_t>(l + 1), v[r][l], l < 2 ? "F p1" : "G p1",
                         std::string(v[r][l]) == "wrong" ? "wrong_operator" : ""));
    }
  }
  const summary s = summarize_rows(rows, 3, 4);
  ASSERT_EQ(s.runs.size(), 3u);
  EXPECT_DOUBLE_EQ(s.runs[0].accuracy, 0.75);
  EXPECT_DOUBLE_EQ(s.runs[1].accuracy, 0.25);
  EXPECT_DOUBLE_EQ(s.runs[2].accuracy, 0.5);
  EXPECT_DOUBLE_EQ(s.mean, 0.5);
  EXPECT_DOUBLE_EQ(s.stddev, 0.25);  // sqrt((0.0625 + 0.0625 + 0) / 2)
  EXPECT_EQ(s.correct, 6u);
  EXPECT_EQ(s.wrong, 4u);
  EXPECT_EQ(s.no_answer, 1u);
  EXPECT_EQ(s.undecided, 1u);
  EXPECT_EQ(s.total, 12u);
  EXPECT_TRUE(s.complete);
  EXPECT_EQ(s.distinct_lifted, 2u);
  ASSERT_EQ(s.errors.size(), 1u);
  EXPECT_EQ(s.errors[0].count, 4u);
  EXPECT_EQ(s.errors[0].examples.size(), 3u);
  ASSERT_EQ(s.structures.size(), 2u);
}

TEST(summary, missing_rows_make_it_incomplete) {
  const summary s = summarize_rows({row(1, 1, "correct", "F p1")}, 2, 3);
  EXPECT_FALSE(s.complete);
  EXPECT_EQ(s.runs[1].total, 0u);
  EXPECT_DOUBLE_EQ(s.runs[1].accuracy, 0.0);
}

TEST(summary, json_has_the_required_fields_and_round_trips) {
  std::vector<result_row> rows{row(1, 1, "correct", "F p1"), row(1, 2, "wrong", "F p1", "other")};
  summary s = summarize_rows(rows, 1, 2);
  s.gold_unparseable = 3;
  const nlohmann::json j = to_json(s);
  for (const char* key : {"accuracy", "correct", "total", "gold_unparseable", "runs"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_DOUBLE_EQ(j["accuracy"].get<double>(), 0.5);
  EXPECT_EQ(j["runs"][0]["correct"], 1);
  EXPECT_EQ(j["runs"][0]["total"], 2);
  EXPECT_EQ(j["runs"][0]["gold_unparseable"], 3);
  const summary back = summary_from_json(j);
  EXPECT_EQ(back.correct, 1u);
  EXPECT_EQ(back.gold_unparseable, 3u);
  EXPECT_EQ(back.runs.size(), 1u);
  EXPECT_EQ(back.errors.size(), 1u);
  EXPECT_EQ(to_json(back)["structures"], j["structures"]);
}

TEST(summary, text_names_the_unscored_lines) {
  summary s = summarize_rows({row(1, 1, "correct", "F p1")}, 1, 1);
  s.problems.push_back({9, "gold_unparseable", "column 7: unexpected 's'", "F ( a s& b )"});
  const std::string text = to_text(s);
  EXPECT_NE(text.find("line 9: gold_unparseable"), std::string::npos);
  EXPECT_NE(text.find("100.0 ± 0.0"), std::string::npos);
}

}  // namespace
}  // namespace cottl::eval
