#pragma once
// Printers. Every style except latex reads back through `parse` to the same formula.

#include <string>
#include <string_view>
#include <vector>

#include "cottl/base/error.hpp"
#include "cottl/ltl/formula.hpp"

namespace cottl::ltl {

enum class notation : std::uint8_t {
  spot,    ///< Spot's infix with minimal parentheses; names Spot would misread are quoted
  prefix,  ///< Polish notation, as the CleanUp data writes it: `F & B F C`
  spaced,  ///< the drone dataset's style: `F ( red_room & F ( blue_room ) )`
  latex,   ///< LaTeX math: `\Diamond (a \wedge \Box b)`
  utf8,    ///< UTF-8 symbols: `◇(a ∧ □b)`
};

/// Renders a formula. Precondition: `f.valid()`.
[[nodiscard]] std::string print(formula f, notation style = notation::spot);

/// `print`, writing the given known proposition names unquoted (as the datasets do: `F & R F X`
/// with R and X propositions), for reading back with the same `parse_options::propositions`.
/// Names of several words ("Joe's Diner") keep their quotes.
/// When a bare name would be misread (checked by parsing the output), falls back to `print(f,
/// style)`. Costs one extra parse.
[[nodiscard]] std::string print(formula f, notation style,
                                const std::vector<std::string>& propositions);

/// `print(f, notation::spot)`.
[[nodiscard]] inline std::string to_string(formula f) { return print(f, notation::spot); }

/// "spot", "prefix", "spaced", "latex" or "utf8" to a notation.
[[nodiscard]] result<notation> notation_from_string(std::string_view name);

/// True when Spot would read `name`, unquoted, as that one proposition (so no quotes needed).
[[nodiscard]] bool bare_name_ok(std::string_view name);

}  // namespace cottl::ltl
