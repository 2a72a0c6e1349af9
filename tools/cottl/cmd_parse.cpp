// cottl parse: read formulas in Spot's infix or prefix notation and print them in any style.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "command.hpp"
#include "common_input.hpp"
#include "cottl/base/text.hpp"
#include "cottl/ltl/parse.hpp"
#include "cottl/ltl/print.hpp"

namespace cottl::cli {

namespace {

struct parse_settings {
  ltl::parse_options parse;
  ltl::notation to = ltl::notation::spot;
  bool json = false;
};

const char* syntax_name(ltl::syntax s) {
  return s == ltl::syntax::prefix ? "prefix" : s == ltl::syntax::infix ? "infix" : "auto";
}

// One input; `where` is "FILE:LINE:" for -F inputs, empty for a single formula.
bool parse_one(std::string_view text, const std::string& where, std::size_t line,
               const parse_settings& s) {
  const ltl::parse_result r = ltl::parse(text, s.parse);
  if (s.json) {
    nlohmann::json j;
    j["input"] = printable(text, text.size() + 1);
    if (line > 0) j["line"] = line;
    j["ok"] = r.value.valid();
    if (r) {
      j["formula"] = ltl::print(r.value, s.to, s.parse.propositions);
      j["syntax"] = syntax_name(r.used);
    } else {
      j["error"] = r.diagnostics.front().message;
      j["column"] = r.diagnostics.front().column;
    }
    std::cout << j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    return r.value.valid();
  }
  if (r) {
    std::cout << ltl::print(r.value, s.to, s.parse.propositions) << "\n";
    return true;
  }
  for (const ltl::diagnostic& d : r.diagnostics) {
    std::fprintf(stderr, "cottl parse: error: %s%s%zu: %s\n", where.c_str(),
                 where.empty() ? "column " : "", d.column, d.message.c_str());
  }
  return false;
}

int run_parse(int argc, char** argv) {
  CLI::App app{"Parse LTL formulas and print them. Infix is Spot's syntax (GFa, \"Elm St\" U b, "
               "F ( a & F ( b ) )); prefix is the Polish notation of the CleanUp and "
               "pick-and-place data (F & B F C). Errors name the column and go to stderr. "
               "Exit 0 when every input parses, 2 otherwise.",
               "cottl parse"};
  std::string formula_text, file, syntax_opt = "infix", to_opt = "spot", aps;
  bool gold = false;
  parse_settings s;
  app.add_option("formula", formula_text, "the formula");
  app.add_option("-F,--file", file,
                 "read formulas from FILE ('-' = stdin), one a line; blank lines are skipped; "
                 "errors are FILE:LINE:COLUMN");
  app.add_option("--syntax", syntax_opt, "input syntax: infix (Spot), prefix (Polish) or auto "
                                         "(infix, then prefix)")
      ->capture_default_str();
  app.add_option("--aps", aps,
                 "comma-separated proposition names; they win over operator letters (R, X, ...), "
                 "may contain spaces or apostrophes unquoted, and are printed unquoted")
      ->capture_default_str();
  app.add_option("--to", to_opt, "output style: spot, prefix, spaced, latex or utf8")
      ->capture_default_str();
  app.add_flag("--gold", gold,
               "inputs are dataset lines 'instruction;formula': read the part after the last ';'");
  app.add_flag("--json", s.json,
               "one JSON object per input per line: {\"input\",\"ok\":true,\"formula\",\"syntax\"} "
               "or {\"input\",\"ok\":false,\"error\",\"column\"} (with \"line\" for -F)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? exit_ok : exit_error;
  }
  const auto syn = ltl::syntax_from_string(syntax_opt);
  if (!syn) {
    std::fprintf(stderr, "cottl parse: error: --syntax: %s\n", syn.error().message.c_str());
    return exit_error;
  }
  const auto to = ltl::notation_from_string(to_opt);
  if (!to) {
    std::fprintf(stderr, "cottl parse: error: --to: %s\n", to.error().message.c_str());
    return exit_error;
  }
  s.parse.notation = *syn;
  s.to = *to;
  for (const std::string_view p : split(aps, ',')) {
    if (!trim(p).empty()) s.parse.propositions.emplace_back(trim(p));
  }
  const auto formula_part = [&](std::string_view text) {
    if (!gold) return text;
    const std::size_t semi = text.rfind(';');
    return semi == std::string_view::npos ? text : text.substr(semi + 1);
  };
  if (formula_text.empty() == file.empty()) {
    std::fprintf(stderr, "cottl parse: error: give either a formula or -F FILE\n");
    return exit_error;
  }
  if (file.empty()) return parse_one(formula_part(formula_text), "", 0, s) ? exit_ok : exit_error;
  auto lines = read_lines(file);
  if (!lines) {
    std::fprintf(stderr, "cottl parse: error: %s\n", lines.error().what().c_str());
    return exit_error;
  }
  int status = exit_ok;
  for (const input_line& l : *lines) {
    if (trim(l.text).empty()) continue;
    const std::string where = file + ":" + std::to_string(l.number) + ":";
    if (!parse_one(formula_part(l.text), where, l.number, s)) status = exit_error;
  }
  return status;
}

}  // namespace

COTTL_COMMAND("parse", "parse LTL formulas (infix or prefix) and print them in any style",
              run_parse);

}  // namespace cottl::cli
