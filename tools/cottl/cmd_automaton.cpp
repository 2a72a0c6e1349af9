// cottl automaton: the generalized Büchi automaton of a formula, in HOA v1 or Graphviz DOT.

#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "command.hpp"
#include "cottl/automata/dot.hpp"
#include "cottl/automata/hoa.hpp"
#include "cottl/automata/translate.hpp"
#include "cottl/base/text.hpp"
#include "cottl/ltl/parse.hpp"

namespace cottl::cli {

namespace {

int run_automaton(int argc, char** argv) {
  CLI::App app{"Translate an LTL formula to a transition-based generalized Büchi automaton and "
               "print it in HOA v1 (default), Graphviz DOT, or as a one-line size summary.",
               "cottl automaton"};
  std::string text, syntax_name = "infix", aps;
  bool hoa = false, dot = false, stats = false, names = false, raw = false;
  std::size_t max_states = automata::limits{}.max_states;
  long long timeout_ms = automata::limits{}.time.count();
  app.add_option("formula", text, "the formula")->required();
  app.add_option("--syntax", syntax_name, "formula syntax: infix (Spot), prefix (Polish) or auto")
      ->capture_default_str();
  app.add_option("--aps", aps,
                 "comma-separated proposition names (they win over operator letters)");
  auto* h = app.add_flag("--hoa", hoa, "print HOA v1 (the default)");
  auto* d = app.add_flag("--dot", dot, "print Graphviz DOT");
  auto* st = app.add_flag("--stats", stats, "print 'states S edges E acc-sets A'");
  h->excludes(d)->excludes(st);
  d->excludes(st);
  app.add_flag("--names", names, "label each state with its obligation formula");
  app.add_flag("--no-reduce", raw, "skip simplification and the post-construction reductions");
  app.add_option("--max-states", max_states, "state bound")->capture_default_str();
  app.add_option("--timeout-ms", timeout_ms, "time bound, milliseconds")->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? exit_ok : exit_error;
  }
  auto syn = ltl::syntax_from_string(syntax_name);
  if (!syn) {
    std::fprintf(stderr, "cottl automaton: error: --syntax: %s\n", syn.error().message.c_str());
    return exit_error;
  }
  ltl::parse_options po;
  po.notation = *syn;
  for (const std::string_view p : split(aps, ',')) {
    if (!trim(p).empty()) po.propositions.emplace_back(trim(p));
  }
  auto f = ltl::parse_formula(text, po);
  if (!f) {
    std::fprintf(stderr, "cottl automaton: error: %s\n", f.error().what().c_str());
    return exit_error;
  }
  const automata::limits bounds{.max_states = max_states,
                                .time = std::chrono::milliseconds(timeout_ms)};
  auto a = automata::translate(
      *f, bounds,
      automata::translate_options{.simplify = !raw, .reduce = !raw, .state_names = names});
  if (!a) {
    std::fprintf(stderr, "cottl automaton: error: %s\n", a.error().what().c_str());
    return exit_error;
  }
  if (dot) {
    std::cout << automata::to_dot(*a);
  } else if (stats) {
    std::cout << "states " << a->num_states() << " edges " << a->num_edges() << " acc-sets "
              << a->acc_sets << "\n";
  } else {
    std::cout << automata::to_hoa(*a, text);
  }
  return exit_ok;
}

}  // namespace

COTTL_COMMAND("automaton", "the Büchi automaton of an LTL formula (HOA v1 or DOT)", run_automaton);

}  // namespace cottl::cli
