#pragma once
// The formula the tableau starts from: negation normal form plus a few cheap rewrites that
// keep the language and shrink the automaton.

#include "cottl/ltl/formula.hpp"

namespace cottl::automata::detail {

/// Negation normal form of `f` (of `!f` when `negate`), over tt ff ap !ap X F G & | U R W M,
/// with cheap language-preserving rewrites (`F a | F b` = `F(a|b)`, `G a & G b` = `G(a&b)`,
/// `X a & X b` = `X(a&b)`, `F(a U b)` = `F b`, `G(a W b)` = `G(a|b)`, `a U F b` = `F b`,
/// `F G F a` = `G F a`, ...).
[[nodiscard]] ltl::formula normalize(ltl::formula f, bool negate = false);

}  // namespace cottl::automata::detail
