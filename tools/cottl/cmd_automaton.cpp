// cottl automaton: the generalized Büchi automaton of a formula, in HOA v1 or Graphviz DOT.

#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "command.hpp"
#include "common_formula.hpp"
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
  std::string text;
  bool hoa = false, dot = false, stats = false, names = false, raw = false;
  formula_options fo;
  app.add_option("formula", text, "the formula")->required();
  add_formula_options(app, fo, "comma-separated proposition names (they win over operator letters)",
                      "state bound", "time bound, milliseconds");
  auto* h = app.add_flag("--hoa", hoa, "print HOA v1 (the default)");
  auto* d = app.add_flag("--dot", dot, "print Graphviz DOT");
  auto* st = app.add_flag("--stats", stats, "print 'states S edges E acc-sets A'");
  h->excludes(d)->excludes(st);
  d->excludes(st);
  app.add_flag("--names", names, "label each state with its obligation formula");
  app.add_flag("--no-reduce", raw, "skip simplification and the post-construction reductions");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? exit_ok : exit_error;
  }
  auto po = parse_options_of(fo);
  if (!po) {
    std::fprintf(stderr, "cottl automaton: error: %s\n", po.error().what().c_str());
    return exit_error;
  }
  auto f = ltl::parse_formula(text, *po);
  if (!f) {
    std::fprintf(stderr, "cottl automaton: error: %s\n", f.error().what().c_str());
    return exit_error;
  }
  const automata::limits bounds = limits_of(fo);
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
