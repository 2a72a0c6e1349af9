#pragma once
// The checks of an extracted answer (the paper's model-checking step): it parses in the
// domain's syntax, uses only the domain's propositions, is satisfiable, and is not a tautology.
// The message of a failed check is written for the model: it goes into the re-prompt.

#include <string>
#include <string_view>

#include "cottl/automata/tgba.hpp"
#include "cottl/ltl/formula.hpp"
#include "cottl/nlp/domain.hpp"

namespace cottl::pipeline {

enum class check_kind : unsigned char {
  ok,
  no_formula,    ///< nothing that looks like a formula
  syntax,        ///< does not parse
  unknown_prop,  ///< a proposition the domain does not have
  unsatisfiable,
  tautology,
  undecided,     ///< the automata bounds were hit; accepted, with a note
};

/// "ok", "no-formula", "syntax", "unknown-proposition", "unsatisfiable", "tautology", "undecided".
[[nodiscard]] const char* to_string(check_kind k) noexcept;

struct check_result {
  check_kind kind = check_kind::ok;
  ltl::formula value{};///< the parsed formula (null for no_formula and syntax)
  std::string message{};///< "ok", or what is wrong, addressed to the model
  [[nodiscard]] bool accepted() const noexcept {
    return kind == check_kind::ok || kind == check_kind::undecided;
  }
};

struct check_options {
  bool semantic = true;  ///< false (--no-check): parse and propositions only
  automata::limits bounds{.max_states = 200'000, .time = std::chrono::milliseconds{5'000}};
};

/// Checks the formula text `answer` (already extracted; "" means none was found) against `d`.
[[nodiscard]] check_result check_answer(const nlp::domain& d, std::string_view answer,
                                        const check_options& o = {});

}  // namespace cottl::pipeline
