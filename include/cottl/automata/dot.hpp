#pragma once
// Output in Graphviz DOT, for `dot -Tsvg`.

#include <string>

#include "cottl/automata/tgba.hpp"

namespace cottl::automata {

/// The automaton as a DOT digraph: one node per state (labelled with its name when the automaton
/// has names), an arrow into the initial state, edges labelled with their cube in proposition
/// names (`a & !b`, `1` for true) and their acceptance sets (`{0,1}`).
[[nodiscard]] std::string to_dot(const tgba& a);

/// A cube over the automaton's proposition names: `a & !b`, or `1` for true.
[[nodiscard]] std::string cube_to_string(const tgba& a, const cube& c);

}  // namespace cottl::automata
