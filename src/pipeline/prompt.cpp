// The prompt renderer. All styles share the header and the examples; they differ in which
// reasoning fields of an example they show.

#include "cottl/pipeline/prompt.hpp"

#include <algorithm>

#include <nlohmann/json.hpp>

namespace cottl::pipeline {

const char* to_string(prompt_style s) noexcept {
  switch (s) {
    case prompt_style::cot_tl: return "cot-tl";
    case prompt_style::classical_cot: return "classical-cot";
    case prompt_style::io: return "io";
  }
  return "?";
}

result<prompt_style> prompt_style_from_string(std::string_view name) {
  if (name == "cot-tl") return prompt_style::cot_tl;
  if (name == "classical-cot") return prompt_style::classical_cot;
  if (name == "io") return prompt_style::io;
  return fail(errc::invalid_input,
              "unknown prompt style '" + std::string(name) + "' (cot-tl, classical-cot or io)",
              "--prompt-style");
}

std::vector<std::pair<std::string, std::string>> allowed_operators(const nlp::domain& d) {
  const bool prefix = d.syntax == ltl::syntax::prefix;
  std::vector<std::pair<std::string, std::string>> all = {
      {"!", "not"},
      {"&", "and"},
      {"|", "or"},
      {"->", "implies"},
      {"X", "next step"},
      {"F", "eventually (finally)"},
      {"G", "always (globally)"},
      {"U", "until (strong: the right side must happen)"},
  };
  const auto names = d.proposition_names();
  std::erase_if(all, [&](const auto& p) {
    return std::find(names.begin(), names.end(), p.first) != names.end();
  });
  if (!prefix) all.emplace_back("( )", "grouping");
  return all;
}

namespace {

std::string join(const std::vector<std::string>& items, std::string_view sep) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += sep;
    out += items[i];
  }
  return out;
}

bool shows_roles(const prompt_options& o) { return o.style == prompt_style::cot_tl && o.srl; }

}  // namespace

std::string render_header(const nlp::domain& d, const prompt_options& o) {
  const bool prefix = d.syntax == ltl::syntax::prefix;
  std::string h =
      "You translate natural-language instructions for a robot into Linear Temporal Logic (LTL) "
      "formulas.\n";
  if (!d.description.empty()) h += "\nThe world: " + d.description + "\n";
  h += "\nAllowed propositions (use exactly these names, nothing else): " +
       join(d.proposition_names(), ", ") + "\n";
  const bool described = std::any_of(d.propositions.begin(), d.propositions.end(),
                                     [](const nlp::proposition& p) { return !p.description.empty(); });
  if (described) {
    for (const nlp::proposition& p : d.propositions)
      if (!p.description.empty()) h += "  " + p.name + "  " + p.description + "\n";
  }
  h += "Allowed operators, written in ";
  h += prefix ? "prefix (Polish) notation: every operator comes before its operands, "
                "no parentheses (`F & a F b` means F (a & F b))"
              : "infix notation with parentheses (`F ( a & F ( b ) )`)";
  h += ":\n";
  for (const auto& [token, meaning] : allowed_operators(d)) h += "  " + token + "  " + meaning + "\n";
  h += "\nAnswer in the format of the examples. ";
  switch (o.style) {
    case prompt_style::cot_tl:
      h += std::string(shows_roles(o) ? "Use the semantic roles given with the instruction, solve "
                                        "its subgoals in order, "
                                      : "Solve the instruction's subgoals in order, ") +
           "explain which words map to which propositions and operators, ";
      break;
    case prompt_style::classical_cot: h += "Give a short rationale, "; break;
    case prompt_style::io: h += "Give no explanation, "; break;
  }
  h += "then write the line `Final formula: <formula>` and end with ";
  h += finish_keyword;
  h += ".\n";
  return h;
}

std::string render_example(const nlp::example& e, const prompt_options& o) {
  std::string s = "Instruction: " + e.instruction + "\n";
  switch (o.style) {
    case prompt_style::cot_tl: {
      if (shows_roles(o) && !e.roles.empty()) s += "Roles: " + e.roles + "\n";
      if (!e.subgoals.empty()) {
        s += "Reasoning:\n";
        for (std::size_t i = 0; i < e.subgoals.size(); ++i)
          s += std::to_string(i + 1) + ". " + e.subgoals[i] + "\n";
      }
      if (!e.explanation.empty()) {
        // A dictionary, as the paper writes it; JSON string escapes keep it unambiguous.
        std::string dict;
        for (const auto& [phrase, meaning] : e.explanation)
          dict += (dict.empty() ? "" : ", ") + nlohmann::json(phrase).dump() + ": " +
                  nlohmann::json(meaning).dump();
        s += "Explanation: {" + dict + "}\n";
      }
      break;
    }
    case prompt_style::classical_cot: {
      std::string why = e.rationale;
      if (why.empty()) why = join(e.subgoals, " ");
      if (!why.empty()) s += "Rationale: " + why + "\n";
      break;
    }
    case prompt_style::io: break;
  }
  s += "Final formula: " + e.formula + "\n";
  s += finish_keyword;
  s += "\n";
  return s;
}

std::string render_query(const nlp::domain& d, std::string_view instruction,
                         std::string_view query_roles, const prompt_options& o) {
  std::string s;
  for (const nlp::example& e : d.examples) s += render_example(e, o) + "\n";
  s += "Instruction: ";
  s += instruction;
  s += "\n";
  if (shows_roles(o) && !query_roles.empty()) {
    s += "Roles: ";
    s += query_roles;
    s += "\n";
  }
  return s;
}

std::vector<llm::message> render_prompt(const nlp::domain& d, std::string_view instruction,
                                        std::string_view query_roles, const prompt_options& o) {
  return {{"system", render_header(d, o)}, {"user", render_query(d, instruction, query_roles, o)}};
}

std::vector<llm::message> render_retry(const std::vector<llm::message>& original,
                                       std::string_view rejected_answer,
                                       std::string_view checker_message) {
  std::vector<llm::message> m = original;
  m.push_back({"assistant", std::string(rejected_answer)});
  std::string fix = "The model checker rejected this answer: ";
  fix += checker_message;
  fix += "\nTranslate the same instruction again, in the same format, ending with the line "
         "`Final formula: <formula>` and ";
  fix += finish_keyword;
  fix += ".";
  m.push_back({"user", std::move(fix)});
  return m;
}

}  // namespace cottl::pipeline
