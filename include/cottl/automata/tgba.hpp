#pragma once
// Transition-based generalized Büchi automata (TGBA) over at most 64 propositions, with edges
// labelled by conjunctions of literals. The type every automata algorithm and the planner use.

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "cottl/base/error.hpp"
#include "cottl/ltl/formula.hpp"
#include "cottl/ltl/lasso.hpp"

namespace cottl::automata {

/// A conjunction of literals: bit i of `pos` (resp. `neg`) requires aps[i] true (false).
/// The empty cube is `true`.
struct cube {
  std::uint64_t pos = 0;
  std::uint64_t neg = 0;
  [[nodiscard]] bool matches(std::uint64_t valuation) const noexcept {
    return (valuation & pos) == pos && (valuation & neg) == 0;
  }
  [[nodiscard]] bool is_true() const noexcept { return pos == 0 && neg == 0; }
  friend bool operator==(const cube&, const cube&) = default;
};

struct edge {
  std::uint32_t dst = 0;
  cube label;
  std::uint32_t acc = 0;  ///< bit j set: the edge belongs to acceptance set j
};

/// A run is accepting when, for every set j < acc_sets, it takes edges of set j infinitely often.
struct tgba {
  std::vector<std::string> aps;  ///< proposition i is bit i of a valuation
  std::uint32_t initial = 0;
  unsigned acc_sets = 0;
  std::vector<std::vector<edge>> out;  ///< out[s]: the edges leaving state s
  /// Optional state names, one per state when non-empty (translate: the state's obligation).
  std::vector<std::string> names;

  [[nodiscard]] std::size_t num_states() const noexcept { return out.size(); }
  [[nodiscard]] std::size_t num_edges() const noexcept;
  [[nodiscard]] std::uint32_t all_acc() const noexcept {
    return acc_sets >= 32 ? ~0u : (1u << acc_sets) - 1u;
  }
};

/// Bounds for every automata computation; exceeding one is an errc::limit_exceeded or
/// errc::timeout error, never unbounded memory.
struct limits {
  std::size_t max_states = 500'000;
  std::chrono::milliseconds time{30'000};
};

/// The valuation of a letter over the automaton's propositions (names not in `aps` ignored).
[[nodiscard]] std::uint64_t valuation_of(const tgba& a, const ltl::letter& l);

/// The letter of a valuation: the names of the propositions whose bit is set.
[[nodiscard]] ltl::letter letter_of(const tgba& a, std::uint64_t valuation);

}  // namespace cottl::automata
