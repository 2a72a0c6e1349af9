// cottl srl: the semantic roles of planning instructions, bracketed or as JSON.

#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "common_input.hpp"
#include "cottl/base/text.hpp"
#include "cottl/nlp/domain.hpp"
#include "cottl/nlp/srl.hpp"

namespace cottl::cli {

namespace {

int run_srl(int argc, char** argv) {
  CLI::App app{"Label planning instructions with semantic roles (VerbNet-style predicates, "
               "destination/path/source/avoid/stay/theme roles, clause links)",
               "cottl srl"};
  std::string sentence, file, domain_name;
  bool json = false;
  app.add_option("sentence", sentence, "the instruction to label");
  app.add_option("-F,--file", file,
                 "read instructions from FILE, one a line ('-' = stdin); dataset lines "
                 "'instruction;formula' are accepted and the formula ignored");
  app.add_option("-d,--domain", domain_name, "built-in domain name or path to a domain file")
      ->required();
  app.add_flag("--json", json, "one JSON object per instruction per line");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? exit_ok : exit_error;
  }
  if (sentence.empty() == file.empty()) {
    std::fprintf(stderr, "cottl srl: error: give either an instruction or -F FILE\n");
    return exit_error;
  }
  auto d = nlp::load_domain(domain_name);
  if (!d) {
    std::fprintf(stderr, "cottl srl: error: %s\n", d.error().what().c_str());
    return exit_error;
  }
  std::vector<input_line> inputs;
  if (!file.empty()) {
    auto lines = read_lines(file);
    if (!lines) {
      std::fprintf(stderr, "cottl srl: error: %s\n", lines.error().what().c_str());
      return exit_error;
    }
    for (input_line& l : *lines) {
      if (trim(l.text).empty()) continue;
      inputs.push_back({l.number, std::string(instruction_part(l.text))});
    }
  } else {
    inputs.push_back({1, sentence});
  }
  const nlp::role_labeller labeller(*d);
  for (const input_line& in : inputs) {
    const nlp::labelling l = labeller.label(in.text);
    if (json) {
      nlohmann::json j = l.to_json();
      j["instruction"] = in.text;
      if (!file.empty()) j["line"] = in.number;
      std::cout << j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
    } else {
      std::cout << l.bracketed() << '\n';
    }
  }
  return exit_ok;
}

}  // namespace

COTTL_COMMAND("srl", "label instructions with semantic roles (bracketed or JSON)", run_srl);

}  // namespace cottl::cli
