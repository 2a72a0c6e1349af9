#pragma once
// The product of a TGBA with a labelled graph (a Kripke structure: nodes carry the propositions
// true there) — the planner's building block — and membership of a lasso word.
//
// Semantics: a path n0 n1 n2 ... of the graph is the word label(n0) label(n1) ...; the product
// state (n, q) moves to (n', q') when n -> n' is a graph edge and q -[c]-> q' is an automaton
// edge whose cube c holds in label(n). Product edges keep the automaton edge's acceptance.

#include <cstdint>
#include <optional>
#include <vector>

#include "cottl/automata/tgba.hpp"
#include "cottl/base/error.hpp"
#include "cottl/ltl/lasso.hpp"

namespace cottl::automata {

/// A finite graph whose nodes are labelled with the propositions true there.
struct labelled_graph {
  std::vector<ltl::letter> labels;               ///< labels[n]: propositions true at node n
  std::vector<std::vector<std::uint32_t>> succ;  ///< succ[n]: successors of node n
  std::vector<std::uint32_t> initial;            ///< where paths may start
};

/// A product state: a graph node and an automaton state.
struct product_state {
  std::uint32_t node = 0;
  std::uint32_t state = 0;
  friend bool operator==(const product_state&, const product_state&) = default;
};

struct product_edge {
  std::uint32_t dst = 0;  ///< index into product::states
  std::uint32_t acc = 0;  ///< acceptance sets of the automaton edge
};

/// The part of the product reachable from (initial node, initial state) pairs.
struct product {
  std::vector<product_state> states;
  std::vector<std::vector<product_edge>> out;
  std::vector<std::uint32_t> initial;  ///< indices into `states`
  unsigned acc_sets = 0;
};

/// Builds the reachable product. Errors: errc::invalid_input when the graph is malformed
/// (sizes differ, an index out of range); errc::limit_exceeded past `bounds.max_states`
/// product states; errc::timeout past `bounds.time`.
[[nodiscard]] result<product> make_product(const tgba& a, const labelled_graph& g,
                                           const limits& bounds = {});

/// An infinite path of the graph accepted by the automaton: `prefix` then `cycle` repeated
/// forever (cycle non-empty; the last cycle node has an edge back to cycle[0], and the last
/// prefix node, if any, an edge to cycle[0]).
struct graph_lasso {
  std::vector<std::uint32_t> prefix;
  std::vector<std::uint32_t> cycle;
};

/// A graph path whose word the automaton accepts, or nullopt when there is none; explores the
/// product on the fly (Couvreur's emptiness check). Errors as `make_product`.
[[nodiscard]] result<std::optional<graph_lasso>> find_accepting_path(const tgba& a,
                                                                     const labelled_graph& g,
                                                                     const limits& bounds = {});

/// Whether `a` accepts the word `w` (precondition: `!w.loop.empty()`). Linear in
/// |a| × |w|. Propositions of `w` unknown to `a` are ignored.
[[nodiscard]] bool accepts(const tgba& a, const ltl::lasso& w);

/// The graph of a lasso: one node per position, the last looping back to the loop start.
[[nodiscard]] labelled_graph graph_of(const ltl::lasso& w);

}  // namespace cottl::automata
