// cottl domain: list the built-in domains, show or check one, and ground instructions in it.

#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "common_input.hpp"
#include "cottl/nlp/domain.hpp"
#include "cottl/nlp/ground.hpp"

namespace cottl::cli {

namespace {

const char* syntax_name(ltl::syntax s) { return s == ltl::syntax::prefix ? "prefix" : "infix"; }

const char* style_name(ltl::notation n) {
  switch (n) {
    case ltl::notation::prefix: return "prefix";
    case ltl::notation::spaced: return "spaced";
    default: return "spot";
  }
}

nlohmann::json domain_json(const nlp::domain& d) {
  nlohmann::json j;
  j["name"] = d.name;
  j["syntax"] = syntax_name(d.syntax);
  j["style"] = style_name(d.style);
  j["description"] = d.description;
  j["source"] = d.source.string();
  j["propositions"] = nlohmann::json::array();
  for (const auto& p : d.propositions) {
    nlohmann::json pj{{"name", p.name}, {"phrases", p.phrases}};
    if (!p.description.empty()) pj["description"] = p.description;
    if (!p.implied.empty()) pj["implied"] = p.implied;
    if (!p.implied_by.empty()) pj["implied_by"] = p.implied_by;
    if (!p.implies.empty()) pj["implies"] = p.implies;
    j["propositions"].push_back(std::move(pj));
  }
  j["ignore"] = d.ignore;
  j["conventions"] = d.conventions;
  j["examples"] = d.examples.size();
  return j;
}

nlohmann::json grounding_json(const nlp::grounding& g, std::string_view instruction) {
  nlohmann::json j;
  j["instruction"] = instruction;
  j["propositions"] = g.propositions();
  j["implied"] = g.implied;
  j["mentions"] = nlohmann::json::array();
  for (const auto& m : g.mentions) {
    j["mentions"].push_back({{"proposition", m.proposition},
                             {"text", m.text},
                             {"phrase", m.phrase},
                             {"score", m.score},
                             {"tokens", {m.first, m.last}}});
  }
  auto list = [](const std::vector<nlp::ambiguity>& v) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& a : v) {
      out.push_back({{"text", a.text}, {"candidates", a.candidates}, {"tokens", {a.first, a.last}}});
    }
    return out;
  };
  j["ambiguous"] = list(g.ambiguous);
  j["unknown"] = list(g.unknown);
  return j;
}

std::string grounding_line(const nlp::grounding& g) {
  std::string out;
  for (const auto& p : g.propositions()) out += (out.empty() ? "" : " ") + p;
  if (out.empty()) out = "-";
  for (const auto& m : g.mentions) {
    out += "\t" + m.proposition + "=\"" + m.text + "\"";
  }
  for (const auto& a : g.ambiguous) {
    std::string c;
    for (const auto& name : a.candidates) c += (c.empty() ? "" : "|") + name;
    out += "\tambiguous \"" + a.text + "\" (" + c + ")";
  }
  for (const auto& a : g.unknown) out += "\tunknown \"" + a.text + "\"";
  return out;
}

int run_domain(int argc, char** argv) {
  CLI::App app{"Built-in and user domains: list them, show or check one, ground instructions.",
               "cottl domain"};
  app.require_subcommand(1);
  app.fallthrough();  // "cottl domain show X --json" as well as "cottl domain --json show X"
  bool json = false;
  app.add_flag("--json", json, "print JSON (one object per line)");
  auto* list = app.add_subcommand("list", "print the names of the built-in domains");
  std::string name;
  auto* show = app.add_subcommand("show", "print a domain's syntax, propositions and phrases");
  show->add_option("domain", name, "built-in domain name or path to a domain file")->required();
  auto* check = app.add_subcommand("check", "validate a domain file (exit 0 valid, 2 invalid)");
  check->add_option("domain", name, "built-in domain name or path to a domain file")->required();
  auto* ground = app.add_subcommand(
      "ground", "ground instructions: the propositions mentioned, ambiguous and unknown places");
  std::string sentence, file;
  ground->add_option("-d,--domain", name, "built-in domain name or path to a domain file")
      ->required();
  ground->add_option("instruction", sentence, "one instruction");
  ground->add_option("-F,--file", file,
                     "many instructions, one a line ('instruction;formula' lines: formula ignored)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? exit_ok : exit_error;
  }

  if (list->parsed()) {
    const auto names = nlp::builtin_domains();
    if (json) {
      std::cout << nlohmann::json{{"domains", names}}.dump() << "\n";
    } else {
      for (const auto& n : names) std::cout << n << "\n";
    }
    return exit_ok;
  }
  auto d = nlp::load_domain(name);
  if (!d) {
    std::fprintf(stderr, "cottl domain: error: %s\n", d.error().what().c_str());
    return exit_error;
  }
  if (check->parsed()) {
    if (json) {
      std::cout << nlohmann::json{{"valid", true}, {"name", d->name}}.dump() << "\n";
    } else {
      std::cout << d->source.string() << ": ok (" << d->propositions.size() << " propositions, "
                << d->examples.size() << " examples)\n";
    }
    return exit_ok;
  }
  if (show->parsed()) {
    if (json) {
      std::cout << domain_json(*d).dump() << "\n";
      return exit_ok;
    }
    std::cout << "name: " << d->name << "\nsyntax: " << syntax_name(d->syntax)
              << "\nstyle: " << style_name(d->style) << "\nsource: " << d->source.string() << "\n";
    if (!d->description.empty()) std::cout << "description: " << d->description << "\n";
    for (const auto& p : d->propositions) {
      std::cout << "  " << p.name;
      if (!p.implied.empty()) std::cout << " [implied " << p.implied << "]";
      for (const auto& ph : p.phrases) std::cout << " | " << ph;
      std::cout << "\n";
    }
    for (const auto& [k, v] : d->conventions) std::cout << "convention " << k << " = " << v << "\n";
    std::cout << "examples: " << d->examples.size() << "\n";
    return exit_ok;
  }
  // ground
  if (sentence.empty() == file.empty()) {
    std::fprintf(stderr, "cottl domain ground: error: give one instruction or -F FILE\n");
    return exit_error;
  }
  const nlp::grounder g(*d);
  auto emit = [&](std::string_view text) {
    const auto result = g.ground(text);
    if (json) {
      std::cout << grounding_json(result, text).dump() << "\n";
    } else {
      std::cout << grounding_line(result) << "\n";
    }
  };
  if (!file.empty()) {
    auto lines = read_lines(file);
    if (!lines) {
      std::fprintf(stderr, "cottl domain ground: error: %s\n", lines.error().what().c_str());
      return exit_error;
    }
    for (const auto& line : *lines) {
      if (line.text.empty()) continue;
      emit(instruction_part(line.text));
    }
  } else {
    emit(sentence);
  }
  return exit_ok;
}

}  // namespace

COTTL_COMMAND("domain", "list, show and check domains; ground instructions in one", run_domain);

}  // namespace cottl::cli
