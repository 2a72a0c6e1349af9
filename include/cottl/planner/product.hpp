#pragma once
// The product of a map with a TGBA and the search for its cheapest accepting lasso. The automaton
// reads, at each instant, the propositions of the region the robot is in; a move goes to the next
// instant. This is the engine under `planner::plan`; tests drive it with hand-built automata.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "cottl/automata/tgba.hpp"
#include "cottl/base/error.hpp"
#include "cottl/planner/map.hpp"

namespace cottl::planner {

struct search_options {
  /// Staying put: every region gets an implicit self-move of cost `stay_cost`, so the robot may
  /// wait anywhere and a task that ends is a one-region loop (stay there forever).
  bool allow_stay = true;
  double stay_cost = 0.0;
  automata::limits bounds;  ///< max_states bounds the product; time bounds the whole search
};

struct search_stats {
  std::size_t automaton_states = 0;
  std::size_t product_states = 0;   ///< reachable product states built
  std::size_t product_edges = 0;    ///< their edges
  std::size_t accepting_sccs = 0;
  std::size_t cycle_searches = 0;   ///< loop entries tried (the others were pruned by bounds)
  std::size_t cycle_states = 0;     ///< (state, acceptance mask) pairs settled by those searches
};

/// A lasso of regions: `prefix` then `loop` repeated forever, beginning at the start region
/// (`prefix[0]`, or `loop[0]` when the prefix is empty: the loop begins where the robot stands).
/// `cost` counts the moves of the prefix, the move into the loop and one turn around it (a stay
/// costs `stay_cost`).
struct region_lasso {
  bool found = false;
  std::vector<std::uint32_t> prefix;
  std::vector<std::uint32_t> loop;
  double cost = 0.0;
  std::size_t moves = 0;  ///< the number of moves counted in `cost`
  search_stats stats;
};

/// The cheapest accepting lasso of `map` × `a` (see data/maps/README.md, "Optimality").
///
/// Method: the reachable product is built explicitly; Dijkstra from (start, initial) gives the
/// cost d(p) of reaching every product state p; Tarjan's SCCs give the accepting components
/// (internal edges cover every acceptance set). For every state p of such a component, a lower
/// bound L(p) on the cheapest cycle through p that meets every acceptance set comes from two
/// multi-source Dijkstras per set (to and from the set's edges). Entries are tried in order of
/// d(p) + L(p); each try is a Dijkstra over (state, acceptance mask) pairs inside the component,
/// cut at the best total so far, and the loop stops as soon as d(p) + L(p) reaches it. Costs are
/// compared as (cost, number of moves), so among equally cheap plans the shortest is chosen.
///
/// Result: a lasso minimal in cost among all lassos of the product graph. The region lasso is
/// then reduced (loop cut to its primitive period, prefix tail rolled into the loop), which
/// keeps the word and never raises the cost.
///
/// Errors: errc::limit_exceeded when the product exceeds `bounds.max_states`, errc::timeout.
/// Complexity: O(E log V) for the product and bounds, plus the pruned cycle searches, each
/// O(2^k E log V) at worst for k acceptance sets.
[[nodiscard]] result<region_lasso> cheapest_lasso(const map& m, const automata::tgba& a,
                                                  const search_options& options = {});

/// The cost of going from region `from` to region `to` in one move (the cheapest such move, or a
/// stay when `from == to`); a negative value when there is no such move.
[[nodiscard]] double move_cost(const map& m, std::uint32_t from, std::uint32_t to,
                               const search_options& options = {});

/// The word a lasso of regions produces (one letter per instant).
[[nodiscard]] ltl::lasso word_of(const map& m, const region_lasso& run);

}  // namespace cottl::planner
