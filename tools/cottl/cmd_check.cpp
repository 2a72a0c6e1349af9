// cottl check: parse a formula, list the propositions it uses that are not known, and decide
// whether it is satisfiable and whether it is valid, with witness words.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "common_formula.hpp"
#include "common_input.hpp"
#include "cottl/automata/check.hpp"
#include "cottl/base/text.hpp"
#include "cottl/ltl/lasso.hpp"
#include "cottl/ltl/parse.hpp"
#include "cottl/ltl/print.hpp"
#include "cottl/ltl/rewrite.hpp"

namespace cottl::cli {

namespace {

struct check_settings {
  ltl::parse_options parse;
  bool aps_given = false;
  automata::limits bounds;
  bool json = false;
};

void print_json(const nlohmann::json& j) {
  std::cout << j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
}

int check_one(const std::string& text, const std::string& where, const check_settings& s) {
  auto report_error = [&](const std::string& place, const std::string& message) {
    std::fprintf(stderr, "cottl check: error: %s%s\n", place.empty() ? "" : (place + ": ").c_str(),
                 message.c_str());
    if (s.json) {
      nlohmann::json j{{"formula", text}, {"error", message}};
      if (!place.empty()) j["where"] = place;
      print_json(j);
    }
    return exit_error;
  };
  auto f = ltl::parse_formula(text, s.parse);
  if (!f) {
    std::string place = where;
    if (!f.error().where.empty()) place += (place.empty() ? "" : ": ") + f.error().where;
    return report_error(place, f.error().message);
  }
  const std::vector<std::string> used = ltl::atomic_propositions(*f);
  std::vector<std::string> unknown;
  if (s.aps_given) {
    for (const std::string& p : used) {
      if (std::find(s.parse.propositions.begin(), s.parse.propositions.end(), p) ==
          s.parse.propositions.end()) {
        unknown.push_back(p);
      }
    }
  }
  auto model = automata::find_model(*f, s.bounds);
  if (!model) return report_error(where, model.error().what());
  auto counter = automata::find_model(ltl::formula::neg(*f), s.bounds);
  if (!counter) return report_error(where, counter.error().what());
  const bool sat = model->has_value();
  const bool valid = !counter->has_value();
  if (s.json) {
    nlohmann::json j{{"formula", text},        {"parsed", ltl::to_string(*f)},
                     {"propositions", used},   {"unknown", unknown},
                     {"satisfiable", sat},     {"valid", valid}};
    if (sat) j["witness"] = word_json(**model);
    if (!valid) j["counterexample"] = word_json(**counter);
    print_json(j);
  } else {
    std::cout << "formula: " << ltl::to_string(*f) << "\n";
    std::cout << "propositions:";
    for (const std::string& p : used) std::cout << ' ' << p;
    std::cout << "\n";
    if (!unknown.empty()) {
      std::cout << "unknown propositions:";
      for (const std::string& p : unknown) std::cout << ' ' << p;
      std::cout << "\n";
    }
    std::cout << "satisfiable: " << (sat ? "yes, e.g. " + ltl::to_string(**model) : "no") << "\n";
    std::cout << "valid: " << (valid ? "yes" : "no, fails on " + ltl::to_string(**counter))
              << "\n";
  }
  return sat && unknown.empty() ? exit_ok : exit_negative;
}

int run_check(int argc, char** argv) {
  CLI::App app{"Check an LTL formula: parse it, list the propositions not given with --aps as "
               "unknown, decide satisfiability (with a model) and validity (with a "
               "counterexample). Exit 0 when it parses, is satisfiable and uses only known "
               "propositions; 1 when unsatisfiable or with unknown propositions; 2 on error.",
               "cottl check"};
  std::string formula_text, file;
  formula_options fo;
  check_settings s;
  app.add_option("formula", formula_text, "the formula");
  app.add_option("-F,--file", file,
                 "read formulas from FILE ('-' = stdin), one a line; dataset lines "
                 "'instruction;formula' are accepted (the formula is after the last ';')");
  add_formula_options(app, fo,
                      "comma-separated known proposition names; others are reported as unknown. "
                      "Known names win over operator letters and may contain spaces",
                      "state bound of each search", "time bound per search, milliseconds");
  app.add_flag("--json", s.json,
               "one JSON object per formula per line: formula, parsed, propositions, unknown, "
               "satisfiable, valid, witness, counterexample");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? exit_ok : exit_error;
  }
  auto po = parse_options_of(fo);
  if (!po) {
    std::fprintf(stderr, "cottl check: error: %s\n", po.error().what().c_str());
    return exit_error;
  }
  s.parse = std::move(*po);
  s.aps_given = !fo.aps.empty();
  s.bounds = limits_of(fo);
  if (formula_text.empty() == file.empty()) {
    std::fprintf(stderr, "cottl check: error: give either a formula or -F FILE\n");
    return exit_error;
  }
  if (file.empty()) return check_one(formula_text, "", s);
  auto lines = read_lines(file);
  if (!lines) {
    std::fprintf(stderr, "cottl check: error: %s\n", lines.error().what().c_str());
    return exit_error;
  }
  int status = exit_ok;
  for (const input_line& l : *lines) {
    if (trim(l.text).empty()) continue;
    std::string_view text = l.text;
    if (const std::size_t semi = text.rfind(';'); semi != std::string_view::npos) {
      text = text.substr(semi + 1);
    }
    status = std::max(status,
                      check_one(std::string(trim(text)), file + ":" + std::to_string(l.number), s));
  }
  return status;
}

}  // namespace

COTTL_COMMAND("check", "parse an LTL formula, report unknown propositions, satisfiable/valid",
              run_check);

}  // namespace cottl::cli
