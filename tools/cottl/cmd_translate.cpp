// cottl translate: planning instructions to LTL in the domain's syntax, with the chain of
// thought. The default backend is the offline rules translator (no model, no key, no network).

#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "common_backend.hpp"
#include "common_input.hpp"
#include "cottl/base/text.hpp"
#include "cottl/ltl/print.hpp"
#include "cottl/nlp/domain.hpp"
#include "cottl/nlp/translation.hpp"

namespace cottl::cli {

namespace {

nlohmann::json to_json(const nlp::translation& t, const input_line& in, bool numbered) {
  nlohmann::json j;
  j["instruction"] = in.text;
  if (numbered) j["line"] = in.number;
  j["formula"] = t.value.valid() ? nlohmann::json(t.text) : nlohmann::json(nullptr);
  j["spot"] = t.value.valid() ? nlohmann::json(ltl::to_string(t.value)) : nlohmann::json(nullptr);
  j["confidence"] = t.confidence;
  j["steps"] = nlohmann::json::array();
  for (const nlp::step& s : t.steps) {
    nlohmann::json o{{"kind", s.kind}, {"text", s.text}};
    if (!s.formula.empty()) o["formula"] = s.formula;
    j["steps"].push_back(std::move(o));
  }
  j["reasoning"] = t.reasoning;
  if (!t.samples.empty()) {
    j["samples"] = nlohmann::json::array();
    for (const nlp::sample& s : t.samples) {
      j["samples"].push_back(
          {{"text", s.text}, {"formula", s.formula}, {"verdict", s.verdict}, {"tries", s.tries}});
    }
  }
  if (t.tokens.requests > 0) {
    j["usage"] = {{"requests", t.tokens.requests},
                  {"prompt_tokens", t.tokens.prompt_tokens},
                  {"completion_tokens", t.tokens.completion_tokens}};
  }
  if (t.failure) {
    j["error"] = {{"code", to_string(t.failure->code)}, {"message", t.failure->message}};
  }
  return j;
}

int run_translate(int argc, char** argv) {
  CLI::App app{"Translate planning instructions to LTL in the domain's syntax, showing the chain "
               "of thought (roles -> subgoals -> relations -> formula)",
               "cottl translate"};
  std::string instruction, file, domain_name;
  backend_options backend;
  bool json = false, explain = false;
  app.add_option("instruction", instruction, "the instruction to translate");
  app.add_option("-F,--file", file,
                 "read instructions from FILE, one a line ('-' = stdin); dataset lines "
                 "'instruction;gold' are accepted and the gold ignored");
  app.add_option("-d,--domain", domain_name, "built-in domain name or path to a domain file")
      ->required();
  add_backend_options(app, backend);
  app.add_flag("--json", json,
               "one JSON object per input per line: formula (or null), confidence, steps, "
               "reasoning, error");
  app.add_flag("--explain", explain, "print the chain of thought under each formula");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? exit_ok : exit_error;
  }
  if (instruction.empty() == file.empty()) {
    std::fprintf(stderr, "cottl translate: error: give either an instruction or -F FILE\n");
    return exit_error;
  }
  auto d = nlp::load_domain(domain_name);
  if (!d) {
    std::fprintf(stderr, "cottl translate: error: %s\n", d.error().what().c_str());
    return exit_error;
  }
  auto t = make_translator(backend, *d);
  if (!t) {
    std::fprintf(stderr, "cottl translate: error: %s\n", t.error().what().c_str());
    return exit_error;
  }
  std::vector<input_line> inputs;
  if (!file.empty()) {
    auto lines = read_lines(file);
    if (!lines) {
      std::fprintf(stderr, "cottl translate: error: %s\n", lines.error().what().c_str());
      return exit_error;
    }
    for (input_line& l : *lines) {
      if (trim(l.text).empty()) continue;
      inputs.push_back({l.number, std::string(instruction_part(l.text))});
    }
  } else {
    inputs.push_back({1, instruction});
  }
  int status = exit_ok;
  for (const input_line& in : inputs) {
    const nlp::translation tr = (*t)->translate(in.text);
    if (!tr.value.valid() && status == exit_ok) status = exit_negative;
    if (json) {
      std::cout << to_json(tr, in, !file.empty())
                       .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)
                << '\n';
      continue;
    }
    if (tr.value.valid()) {
      std::cout << tr.text << '\n';
    } else {
      std::cout << '\n';
      const std::string where = file.empty() ? std::string("instruction")
                                             : file + ":" + std::to_string(in.number);
      std::fprintf(stderr, "cottl translate: error: %s: %s\n", where.c_str(),
                   tr.failure ? tr.failure->message.c_str() : "no answer");
    }
    if (explain) {
      for (const nlp::step& s : tr.steps) {
        std::cout << "  " << s.kind << ": " << s.text;
        if (!s.formula.empty()) std::cout << ": `" << s.formula << '`';
        std::cout << '\n';
      }
      std::cout << "  confidence: " << tr.confidence << '\n';
    }
  }
  std::cout.flush();
  return status;
}

}  // namespace

COTTL_COMMAND("translate",
              "translate instructions to LTL (offline rules backend by default), with reasoning",
              run_translate);

}  // namespace cottl::cli
