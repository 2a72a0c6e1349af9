#pragma once
// Ultimately periodic words (lassos) and the reference semantics of LTL on them. This is the
// oracle that the automata, rewriting and planning code are tested against.

#include <set>
#include <string>
#include <vector>

#include "cottl/ltl/formula.hpp"

namespace cottl::ltl {

/// The set of propositions true at one instant.
using letter = std::set<std::string, std::less<>>;

/// The infinite word prefix · loop^ω. Precondition for evaluation: `loop` is non-empty.
struct lasso {
  std::vector<letter> prefix;
  std::vector<letter> loop;
};

/// Whether `f` holds at the first position of `w`. Linear in |f| × |w| (a fixpoint per
/// until/release over the loop). Precondition: `!w.loop.empty()`.
[[nodiscard]] bool holds(formula f, const lasso& w);

/// Truth of `f` at every position 0 .. |prefix|+|loop|-1 (positions past that repeat the loop).
[[nodiscard]] std::vector<bool> holds_at(formula f, const lasso& w);

/// A readable rendering: `{a,b} {} ({c})^w` — the prefix letters, then the loop in parentheses.
[[nodiscard]] std::string to_string(const lasso& w);

}  // namespace cottl::ltl
