// Answer checking: parse, propositions, satisfiability and validity through the automata module.

#include "cottl/pipeline/verify.hpp"

#include <algorithm>
#include <set>

#include "cottl/automata/check.hpp"
#include "cottl/ltl/parse.hpp"

namespace cottl::pipeline {

const char* to_string(check_kind k) noexcept {
  switch (k) {
    case check_kind::ok: return "ok";
    case check_kind::no_formula: return "no-formula";
    case check_kind::syntax: return "syntax";
    case check_kind::unknown_prop: return "unknown-proposition";
    case check_kind::unsatisfiable: return "unsatisfiable";
    case check_kind::tautology: return "tautology";
    case check_kind::undecided: return "undecided";
  }
  return "?";
}

namespace {

void collect_aps(ltl::formula f, std::set<std::string>& out) {
  if (f.is(ltl::op::ap)) {
    out.insert(f.name());
    return;
  }
  for (ltl::formula g : f.operands()) collect_aps(g, out);
}

std::string quoted(std::string_view s) { return "`" + std::string(s) + "`"; }

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

}  // namespace

check_result check_answer(const nlp::domain& d, std::string_view answer, const check_options& o) {
  check_result r;
  if (answer.empty()) {
    r.kind = check_kind::no_formula;
    r.message = "the answer contains no formula; end it with the line `Final formula: <formula>`";
    return r;
  }
  const auto parsed = ltl::parse(answer, d.parse_options());
  if (!parsed) {
    r.kind = check_kind::syntax;
    r.message = "the formula " + quoted(answer) + " does not parse in " +
                (d.syntax == ltl::syntax::prefix ? "prefix" : "infix") + " notation";
    if (!parsed.diagnostics.empty())
      r.message += " (column " + std::to_string(parsed.diagnostics.front().column) + ": " +
                   parsed.diagnostics.front().message + ")";
    return r;
  }
  r.value = parsed.value;
  std::set<std::string> used;
  collect_aps(r.value, used);
  const auto names = d.proposition_names();
  std::vector<std::string> unknown;
  for (const auto& ap : used)
    if (std::find(names.begin(), names.end(), ap) == names.end()) unknown.push_back(ap);
  if (!unknown.empty()) {
    r.kind = check_kind::unknown_prop;
    r.message = "the formula " + quoted(answer) + " uses " +
                (unknown.size() == 1 ? "an unknown proposition: " : "unknown propositions: ") +
                join(unknown) + "; use only " + join(names);
    return r;
  }
  if (!o.semantic) {
    r.message = "ok";
    return r;
  }
  const auto sat = automata::satisfiable(r.value, o.bounds);
  if (!sat) {
    r.kind = check_kind::undecided;
    r.message = "ok (not checked: " + sat.error().message + ")";
    return r;
  }
  if (!*sat) {
    r.kind = check_kind::unsatisfiable;
    r.message = "the formula " + quoted(answer) +
                " is unsatisfiable: no behaviour of the robot can meet it (check the negations "
                "and the temporal operators)";
    return r;
  }
  const auto taut = automata::valid(r.value, o.bounds);
  if (!taut) {
    r.kind = check_kind::undecided;
    r.message = "ok (validity not checked: " + taut.error().message + ")";
    return r;
  }
  if (*taut) {
    r.kind = check_kind::tautology;
    r.message = "the formula " + quoted(answer) +
                " is a tautology: every behaviour satisfies it, so it asks nothing of the robot";
    return r;
  }
  r.message = "ok";
  return r;
}

}  // namespace cottl::pipeline
