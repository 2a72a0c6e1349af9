#pragma once
// Options shared by the subcommands that read formulas and run the automata engine
// (check, equiv, automaton): --syntax, --aps, --max-states, --timeout-ms, and the JSON form of
// the witness words they print.

#include <string>
#include <string_view>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cottl/automata/tgba.hpp"
#include "cottl/base/error.hpp"
#include "cottl/ltl/lasso.hpp"
#include "cottl/ltl/parse.hpp"

namespace cottl::cli {

struct formula_options {
  std::string syntax = "infix";
  std::string aps;  ///< comma-separated proposition names as given
  std::size_t max_states = automata::limits{}.max_states;
  long long timeout_ms = automata::limits{}.time.count();
};

/// Adds --syntax and --aps (with the command's own help for --aps), and --max-states and
/// --timeout-ms with the given help texts.
void add_formula_options(CLI::App& app, formula_options& o, std::string_view aps_help,
                         std::string_view states_help, std::string_view time_help);

/// The parse options the flags describe; an unknown --syntax is errc::invalid_input at "--syntax".
[[nodiscard]] result<ltl::parse_options> parse_options_of(const formula_options& o);

/// The automata bounds the flags describe.
[[nodiscard]] automata::limits limits_of(const formula_options& o);

/// A lasso word as JSON: {"prefix": [[names]...], "loop": [...], "text": "{a} ({})^w"}.
[[nodiscard]] nlohmann::json word_json(const ltl::lasso& w);

}  // namespace cottl::cli
