#pragma once
// A domain: the propositions of a world, how instructions mention them, how its formulas are
// written, and optional few-shot examples. Loaded from a TOML file (data/domains/README.md).

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "cottl/base/error.hpp"
#include "cottl/ltl/parse.hpp"
#include "cottl/ltl/print.hpp"

namespace cottl::nlp {

struct proposition {
  std::string name;                  ///< as formulas write it (may contain spaces)
  std::vector<std::string> phrases;  ///< other ways instructions mention it (name always counts)
  std::string description;           ///< what it stands for, for prompts (optional)
  /// When the proposition holds without being mentioned: "" (never), "always" (in every
  /// instruction of the domain), "otherwise" (when no other proposition is grounded).
  std::string implied;
  /// Implied, when nothing else is grounded, by an instruction that uses all these words
  /// ("yellow", "blue", "green": the task lists every colour but this one).
  std::vector<std::string> implied_by;
  /// Other propositions that hold whenever this one is grounded (the chair is in the red room).
  std::vector<std::string> implies;
};

/// A few-shot example. The reasoning fields are optional; prompts use those present.
struct example {
  std::string instruction;
  std::string formula;                           ///< in the domain's syntax
  std::string roles;                             ///< bracketed semantic roles
  std::vector<std::string> subgoals;             ///< reasoning steps, solved in order
  std::map<std::string, std::string> explanation;  ///< phrase -> proposition or operator
  std::string rationale;                         ///< a short free-text rationale
};

struct domain {
  std::string name;
  ltl::syntax syntax = ltl::syntax::infix;     ///< how this domain's formulas are read
  ltl::notation style = ltl::notation::spot;   ///< how this domain's formulas are printed
  std::string description;                     ///< one paragraph for prompts (optional)
  std::vector<proposition> propositions;
  /// Phrases that look like a mention but are none ("yellow object" in a world of rooms).
  std::vector<std::string> ignore;
  std::vector<example> examples;
  /// Domain conventions as data (keys documented in data/domains/README.md).
  std::map<std::string, std::string> conventions;
  std::filesystem::path source;  ///< the file it came from ("" for an in-memory domain)

  [[nodiscard]] std::vector<std::string> proposition_names() const;
  /// parse_options for this domain's syntax and propositions.
  [[nodiscard]] ltl::parse_options parse_options() const;
  /// The proposition called `name`, or nullptr.
  [[nodiscard]] const proposition* find(std::string_view name) const;
  /// `conventions[key]`, or `fallback` when the domain does not set it.
  [[nodiscard]] std::string convention(std::string_view key, std::string_view fallback = {}) const;
};

/// Parses a domain from TOML text; errors name `source_name` and the line.
[[nodiscard]] result<domain> parse_domain(std::string_view toml_text, std::string_view source_name);

/// Reads and parses one domain file; errors name the file (and line).
[[nodiscard]] result<domain> load_domain_file(const std::filesystem::path& path);

/// `--domain NAME|PATH`: a built-in domain by name (data/domains/NAME.toml), else a file path.
[[nodiscard]] result<domain> load_domain(std::string_view name_or_path);

/// The names of the built-in domains, sorted.
[[nodiscard]] std::vector<std::string> builtin_domains();

}  // namespace cottl::nlp
