#pragma once
// Emptiness of a TGBA with an accepting lasso as witness: Couvreur's SCC-based algorithm
// ("On-the-fly verification of linear temporal logic", FM'99).

#include <optional>
#include <vector>

#include "cottl/automata/tgba.hpp"
#include "cottl/base/error.hpp"
#include "cottl/ltl/lasso.hpp"

namespace cottl::automata {

/// An accepting run: the edges taken, as (source state, index into `out[source]`); `prefix`
/// leads from the initial state to `cycle`, which is non-empty, returns to its first state and
/// meets every acceptance set.
struct run {
  struct step {
    std::uint32_t src = 0;
    std::uint32_t edge = 0;
  };
  std::vector<step> prefix;
  std::vector<step> cycle;
};

/// An accepting run of `a`, or nullopt when its language is empty.
/// Errors: errc::timeout past `bounds.time`. Complexity: linear in the size of `a`.
[[nodiscard]] result<std::optional<run>> find_accepting_run(const tgba& a,
                                                            const limits& bounds = {});

/// The word read along a run, each letter the minimal valuation of its edge's cube (only the
/// propositions the cube requires are true).
[[nodiscard]] ltl::lasso word_of(const tgba& a, const run& r);

/// Whether `a` accepts no word.
[[nodiscard]] result<bool> is_empty(const tgba& a, const limits& bounds = {});

}  // namespace cottl::automata
