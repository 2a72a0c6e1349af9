#pragma once
// Reports in the layout of the paper's results table: rows are backend × prompt style ×
// ablation, columns are datasets, cells are `mean ± σ` accuracy over runs. Plus a CSV and an
// SVG chart (accuracy per dataset, and per lifted structure).

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "cottl/base/error.hpp"
#include "cottl/eval/summary.hpp"

namespace cottl::eval {

/// One evaluation (one database) as a report sees it.
struct report_entry {
  std::string backend = "-";
  std::string prompt_style = "-";
  std::string ablation = "-";
  std::string dataset;
  summary figures;
};

/// Reads the configuration and the rows of a results database into an entry.
[[nodiscard]] result<report_entry> entry_from_db(const std::filesystem::path& db);

/// The Markdown table (plus a per-structure and an error-kind section).
[[nodiscard]] std::string markdown_report(const std::vector<report_entry>& entries);
/// One CSV line per entry: backend,prompt_style,ablation,dataset,runs,mean,stddev,...
[[nodiscard]] std::string csv_report(const std::vector<report_entry>& entries);
/// A standalone SVG document: grouped bars per dataset with ±σ whiskers, then horizontal bars
/// per lifted structure (the most frequent ones).
[[nodiscard]] std::string svg_chart(const std::vector<report_entry>& entries,
                                    std::size_t max_structures = 15);

/// Writes `text` to `path` atomically (a temporary file in the same folder, then rename).
[[nodiscard]] result<void> write_atomically(const std::filesystem::path& path,
                                            std::string_view text);

/// Writes report.md, results.csv, structures.csv and accuracy.svg into `dir` (created).
[[nodiscard]] result<void> write_report(const std::filesystem::path& dir,
                                        const std::vector<report_entry>& entries);

/// `mean ± σ` in percent with one decimal: "83.4 ± 1.2".
[[nodiscard]] std::string percent_cell(double mean, double stddev);

}  // namespace cottl::eval
