#pragma once
// Planning from a formula: the cheapest lasso of map regions whose word satisfies an LTL formula,
// each step annotated with the part of the formula it serves, checked against the formula core's
// own lasso semantics before it is returned; or, when there is none, the reason why.

#include <cstdint>
#include <string>
#include <vector>

#include "cottl/automata/translate.hpp"
#include "cottl/base/error.hpp"
#include "cottl/ltl/formula.hpp"
#include "cottl/planner/map.hpp"
#include "cottl/planner/product.hpp"

namespace cottl::planner {

struct plan_options {
  search_options search;  ///< stays, bounds
  automata::translate_options translation;
};

/// One instant of a plan: the region, and the parts of the formula this instant serves
/// ("fulfils F red_room", "red_room (for F (red_room & F blue_room))").
struct plan_step {
  std::uint32_t region = 0;
  std::vector<std::string> serves;
};

/// A plan: `steps` from the start, then `loop` repeated forever (one region: stay there).
/// `steps` is empty when the loop begins at the start region.
struct lasso_plan {
  bool exists = false;
  std::vector<plan_step> steps;
  std::vector<plan_step> loop;
  double cost = 0.0;        ///< the moves of `steps`, into the loop and once around it
  std::size_t moves = 0;    ///< how many moves `cost` counts
  /// Conditions the plan keeps at every instant (the formula's invariants, e.g. `G !blue_room`).
  std::vector<std::string> invariants;
  std::string reason;       ///< when `!exists`: why, in terms of the formula and the map
  search_stats stats;
};

/// The cheapest plan on `m` satisfying `f` (optimality as in `cheapest_lasso`). The plan's word
/// is checked with `ltl::holds`; a plan that fails the check is an errc::internal error, never
/// returned. No plan is not an error: `exists` is false and `reason` says why.
/// Errors: those of `automata::translate` and `cheapest_lasso` (limits, time), errc::internal.
[[nodiscard]] result<lasso_plan> plan(const map& m, ltl::formula f, const plan_options& options = {});

/// Annotates a region lasso with what each instant serves in `f` (see plan_step). Precondition:
/// `f` holds on the lasso's word.
[[nodiscard]] lasso_plan annotate(const map& m, ltl::formula f, const region_lasso& run);

/// Why no run of `m` satisfies `f`, in terms of the formula and the map: the formula is
/// unsatisfiable; it requires a proposition no reachable region has; every path to a region it
/// needs passes through regions it forbids; or, failing those, a generic product statement.
[[nodiscard]] std::string explain_no_plan(const map& m, ltl::formula f,
                                          const plan_options& options = {});

/// A formula for people: Spot's operators with spaces, every binary operand that is not a
/// proposition in parentheses (`F (red_room & F blue_room)`, `G !blue_room`, `!a U b`).
[[nodiscard]] std::string readable(ltl::formula f);

}  // namespace cottl::planner
