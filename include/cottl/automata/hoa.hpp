#pragma once
// Output in the Hanoi Omega-Automata format, version 1 (https://adl.github.io/hoaf/), readable by
// Spot, Owl and other tools.

#include <string>
#include <string_view>

#include "cottl/automata/tgba.hpp"

namespace cottl::automata {

/// The automaton in HOA v1: transition-based generalized Büchi acceptance
/// (`acc-name: generalized-Buchi n`, `Acceptance: n Inf(0)&...&Inf(n-1)`; Buchi for one set,
/// `all`/`t` for none), explicit edge labels `[0&!1]` over the AP indices, one `State:` block
/// per state; `name` (if not empty) goes in the `name:` header. State names, when present, are
/// printed as state labels.
[[nodiscard]] std::string to_hoa(const tgba& a, std::string_view name = {});

/// A cube as a HOA label body over AP indices: `0&!1`, or `t` for true.
[[nodiscard]] std::string hoa_label(const cube& c);

}  // namespace cottl::automata
