#pragma once
// The lifted-translation cache: instructions that differ only in the propositions they mention
// ("go to the red room" / "go to the blue room") share one translation, asked once and
// reused with the propositions substituted back.

#include <condition_variable>
#include <cstddef>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cottl/ltl/formula.hpp"
#include "cottl/nlp/ground.hpp"

namespace cottl::eval {

/// An instruction with its grounded mentions replaced by placeholders.
struct lifted_instruction {
  /// Normalised tokens joined by single spaces, each mention replaced by `<p1>`, `<p2>`, ...
  /// (one placeholder per distinct proposition, in order of first mention).
  std::string text;
  /// names[i] is the proposition that placeholder i+1 stands for.
  std::vector<std::string> names;
};

/// Lifts an instruction with the grounder's mentions.
[[nodiscard]] lifted_instruction lift_instruction(std::string_view instruction,
                                                  const nlp::grounder& g);

/// The prediction with the propositions the instruction mentions replaced by the placeholders
/// `ltl::placeholder(i)`. Propositions it does not mention stay (they were inferred from the
/// words every instruction with the same lifted text shares). nullopt when such a proposition
/// is itself named like a placeholder (`p3`), which would be ambiguous.
[[nodiscard]] std::optional<ltl::formula> lift_prediction(ltl::formula prediction,
                                                          const lifted_instruction& l);

/// The cached shape with the placeholders replaced by this instruction's propositions.
/// Precondition: the shape's placeholders are among p1 .. p(names.size()).
[[nodiscard]] ltl::formula unlift_prediction(ltl::formula shape, const lifted_instruction& l);

/// What a lookup found.
struct cache_hit {
  ltl::formula shape;
  std::string reasoning;
  std::size_t source_line = 0;
};

/// A thread-safe in-memory map (key, run) -> shape, with in-flight claims so that concurrent
/// workers with the same key ask the translator once: the first claims the key, the others
/// wait for its answer.
class lifted_cache {
 public:
  /// Returns the entry, or nullopt after claiming the key (the caller must then `fulfil` or
  /// `abandon` it). Blocks while another worker holds the claim.
  [[nodiscard]] std::optional<cache_hit> lookup_or_claim(const std::string& key, int run);
  /// Stores the answer for a claimed key and wakes the waiters.
  void fulfil(const std::string& key, int run, cache_hit hit);
  /// Releases a claim without an answer (backend error, uncacheable prediction); one waiter
  /// then claims the key in turn.
  void abandon(const std::string& key, int run);
  /// Loads an entry (from the database at start-up).
  void preload(const std::string& key, int run, cache_hit hit);
  [[nodiscard]] std::size_t size() const;

 private:
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::map<std::pair<std::string, int>, cache_hit> entries_;
  std::map<std::pair<std::string, int>, bool> claimed_;
};

}  // namespace cottl::eval
