#pragma once
// Running an evaluation: a pool of workers calls the (thread-safe) translator, checks each
// answer for LTL equivalence with gold, and hands the row to one writer that commits it at
// once. Rows already in the database are skipped, so a killed run resumes where it stopped.

#include <atomic>
#include <chrono>
#include <cstddef>
#include <functional>
#include <string>

#include "cottl/base/error.hpp"
#include "cottl/eval/dataset.hpp"
#include "cottl/eval/error_kind.hpp"
#include "cottl/eval/store.hpp"
#include "cottl/ltl/formula.hpp"
#include "cottl/ltl/print.hpp"
#include "cottl/nlp/ground.hpp"
#include "cottl/nlp/translation.hpp"

namespace cottl::eval {

/// Decides correctness: `equivalent(p, g)` and, for error kinds, `implies(a, b)`.
struct checker {
  std::function<result<bool>(ltl::formula, ltl::formula)> equivalent;
  implication_check implies;
};

/// The exact automata-based checker (automata::equivalent / automata::implies) with bounds
/// per check: `max_states` states and `time` each.
[[nodiscard]] checker automata_checker(std::size_t max_states = 200'000,
                                       std::chrono::milliseconds time = std::chrono::seconds(10));

struct progress {
  std::size_t done = 0;      ///< rows finished in this process
  std::size_t todo = 0;      ///< rows this process had to do
  std::size_t resumed = 0;   ///< rows found already done in the database
  std::chrono::steady_clock::duration elapsed{};
};

struct run_options {
  int runs = 3;
  int jobs = 1;
  double rate = 0.0;         ///< translator requests per second shared by all jobs; 0 = no limit
  bool use_cache = true;     ///< the lifted-translation cache (needs `grounder`)
  /// Part of every cache key: the backend and its settings, so that answers of one backend
  /// are never served for another.
  std::string backend_key;
  ltl::notation style = ltl::notation::spot;  ///< how predictions are stored
  /// The domain's propositions, written unquoted in stored predictions (`F & R F X`).
  std::vector<std::string> propositions;
  /// Called from the writer after each committed row (keep it cheap).
  std::function<void(const progress&)> on_progress;
  /// When it becomes true, workers take no new instruction; finished ones are still written.
  const std::atomic<bool>* stop = nullptr;
};

struct run_stats {
  std::size_t todo = 0;             ///< rows this call had to compute
  std::size_t written = 0;          ///< rows committed by this call
  std::size_t resumed = 0;          ///< rows already in the database, not recomputed
  std::size_t translator_calls = 0; ///< calls made by this call
  std::size_t cache_hits = 0;       ///< answers served from the lifted cache (calls saved)
  bool interrupted = false;         ///< `stop` was raised before every row was done
};

/// Evaluates every usable item of `data` for runs 1..runs against `t`, writing into `db`.
/// `g` may be null (then no cache). Errors: database failures (the run stops at the first).
[[nodiscard]] result<run_stats> run_evaluation(const dataset& data, const nlp::translator& t,
                                               const nlp::grounder* g, store& db,
                                               const checker& check, const run_options& options);

/// Scores one answer against gold (exposed for tests and `cottl compare`): fills verdict,
/// error_kind, failure and prediction of `row`.
void score(result_row& row, const nlp::translation& answer, ltl::formula gold,
           const checker& check, ltl::notation style,
           const std::vector<std::string>& propositions = {});

}  // namespace cottl::eval
