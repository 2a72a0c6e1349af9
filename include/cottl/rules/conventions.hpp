#pragma once
// How a domain writes meanings that datasets disagree on, read from its `[conventions]` table
// (keys documented in data/domains/README.md, "Translator conventions") or learned from its
// `[[example]]` pairs. The defaults are the semantically natural readings.

#include <string>
#include <vector>

#include "cottl/base/error.hpp"
#include "cottl/ltl/formula.hpp"
#include "cottl/nlp/domain.hpp"

namespace cottl::rules {

/// How a global "avoid X" (no "until") is written next to the goals it accompanies.
enum class avoid_reading : unsigned char {
  always,   ///< `G ! X & F Y` (the natural reading, default)
  at_goal,  ///< `F ( Y & ! X )`: X is false where the last goal is reached
  until,    ///< `! X U Y`: X is avoided until the last goal is reached
};

/// "always", "at_goal", "until".
[[nodiscard]] const char* to_string(avoid_reading a) noexcept;

struct conventions {
  avoid_reading avoid = avoid_reading::always;  ///< key `avoid`
  /// Key `avoid_route`: an avoided route ("without going through X") next to a goal.
  /// Default `until`: X is avoided on the way, until the goal is reached.
  avoid_reading avoid_route = avoid_reading::until;
  /// Key `source`: "visit" (default: "from X to Y" is at X, then at Y) or "ignore" (the start
  /// is where the agent already is and is not part of the formula).
  bool source_visited = true;
  /// Key `regions`: propositions (space-separated) of which exactly one holds at any time
  /// (the floors of a building). Passing "only through" a region means staying in it, and
  /// avoiding all regions but one means staying in that one.
  std::vector<std::string> regions;
  /// Key `ordered_and`: "visit A and B" visits them in the order written (default: any order).
  bool ordered_and = false;
  /// Key `path_and`: "all" (default: "through A and B" passes through both) or "either"
  /// (waypoints joined by "and" are alternative routes: through A or through B).
  bool path_and_either = false;
  /// Key `task_template`: the domain's recurring task shape, in the domain's syntax, with the
  /// placeholder proposition `task_slot` where the task's exception goes
  /// (e.g. `G & U S ! slot F slot`). Null when the domain has none.
  ltl::formula task_template;
  std::string task_slot = "slot";  ///< key `task_slot`
  std::string task_default;        ///< key `task_default`: the slot when nothing is excepted
  /// Where each setting came from: "default", "domain" or "examples".
  std::string avoid_origin = "default";
  std::string avoid_route_origin = "default";
  std::string ordered_and_origin = "default";
};

/// Reads the `[conventions]` table of `d`. Errors (errc::invalid_input, where = the domain's
/// source and the key): an unknown key, an unknown value, a template that does not parse or
/// lacks the slot, a `task_default` that is not a proposition of the domain.
[[nodiscard]] result<conventions> read_conventions(const nlp::domain& d);

}  // namespace cottl::rules
