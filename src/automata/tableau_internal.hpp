#pragma once
// The on-the-fly tableau behind `translate` and the satisfiability checks: states are
// normalized formulas (the conjunction of pending obligations), successors come from the
// expansion of a state into terms (cube now, obligations next, eventualities postponed).
// Construction: Couvreur, "On-the-fly verification of linear temporal logic" (FM'99), in the
// formula-expansion form of Duret-Lutz & Poitrenaud's ltl2tgba_fm, with cubes instead of BDDs.

#include <chrono>
#include <deque>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "cottl/automata/tgba.hpp"
#include "cottl/base/error.hpp"
#include "cottl/ltl/formula.hpp"

namespace cottl::automata::detail {

using acc_mask = std::uint64_t;

/// One disjunct of an expansion: `label` now, then `next` (a sorted set of obligations whose
/// conjunction is the successor), having postponed the eventualities in `postponed`.
struct term {
  cube label;
  std::vector<ltl::formula> next;  ///< sorted by id, no duplicates
  acc_mask postponed = 0;
};

/// An edge of the explicit graph: acceptance as a 64-bit mask (one bit per eventuality).
struct tableau_edge {
  std::uint32_t dst = 0;
  cube label;
  acc_mask acc = 0;
};

/// The propositions and eventualities of a set of root formulas, and the lazily built
/// automaton whose states are formulas. Roots must be normalized (see normalize_internal.hpp).
class tableau {
 public:
  /// Collects propositions and eventualities of every root; fails beyond 64 of either.
  /// With `emptiness_only`, terms that share successor and postponements keep one label (any
  /// satisfiable one): the automaton then has the same accepting runs up to labels, so it can
  /// decide emptiness and give witnesses, but not membership of arbitrary words.
  [[nodiscard]] static result<tableau> make(const std::vector<ltl::formula>& roots,
                                            const limits& bounds, bool emptiness_only = false);

  [[nodiscard]] const std::vector<std::string>& aps() const noexcept { return aps_; }
  [[nodiscard]] unsigned num_eventualities() const noexcept {
    return static_cast<unsigned>(eventualities_.size());
  }
  [[nodiscard]] acc_mask all_acc() const noexcept {
    return eventualities_.size() >= 64 ? ~acc_mask{0}
                                       : (acc_mask{1} << eventualities_.size()) - 1;
  }

  /// The state of a formula (created if new). Fails past `max_states`.
  [[nodiscard]] result<std::uint32_t> state(ltl::formula f);
  [[nodiscard]] ltl::formula formula_of(std::uint32_t s) const { return states_[s].f; }
  [[nodiscard]] std::size_t num_states() const noexcept { return states_.size(); }

  /// The edges leaving `s`, computed on first use. Fails on the state or time limit.
  [[nodiscard]] result<const std::vector<tableau_edge>*> successors(std::uint32_t s);

  /// The expansion of a normalized formula (memoized).
  [[nodiscard]] const std::vector<term>& expand(ltl::formula f);

  /// Emptiness-only expansion: only the literals of propositions in `ctx` (those that other
  /// conjuncts of the enclosing state still mention) are kept apart; terms that differ in
  /// other literals only are collapsed into one (memoized per (f, ctx)).
  [[nodiscard]] const std::vector<term>& expand_in(ltl::formula f, std::uint64_t ctx);

  /// Fails with errc::timeout when the time bound is spent (checked cheaply).
  [[nodiscard]] result<void> check_time();

  /// The letter (minimal valuation) of a cube, as a set of proposition names.
  [[nodiscard]] ltl::letter letter_of(const cube& c) const;

 private:
  tableau() = default;

  struct state_data {
    ltl::formula f;
    bool expanded = false;
    std::vector<tableau_edge> out;
  };

  std::vector<std::string> aps_;
  std::unordered_map<std::string, unsigned> ap_bit_;
  std::unordered_map<ltl::formula, unsigned> eventualities_;
  std::unordered_map<ltl::formula, std::vector<term>> memo_;
  std::unordered_map<ltl::formula, std::uint32_t> ids_;
  std::unordered_map<ltl::formula, std::uint64_t> ap_masks_;
  struct ctx_key_hash {
    std::size_t operator()(const std::pair<std::uint32_t, std::uint64_t>& k) const noexcept {
      return std::hash<std::uint64_t>{}(k.second * 0x9e3779b97f4a7c15ULL ^ k.first);
    }
  };
  std::unordered_map<std::pair<std::uint32_t, std::uint64_t>, std::vector<term>, ctx_key_hash>
      ctx_memo_;
  std::uint64_t ap_mask(ltl::formula f);
  std::deque<state_data> states_;  // deque: successor lists never move
  std::size_t max_states_ = 0;
  bool emptiness_only_ = false;
  std::chrono::steady_clock::time_point deadline_;
  unsigned tick_ = 0;
};

/// Removes duplicate and dominated terms (same successor, weaker label, fewer postponements)
/// and merges pairs that differ only by the polarity of one literal. With `ignore_labels`, a
/// term dominates another with the same successor whenever it postpones no more.
void reduce(std::vector<term>& terms, bool ignore_labels = false);

}  // namespace cottl::automata::detail
