#pragma once
// Satisfiability, validity, implication and equivalence of LTL formulas, exact, with witnesses.

#include <optional>

#include "cottl/automata/tgba.hpp"
#include "cottl/base/error.hpp"
#include "cottl/ltl/formula.hpp"
#include "cottl/ltl/lasso.hpp"

namespace cottl::automata {

/// A lasso on which `f` holds, or nullopt when `f` is unsatisfiable.
[[nodiscard]] result<std::optional<ltl::lasso>> find_model(ltl::formula f, const limits& bounds = {});

[[nodiscard]] result<bool> satisfiable(ltl::formula f, const limits& bounds = {});
[[nodiscard]] result<bool> valid(ltl::formula f, const limits& bounds = {});
/// Whether every word satisfying `f` satisfies `g`.
[[nodiscard]] result<bool> implies(ltl::formula f, ltl::formula g, const limits& bounds = {});

struct equivalence {
  bool equivalent = false;
  /// When not equivalent: a word on which exactly one of the two holds.
  std::optional<ltl::lasso> witness;
  /// Which one holds on `witness`: true for the left formula, false for the right.
  bool left_holds = false;
};

/// Exact LTL equivalence (as Spot's are_equivalent), with a distinguishing word when they differ.
[[nodiscard]] result<equivalence> equivalent(ltl::formula f, ltl::formula g,
                                             const limits& bounds = {});

}  // namespace cottl::automata
