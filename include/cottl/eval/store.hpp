#pragma once
// The results database (SQLite, WAL): one row per instruction × run, the lifted-translation
// cache and the configuration a run was made with. Every write is its own committed
// transaction, so a process killed at any moment loses at most the row being written.

#include <cstddef>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "cottl/base/error.hpp"

namespace cottl::eval {

/// Verdicts stored in `results.verdict`.
inline constexpr const char* verdict_correct = "correct";
inline constexpr const char* verdict_wrong = "wrong";
inline constexpr const char* verdict_no_answer = "no_answer";  ///< the backend gave no formula
inline constexpr const char* verdict_undecided = "undecided";  ///< the checker ran out of bounds

/// One scored instruction in one run.
struct result_row {
  int run = 1;               ///< 1-based
  std::size_t line = 0;      ///< dataset line number (1-based)
  std::string instruction;
  std::string gold;          ///< gold as written
  std::string structure;     ///< lifted gold structure, Spot syntax (`F (p1 & F p2)`)
  std::string prediction;    ///< in the domain's syntax, "" when none
  std::string reasoning;
  std::string verdict;       ///< one of the verdict_* names
  std::string error_kind;    ///< for wrong answers: eval::to_string(error_kind)
  std::string failure;       ///< for no answer / undecided: the error text
  std::string lifted;        ///< the lifted instruction (cache key text)
  bool cached = false;       ///< answered from the lifted cache (no translator call)
  std::size_t requests = 0;
  std::size_t prompt_tokens = 0;
  std::size_t completion_tokens = 0;
  double latency_ms = 0.0;
};

/// A cached lifted translation: `shape` uses placeholders p1, p2, ... (Spot syntax).
struct cache_entry {
  std::string key;          ///< backend configuration + lifted instruction
  int run = 1;              ///< runs are independent samples, so each has its own cache
  std::string shape;
  std::string reasoning;
  std::size_t source_line = 0;  ///< the line whose translation was lifted
};

/// A SQLite results database. Not thread-safe: one writer owns it during a run.
class store {
 public:
  /// Opens (creating when absent) a database; ":memory:" for a private in-memory one.
  /// Errors name the file.
  [[nodiscard]] static result<store> open(const std::filesystem::path& path);

  store(store&&) noexcept;
  store& operator=(store&&) noexcept;
  ~store();

  /// Records `config` when the database has none; otherwise fails with errc::invalid_input
  /// and a message naming the first differing key when the stored one differs. Keys absent
  /// from `config` are not compared.
  [[nodiscard]] result<void> bind_config(const std::map<std::string, std::string>& config);
  [[nodiscard]] result<std::map<std::string, std::string>> config() const;

  /// Free-form metadata (e.g. the last summary as JSON).
  [[nodiscard]] result<void> set_meta(const std::string& key, const std::string& value);
  [[nodiscard]] result<std::optional<std::string>> meta(const std::string& key) const;

  /// Inserts a row; a row for the same (run, line) already present is kept and `false` is
  /// returned (the primary key forbids duplicates).
  [[nodiscard]] result<bool> put(const result_row& row);
  /// Inserts a row and the cache entry its answer seeded, in one transaction (both or neither).
  [[nodiscard]] result<bool> put(const result_row& row, const cache_entry& seeded);
  /// Every stored row, by run then line; `run` > 0 keeps that run only.
  [[nodiscard]] result<std::vector<result_row>> rows(int run = 0) const;
  /// The (run, line) pairs already done.
  [[nodiscard]] result<std::set<std::pair<int, std::size_t>>> done() const;
  [[nodiscard]] result<std::size_t> row_count() const;

  [[nodiscard]] result<void> put_cache(const cache_entry& entry);
  [[nodiscard]] result<std::vector<cache_entry>> cache_entries() const;

  [[nodiscard]] const std::string& path() const noexcept;

 private:
  struct impl;
  explicit store(std::unique_ptr<impl> p);
  std::unique_ptr<impl> impl_;
};

}  // namespace cottl::eval
