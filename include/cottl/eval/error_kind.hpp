#pragma once
// Kinds of wrong answers, decided from the predicted and the gold formula alone.

#include <cstdint>
#include <functional>
#include <string_view>

#include "cottl/base/error.hpp"
#include "cottl/ltl/formula.hpp"

namespace cottl::eval {

/// Tried in this order; the first that applies is the kind. `p` is the prediction, `g` gold,
/// and the two are known not to be equivalent.
enum class error_kind : std::uint8_t {
  /// Same lifted structure (`ltl::lift(p).shape == ltl::lift(g).shape`), different propositions
  /// in the slots: `F(a & F b)` for `F(b & F a)` or `F(a & F c)`.
  wrong_proposition,
  /// Same tree with the same propositions at the leaves, but other operators at some nodes
  /// (operands of binary and n-ary nodes compared as multisets): `G a` for `F a`, `a U b` for
  /// `a W b`, `a | b` for `a & b`.
  wrong_operator,
  /// The same operators (as a multiset) and the same set of propositions, arranged in another
  /// tree: `F a & F b` for `F(a & F b)`.
  wrong_nesting,
  /// Otherwise, when `g` implies `p` but not the converse: the prediction is strictly weaker,
  /// it drops a requirement of gold (`F a` for `F a & G !b`).
  missing_constraint,
  /// Otherwise, when `p` implies `g` but not the converse: the prediction adds a requirement.
  extra_constraint,
  /// None of the above (or the implication checks were unavailable or ran out of bounds).
  other,
};

[[nodiscard]] const char* to_string(error_kind k) noexcept;
/// The inverse of `to_string`; `other` for an unknown name.
[[nodiscard]] error_kind error_kind_from_string(std::string_view name) noexcept;

/// `implies(a, b)`: whether every word satisfying `a` satisfies `b` (may fail on bounds).
using implication_check = std::function<result<bool>(ltl::formula, ltl::formula)>;

/// Classifies a wrong prediction. Precondition: both formulas valid and not equivalent.
/// `implies` may be empty, then the two semantic kinds are never chosen.
[[nodiscard]] error_kind classify(ltl::formula prediction, ltl::formula gold,
                                  const implication_check& implies);

}  // namespace cottl::eval
