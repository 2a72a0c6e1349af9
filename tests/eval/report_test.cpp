#include "cottl/eval/report.hpp"

#include <unistd.h>

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

namespace cottl::eval {
namespace {

report_entry entry(const char* backend, const char* ablation, const char* dataset, double a1,
                   double a2) {
  report_entry e;
  e.backend = backend;
  e.prompt_style = "cot-tl";
  e.ablation = ablation;
  e.dataset = dataset;
  std::vector<result_row> rows;
  // 10 lines a run; a1*10 and a2*10 correct.
  for (int run = 1; run <= 2; ++run) {
    const int correct = static_cast<int>((run == 1 ? a1 : a2) * 10 + 0.5);
    for (int l = 1; l <= 10; ++l) {
      result_row r;
      r.run = run;
      r.line = static_cast<std::size_t>(l);
      r.structure = l % 2 ? "F p1" : "F (p1 & F p2)";
      r.verdict = l <= correct ? verdict_correct : verdict_wrong;
      r.error_kind = "wrong_nesting";
      rows.push_back(r);
    }
  }
  e.figures = summarize_rows(rows, 2, 10);
  return e;
}

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream b;
  b << in.rdbuf();
  return b.str();
}

TEST(report, markdown_rows_are_configurations_and_columns_are_datasets) {
  const std::vector<report_entry> entries{entry("gpt-4", "full", "drone", 0.8, 0.9),
                                          entry("gpt-4", "full", "clean_up", 0.7, 0.7),
                                          entry("gpt-4", "no-srl", "drone", 0.5, 0.6)};
  const std::string md = markdown_report(entries);
  EXPECT_NE(md.find("| Backend | Prompt style | Ablation | drone | clean_up |"), std::string::npos);
  EXPECT_NE(md.find("| gpt-4 | cot-tl | full | 85.0 ± 7.1 | 70.0 ± 0.0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| gpt-4 | cot-tl | no-srl | 55.0 ± 7.1 | – |"), std::string::npos) << md;
  EXPECT_EQ(percent_cell(0.8344, 0.0123), "83.4 ± 1.2");
}

TEST(report, csv_has_one_line_per_entry_with_per_run_columns) {
  const std::string csv = csv_report({entry("rules", "-", "drone", 0.8, 0.9)});
  std::istringstream in(csv);
  std::string header, line, extra;
  std::getline(in, header);
  std::getline(in, line);
  EXPECT_FALSE(std::getline(in, extra));
  EXPECT_NE(header.find(",run1,run2"), std::string::npos);
  EXPECT_EQ(line.rfind("rules,cot-tl,-,drone,2,0.850000,", 0), 0u) << line;
  EXPECT_NE(line.find(",0.800000,0.900000"), std::string::npos) << line;
}

TEST(report, svg_is_a_standalone_document_with_bars_per_dataset_and_structure) {
  const std::string svg = svg_chart({entry("rules", "-", "drone<&>", 0.8, 0.9)});
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
  EXPECT_NE(svg.find("drone&lt;&amp;&gt;"), std::string::npos);  // escaped
  EXPECT_EQ(svg.find("drone<&>"), std::string::npos);
  EXPECT_NE(svg.find("F (p1 &amp; F p2)"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
}

TEST(report, files_are_written_atomically_into_the_folder) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("cottl_eval_report_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  ASSERT_TRUE(write_report(dir, {entry("rules", "-", "drone", 0.8, 0.9)}));
  for (const char* f : {"report.md", "results.csv", "structures.csv", "accuracy.svg"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  }
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 4u);  // no temporary left behind
  EXPECT_NE(read(dir / "structures.csv").find("drone,F p1,"), std::string::npos);
  ASSERT_TRUE(write_atomically(dir / "report.md", "new"));
  EXPECT_EQ(read(dir / "report.md"), "new");
  std::filesystem::remove_all(dir);
  EXPECT_FALSE(write_atomically("/nonexistent/dir/x.md", "x"));
}

}  // namespace
}  // namespace cottl::eval
