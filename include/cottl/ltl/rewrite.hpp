#pragma once
// Rewrites that keep the meaning (negation normal form) and ones that change the propositions
// (substitution, renaming, lifting to a proposition-free structure).

#include <map>
#include <string>
#include <vector>

#include "cottl/ltl/formula.hpp"

namespace cottl::ltl {

/// Negation normal form: negations only on propositions; `->`, `<->` and `xor` expanded;
/// uses the duals F/G, U/R, W/M, X/X. Same truth value on every word.
[[nodiscard]] formula nnf(formula f);

/// The propositions of `f`, each once, in order of first appearance (pre-order, operands left
/// to right in the canonical order).
[[nodiscard]] std::vector<std::string> atomic_propositions(formula f);

/// Replaces each proposition named in `map` by the given formula; others stay.
[[nodiscard]] formula substitute(formula f, const std::map<std::string, formula, std::less<>>& map);

/// Renames propositions; names absent from `map` stay.
[[nodiscard]] formula rename(formula f, const std::map<std::string, std::string, std::less<>>& map);

/// A formula with its propositions replaced by placeholders `p1`, `p2`, ... in order of first
/// appearance, so `F(red & F blue)` and `F(green & F yellow)` share one `shape`.
struct lifted {
  formula shape;
  std::vector<std::string> names;  ///< names[i] is what placeholder p(i+1) stands for
};

[[nodiscard]] lifted lift(formula f);

/// The placeholder name for index i (0-based): "p1", "p2", ...
[[nodiscard]] std::string placeholder(std::size_t i);

/// Puts the names back: `unlift(lift(f)) == f`.
[[nodiscard]] formula unlift(const lifted& l);

}  // namespace cottl::ltl
