// cottl plan: a formula (or an instruction, translated first) and a map give the cheapest plan
// that satisfies the formula: steps from the start, then a loop repeated forever; checked against
// the formula's lasso semantics before it is printed; optionally drawn as SVG.

#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "common_backend.hpp"
#include "cottl/ltl/parse.hpp"
#include "cottl/ltl/print.hpp"
#include "cottl/nlp/domain.hpp"
#include "cottl/planner/map.hpp"
#include "cottl/planner/plan.hpp"
#include "cottl/planner/svg.hpp"

namespace cottl::cli {

namespace {

int error_out(const error& e) {
  std::fprintf(stderr, "cottl plan: error: %s\n", e.what().c_str());
  return exit_error;
}

std::string join(const std::vector<std::string>& parts, std::string_view sep) {
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : std::string(sep)) + p;
  return out;
}

nlohmann::json to_json(const planner::map& m, const planner::lasso_plan& p, ltl::formula f,
                       const std::string& instruction) {
  nlohmann::json j;
  if (!instruction.empty()) j["instruction"] = instruction;
  j["formula"] = ltl::print(f);
  j["map"] = m.name;
  j["exists"] = p.exists;
  j["steps"] = nlohmann::json::array();
  j["loop"] = nlohmann::json::array();
  j["serves"] = {{"steps", nlohmann::json::array()}, {"loop", nlohmann::json::array()}};
  for (const planner::plan_step& s : p.steps) {
    j["steps"].push_back(m.regions[s.region].id);
    j["serves"]["steps"].push_back(s.serves);
  }
  for (const planner::plan_step& s : p.loop) {
    j["loop"].push_back(m.regions[s.region].id);
    j["serves"]["loop"].push_back(s.serves);
  }
  if (p.exists) {
    j["cost"] = p.cost;
    j["moves"] = p.moves;
    j["invariants"] = p.invariants;
  } else {
    j["cost"] = nullptr;
    j["reason"] = p.reason;
  }
  j["stats"] = {{"automaton_states", p.stats.automaton_states},
                {"product_states", p.stats.product_states},
                {"product_edges", p.stats.product_edges},
                {"cycle_searches", p.stats.cycle_searches}};
  return j;
}

void print_text(const planner::map& m, const planner::lasso_plan& p, ltl::formula f) {
  if (!p.exists) {
    std::cout << "no plan for " << planner::readable(f) << " on " << m.name << ": " << p.reason
              << '\n';
    return;
  }
  auto cost = [](double c) {
    std::string s = std::to_string(c);
    s.erase(s.find_last_not_of('0') + 1);
    if (s.back() == '.') s.pop_back();
    return s;
  };
  std::cout << "plan for " << planner::readable(f) << " on " << m.name << ": cost " << cost(p.cost)
            << " (" << p.moves << (p.moves == 1 ? " move" : " moves") << ")\n";
  auto line = [&](const std::string& number, const planner::plan_step& s, bool first) {
    std::cout << "  " << number << ". " << m.regions[s.region].id;
    std::vector<std::string> notes = s.serves;
    if (first) notes.insert(notes.begin(), "start");
    if (!notes.empty()) std::cout << "  — " << join(notes, "; ");
    std::cout << '\n';
  };
  for (std::size_t i = 0; i < p.steps.size(); ++i) line(std::to_string(i + 1), p.steps[i], i == 0);
  std::cout << (p.loop.size() == 1 ? "then stay forever at:\n" : "then repeat forever:\n");
  for (std::size_t i = 0; i < p.loop.size(); ++i) {
    line("L" + std::to_string(i + 1), p.loop[i], p.steps.empty() && i == 0);
  }
  if (!p.invariants.empty()) std::cout << "throughout: " << join(p.invariants, ", ") << '\n';
}

int run_plan(int argc, char** argv) {
  CLI::App app{"Plan on a map: the cheapest lasso of regions (steps, then a loop repeated "
               "forever) whose propositions satisfy an LTL formula, checked against the formula "
               "before it is printed. Exit 0: a plan; 1: no plan (the reason is printed); 2: an "
               "error.",
               "cottl plan"};
  std::string map_name, formula_text, instruction, domain_name, syntax_name = "infix", svg;
  bool json = false, no_stay = false;
  app.add_option("--map", map_name,
                 "built-in map name (data/maps/NAME.toml: drone_plan, clean_up, city_blocks) or "
                 "a path to a map file")
      ->required();
  auto* formula_opt = app.add_option("--formula", formula_text, "the LTL formula to satisfy");
  auto* instruction_opt = app.add_option(
      "--instruction", instruction,
      "a planning instruction, translated to LTL first (needs --domain; the backend options "
      "below choose the translator, the offline rules translator by default)");
  formula_opt->excludes(instruction_opt);
  app.add_option("-d,--domain", domain_name,
                 "built-in domain name or path (for --instruction; with --formula it supplies the "
                 "syntax and proposition names)");
  app.add_option("--syntax", syntax_name, "formula syntax: infix, prefix or auto")
      ->capture_default_str();
  app.add_option("--svg", svg, "also draw the map and the plan as SVG into FILE");
  app.add_flag("--json", json,
               "one JSON object: exists, steps, loop, cost, moves, serves, invariants, reason, "
               "stats");
  app.add_flag("--no-stay", no_stay,
               "do not let the robot wait in a region (by default staying put is a free move, "
               "and a task that ends loops on its last region)");
  backend_options backend;
  add_backend_options(app, backend);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? exit_ok : exit_error;
  }
  if (formula_text.empty() == instruction.empty()) {
    std::fprintf(stderr, "cottl plan: error: give either --formula or --instruction\n");
    return exit_error;
  }
  if (!instruction.empty() && domain_name.empty()) {
    std::fprintf(stderr, "cottl plan: error: --instruction needs --domain\n");
    return exit_error;
  }
  auto m = planner::load_map(map_name);
  if (!m) return error_out(m.error());

  std::optional<nlp::domain> d;
  if (!domain_name.empty()) {
    auto loaded = nlp::load_domain(domain_name);
    if (!loaded) return error_out(loaded.error());
    d = std::move(*loaded);
  }
  ltl::formula f;
  if (!instruction.empty()) {
    auto t = make_translator(backend, *d);
    if (!t) return error_out(t.error());
    const nlp::translation tr = (*t)->translate(instruction);
    if (!tr.value.valid()) {
      return error_out(tr.failure ? *tr.failure
                                  : error{errc::invalid_input, "no translation", "--instruction"});
    }
    f = tr.value;
    if (!json) std::cout << "instruction: " << instruction << "\nformula: " << tr.text << '\n';
  } else {
    ltl::parse_options po = d ? d->parse_options() : ltl::parse_options{};
    if (app.count("--syntax") > 0 || !d) {
      auto syntax = ltl::syntax_from_string(syntax_name);
      if (!syntax) return error_out(error{syntax.error().code, syntax.error().message, "--syntax"});
      po.notation = *syntax;
    }
    for (const std::string& p : m->propositions()) po.propositions.push_back(p);
    auto parsed = ltl::parse_formula(formula_text, po);
    if (!parsed) {
      return error_out(error{parsed.error().code, parsed.error().message,
                             "--formula: " + parsed.error().where});
    }
    f = *parsed;
  }

  planner::plan_options options;
  options.search.allow_stay = !no_stay;
  auto p = planner::plan(*m, f, options);
  if (!p) return error_out(p.error());

  if (!svg.empty()) {
    planner::svg_options so;
    so.title = m->name + ": " + planner::readable(f);
    if (auto w = planner::write_file_atomic(svg, planner::render_svg(*m, &*p, so)); !w) {
      return error_out(w.error());
    }
  }
  if (json) {
    std::cout << to_json(*m, *p, f, instruction)
                     .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)
              << '\n';
  } else {
    print_text(*m, *p, f);
  }
  std::cout.flush();
  return p->exists ? exit_ok : exit_negative;
}

}  // namespace

COTTL_COMMAND("plan", "plan on a map: the cheapest run satisfying a formula (or an instruction)",
              run_plan);

}  // namespace cottl::cli
