#include "common_formula.hpp"

#include <chrono>

#include "cottl/base/text.hpp"

namespace cottl::cli {

void add_formula_options(CLI::App& app, formula_options& o, std::string_view aps_help,
                         std::string_view states_help, std::string_view time_help) {
  app.add_option("--syntax", o.syntax, "formula syntax: infix (Spot), prefix (Polish) or auto")
      ->capture_default_str();
  app.add_option("--aps", o.aps, std::string(aps_help));
  app.add_option("--max-states", o.max_states, std::string(states_help))->capture_default_str();
  app.add_option("--timeout-ms", o.timeout_ms, std::string(time_help))->capture_default_str();
}

result<ltl::parse_options> parse_options_of(const formula_options& o) {
  auto syn = ltl::syntax_from_string(o.syntax);
  if (!syn) return fail(errc::invalid_input, syn.error().message, "--syntax");
  ltl::parse_options po;
  po.notation = *syn;
  for (const std::string_view p : split(o.aps, ',')) {
    if (!trim(p).empty()) po.propositions.emplace_back(trim(p));
  }
  return po;
}

automata::limits limits_of(const formula_options& o) {
  return automata::limits{.max_states = o.max_states,
                          .time = std::chrono::milliseconds(o.timeout_ms)};
}

nlohmann::json word_json(const ltl::lasso& w) {
  auto letters = [](const std::vector<ltl::letter>& ls) {
    nlohmann::json a = nlohmann::json::array();
    for (const ltl::letter& l : ls) a.push_back(std::vector<std::string>(l.begin(), l.end()));
    return a;
  };
  return {{"prefix", letters(w.prefix)}, {"loop", letters(w.loop)}, {"text", ltl::to_string(w)}};
}

}  // namespace cottl::cli
