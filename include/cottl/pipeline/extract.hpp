#pragma once
// Finding the final formula in a model's completion, tolerant to the small variations models
// make in the last line ("Final formula:", "So the answer is", backticks, a trailing FINISH).

#include <optional>
#include <string>
#include <string_view>

namespace cottl::pipeline {

/// The formula text of a completion, or nullopt when there is none. Looks for the last marker
/// ("final formula", "final answer", "so the answer is", "answer", "formula", "ltl"; any case,
/// optionally bold, followed by ':' or "is"), else the last `code span`, else the last non-empty
/// line; strips FINISH and what follows it, backticks, quotes, `$`, `**` and a final period.
[[nodiscard]] std::optional<std::string> extract_formula(std::string_view completion);

}  // namespace cottl::pipeline
