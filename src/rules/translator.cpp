#include "cottl/rules/translator.hpp"

#include <algorithm>
#include <chrono>
#include <set>

#include "cottl/automata/check.hpp"
#include "cottl/ltl/parse.hpp"
#include "cottl/ltl/print.hpp"
#include "cottl/ltl/rewrite.hpp"
#include "rules/compose_internal.hpp"

namespace cottl::rules {

rules_translator::rules_translator(const nlp::domain& d, conventions c,
                                   const translator_options& options)
    : domain_(d), labeller_(d), conventions_(std::move(c)), options_(options) {}

namespace {

// How many of the domain's examples a translator reproduces (by equivalence).
std::size_t score_examples(const rules_translator& t, const nlp::domain& d) {
  std::size_t hits = 0;
  const ltl::parse_options options = d.parse_options();
  for (const nlp::example& ex : d.examples) {
    auto gold = ltl::parse_formula(ex.formula, options);
    if (!gold) continue;
    const nlp::translation tr = t.translate(ex.instruction);
    if (!tr.value.valid()) continue;
    if (tr.value == *gold) {
      ++hits;
      continue;
    }
    auto eq = automata::equivalent(tr.value, *gold);
    if (eq && eq->equivalent) ++hits;
  }
  return hits;
}

}  // namespace

result<std::unique_ptr<rules_translator>> rules_translator::make(
    const nlp::domain& d, const translator_options& options) {
  COTTL_ASSIGN_OR_RETURN(conventions c, read_conventions(d));
  auto t = std::make_unique<rules_translator>(d, c, options);
  if (!options.learn_from_examples || d.examples.empty()) return t;
  // Conventions the domain leaves unset: keep the natural reading unless another reading
  // reproduces strictly more of the domain's own examples.
  if (c.avoid_origin == "default") {
    std::size_t best = score_examples(*t, d);
    avoid_reading chosen = c.avoid;
    for (avoid_reading a : {avoid_reading::at_goal, avoid_reading::until}) {
      t->conventions_.avoid = a;
      const std::size_t s = score_examples(*t, d);
      if (s > best) {
        best = s;
        chosen = a;
      }
    }
    t->conventions_.avoid = chosen;
    if (chosen != c.avoid) t->conventions_.avoid_origin = "examples";
  }
  if (c.ordered_and_origin == "default") {
    const std::size_t base = score_examples(*t, d);
    t->conventions_.ordered_and = !c.ordered_and;
    if (score_examples(*t, d) > base) {
      t->conventions_.ordered_and_origin = "examples";
    } else {
      t->conventions_.ordered_and = c.ordered_and;
    }
  }
  return t;
}

nlp::translation rules_translator::translate(std::string_view instruction) const {
  const auto start = std::chrono::steady_clock::now();
  nlp::translation tr;
  try {
    const nlp::labelling l = labeller_.label(instruction);
    tr = compose(l);
  } catch (const std::exception& e) {
    tr = nlp::translation{};
    tr.failure = error{errc::internal, std::string("rules translator: ") + e.what(), ""};
  }
  tr.latency_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return tr;
}

nlp::translation rules_translator::compose(const nlp::labelling& l) const {
  nlp::translation tr;
  detail::plan p = detail::make_plan(l, domain_, conventions_, labeller_.ground());
  tr.steps = std::move(p.steps);
  double confidence = p.confidence;
  if (p.failure) {
    tr.failure = std::move(p.failure);
    tr.confidence = 0.0;
  } else {
    const ltl::formula f = p.value;
    // The checks: printable in the domain's syntax and read back to the same formula, only
    // known propositions, satisfiable, and not a tautology.
    // The domain's own propositions need no quotes in its syntax (its parser knows them):
    // write `F & R F C` as the domain does, not `F & "R" F C`, when that reads back the same.
    std::string text = ltl::print(f, domain_.style, domain_.proposition_names());
    std::vector<std::string> problems;
    auto back = ltl::parse_formula(text, domain_.parse_options());
    if (!back || *back != f) problems.push_back("does not read back in the domain's syntax");
    const std::vector<std::string> names = domain_.proposition_names();
    for (const std::string& ap : ltl::atomic_propositions(f)) {
      if (std::find(names.begin(), names.end(), ap) == names.end()) {
        problems.push_back("unknown proposition " + ap);
      }
    }
    std::string verdict = "known propositions";
    if (options_.check) {
      auto sat = automata::satisfiable(f);
      auto taut = automata::valid(f);
      if (!sat || !taut) {
        verdict += "; the automata check was undecided (" +
                   (!sat ? sat.error().what() : taut.error().what()) + ")";
        confidence *= 0.5;
      } else {
        if (!*sat) problems.push_back("unsatisfiable");
        if (*taut) problems.push_back("a tautology (it asks nothing)");
        if (*sat && !*taut) verdict += ", satisfiable, not a tautology";
      }
    }
    if (!problems.empty()) {
      std::string msg = "the composed formula " + ltl::to_string(f) + " is ";
      for (std::size_t i = 0; i < problems.size(); ++i) msg += (i ? "; " : "") + problems[i];
      tr.steps.push_back({.kind = "check", .text = msg, .formula = ltl::to_string(f)});
      tr.failure = error{errc::model, msg, "rules"};
      tr.confidence = 0.0;
    } else {
      tr.steps.push_back({.kind = "check", .text = verdict, .formula = ltl::to_string(f)});
      tr.value = f;
      tr.text = std::move(text);
      tr.confidence = std::clamp(confidence, 0.01, 1.0);
    }
  }
  for (const nlp::step& s : tr.steps) {
    if (!tr.reasoning.empty()) tr.reasoning += '\n';
    tr.reasoning += s.text;
    if (!s.formula.empty()) tr.reasoning += ": `" + s.formula + "`";
  }
  return tr;
}

}  // namespace cottl::rules
