// cottl equiv: exact LTL equivalence of two formulas, with a distinguishing word when they differ.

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

namespace cottl::cli {

namespace {

struct equiv_settings {
  ltl::parse_options parse;
  automata::limits bounds;
  bool json = false;
};

// Compares one pair; prints its result line; returns the exit status for it.
int compare(const std::string& left, const std::string& right, const std::string& where,
            const equiv_settings& s) {
  auto report_error = [&](const std::string& place, const std::string& message) {
    std::fprintf(stderr, "cottl equiv: error: %s%s\n", place.empty() ? "" : (place + ": ").c_str(),
                 message.c_str());
    if (s.json) {
      nlohmann::json j{{"left", left}, {"right", right}, {"error", message}};
      if (!place.empty()) j["where"] = place;
      std::cout << j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
    }
    return exit_error;
  };
  auto join = [&](const char* side, const error& e) {
    std::string p = where.empty() ? side : where + ": " + side;
    if (!e.where.empty()) p += ", " + e.where;
    return p;
  };
  auto f = ltl::parse_formula(left, s.parse);
  if (!f) return report_error(join("left formula", f.error()), f.error().message);
  auto g = ltl::parse_formula(right, s.parse);
  if (!g) return report_error(join("right formula", g.error()), g.error().message);
  auto e = automata::equivalent(*f, *g, s.bounds);
  if (!e) return report_error(where, e.error().what());
  if (s.json) {
    nlohmann::json j{{"left", left}, {"right", right}, {"equivalent", e->equivalent}};
    if (!e->equivalent && e->witness) {
      j["witness"] = word_json(*e->witness);
      j["holds_on"] = e->left_holds ? "left" : "right";
    }
    std::cout << j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
  } else if (e->equivalent) {
    std::cout << "equivalent\n";
  } else {
    std::cout << "not equivalent: " << ltl::to_string(*e->witness) << " satisfies only the "
              << (e->left_holds ? "left" : "right") << " formula\n";
  }
  return e->equivalent ? exit_ok : exit_negative;
}

int run_equiv(int argc, char** argv) {
  CLI::App app{"Decide whether two LTL formulas are equivalent (same models), exactly; when they "
               "differ, print a lasso word prefix (loop)^w on which exactly one holds. Exit 0 "
               "equivalent, 1 not equivalent, 2 error.",
               "cottl equiv"};
  std::string left, right, file;
  formula_options fo;
  equiv_settings s;
  app.add_option("left", left, "the first formula");
  app.add_option("right", right, "the second formula");
  app.add_option("-F,--file", file,
                 "read pairs from FILE ('-' = stdin), one a line: the two formulas separated by "
                 "a TAB; one result a line (blank lines skipped)");
  add_formula_options(app, fo,
                      "comma-separated proposition names; they win over operator letters (R, X, "
                      "F may be propositions) and may contain spaces",
                      "state bound of the search", "time bound per pair, milliseconds");
  app.add_flag("--json", s.json,
               "one JSON object per pair per line: left, right, equivalent, and when false "
               "witness {prefix, loop, text} and holds_on (left|right)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? exit_ok : exit_error;
  }
  auto po = parse_options_of(fo);
  if (!po) {
    std::fprintf(stderr, "cottl equiv: error: %s\n", po.error().what().c_str());
    return exit_error;
  }
  s.parse = std::move(*po);
  s.bounds = limits_of(fo);
  if (file.empty()) {
    if (left.empty() || right.empty()) {
      std::fprintf(stderr, "cottl equiv: error: give two formulas, or -F FILE\n");
      return exit_error;
    }
    return compare(left, right, "", s);
  }
  if (!left.empty()) {
    std::fprintf(stderr, "cottl equiv: error: give either two formulas or -F FILE, not both\n");
    return exit_error;
  }
  auto lines = read_lines(file);
  if (!lines) {
    std::fprintf(stderr, "cottl equiv: error: %s\n", lines.error().what().c_str());
    return exit_error;
  }
  int status = exit_ok;
  for (const input_line& l : *lines) {
    if (trim(l.text).empty()) continue;
    const std::string where = file + ":" + std::to_string(l.number);
    const std::size_t tab = l.text.find('\t');
    int r = exit_error;
    if (tab == std::string::npos) {
      std::fprintf(stderr, "cottl equiv: error: %s: expected two formulas separated by a TAB\n",
                   where.c_str());
      if (s.json) {
        std::cout << nlohmann::json{{"line", l.number},
                                    {"error", "expected two formulas separated by a TAB"}}
                         .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)
                  << '\n';
      }
    } else {
      r = compare(l.text.substr(0, tab), l.text.substr(tab + 1), where, s);
    }
    status = std::max(status, r);
  }
  return status;
}

}  // namespace

COTTL_COMMAND("equiv", "decide LTL equivalence of two formulas, with a distinguishing word",
              run_equiv);

}  // namespace cottl::cli
