#pragma once
// LTL to transition-based generalized Büchi automata (TGBA) with cube-labelled edges.
//
// Construction: the tableau of Couvreur, "On-the-fly verification of linear temporal logic"
// (FM'99), in the formula-expansion form of Duret-Lutz & Poitrenaud, "SPOT: an extensible model
// checking library using transition-based generalized Büchi automata" (MASCOTS'04). A state is a
// formula in negation normal form (the conjunction of what is still to be satisfied); its
// expansion gives terms (cube now, formula next, eventualities postponed); each U/M/F
// subformula owns one acceptance set, containing every edge that does not postpone it.

#include "cottl/automata/tgba.hpp"
#include "cottl/base/error.hpp"
#include "cottl/ltl/formula.hpp"

namespace cottl::automata {

struct translate_options {
  /// Simplify the formula first (NNF plus cheap language-preserving rewrites).
  bool simplify = true;
  /// After construction: drop states that cannot reach an accepting cycle, merge states with
  /// identical outgoing edges, drop acceptance sets that every edge belongs to.
  bool reduce = true;
  /// Fill `tgba::names` with each state's obligation formula.
  bool state_names = false;
};

/// The TGBA of `f`: it accepts exactly the words on which `f` holds. Propositions are numbered in
/// order of first appearance in the simplified formula; state 0 is initial.
/// Errors: errc::limit_exceeded beyond 64 propositions, 32 acceptance sets (after reduction) or
/// `bounds.max_states` states; errc::timeout past `bounds.time`.
/// Complexity: exponential in |f| in the worst case; linear in the number of edges built.
[[nodiscard]] result<tgba> translate(ltl::formula f, const limits& bounds = {},
                                     const translate_options& options = {});

}  // namespace cottl::automata
