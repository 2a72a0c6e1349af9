#pragma once
// The figures of an evaluation, computed from the database rows (so that a resumed run and an
// uninterrupted one give the same figures): per run, over runs, per structure, per error kind.

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "cottl/base/error.hpp"
#include "cottl/eval/dataset.hpp"
#include "cottl/eval/store.hpp"

namespace cottl::eval {

struct run_figures {
  int run = 1;
  std::size_t correct = 0, wrong = 0, no_answer = 0, undecided = 0;
  std::size_t total = 0;      ///< scored rows: correct + wrong + no_answer + undecided
  std::size_t expected = 0;   ///< usable dataset lines (total == expected when complete)
  std::size_t cached = 0;     ///< rows answered from the lifted cache
  double accuracy = 0.0;      ///< correct / total (0 when total is 0)
};

struct structure_figures {
  std::string shape;          ///< lifted gold structure
  std::size_t correct = 0, total = 0;  ///< over all runs
};

struct error_example {
  int run = 1;
  std::size_t line = 0;
  std::string instruction, gold, prediction;
};

struct error_kind_figures {
  std::string kind;
  std::size_t count = 0;      ///< over all runs
  std::vector<error_example> examples;  ///< the first few (by run, line)
};

struct problem_line {
  std::size_t line = 0;
  std::string status;         ///< "malformed" or "gold_unparseable"
  std::string problem;
  std::string text;           ///< the gold part (or the whole line when malformed)
};

struct summary {
  std::map<std::string, std::string> config;  ///< domain, dataset, backend, ...
  std::string dataset;
  std::size_t lines = 0;            ///< non-blank dataset lines
  std::size_t usable = 0;           ///< lines scored in each run
  std::size_t gold_unparseable = 0; ///< never scored, never counted correct
  std::size_t malformed = 0;        ///< no ';' or an empty part; never scored
  std::vector<problem_line> problems;
  std::vector<run_figures> runs;
  std::size_t correct = 0, wrong = 0, no_answer = 0, undecided = 0, total = 0;  ///< summed
  double accuracy = 0.0;            ///< correct / total over all runs
  double mean = 0.0, stddev = 0.0;  ///< of the per-run accuracies (sample σ, 0 for one run)
  bool complete = false;            ///< every run has every usable line
  std::size_t cache_saved = 0;      ///< rows served by the cache (translator calls saved)
  std::size_t distinct_lifted = 0;  ///< distinct lifted instructions among scored rows of run 1
  std::vector<structure_figures> structures;  ///< by decreasing total
  std::vector<error_kind_figures> errors;     ///< by decreasing count
};

/// Computes the figures of runs 1..runs of `data` from the rows in `db`.
[[nodiscard]] result<summary> summarize(const dataset& data, const store& db, int runs,
                                        std::size_t examples_per_kind = 3);

/// Figures from rows alone (no dataset): for reports built from databases.
[[nodiscard]] summary summarize_rows(const std::vector<result_row>& rows, int runs,
                                     std::size_t expected, std::size_t examples_per_kind = 3);

/// The JSON object of `cottl eval --json`: accuracy (fraction), correct, total,
/// gold_unparseable, malformed, runs[] (the same per run), mean, stddev, ...
[[nodiscard]] nlohmann::json to_json(const summary& s);
/// The inverse of to_json for the fields reports need.
[[nodiscard]] summary summary_from_json(const nlohmann::json& j);

/// A human-readable multi-line text rendering.
[[nodiscard]] std::string to_text(const summary& s, std::size_t max_structures = 10);

}  // namespace cottl::eval
