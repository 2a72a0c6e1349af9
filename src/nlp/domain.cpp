#include "cottl/nlp/domain.hpp"

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>
#include <system_error>

#include <toml++/toml.h>

#include "cottl/base/paths.hpp"
#include "cottl/base/text.hpp"
#include "lexicon_internal.hpp"

namespace cottl::nlp {

namespace {

// Every problem is reported as "file:line" (or "file:line:column") + a message.
std::string place(std::string_view source, const toml::source_region& region) {
  std::string out(source);
  if (region.begin.line > 0) {
    out += ':' + std::to_string(region.begin.line);
    if (region.begin.column > 0) out += ':' + std::to_string(region.begin.column);
  }
  return out;
}

tl::unexpected<error> bad(std::string_view source, const toml::node& where, std::string message) {
  return fail(errc::invalid_input, std::move(message), place(source, where.source()));
}

const std::set<std::string, std::less<>> known_top = {
    "name", "syntax", "style", "description", "proposition", "example", "conventions", "ignore"};
const std::set<std::string, std::less<>> known_prop = {"name", "phrases", "description",
                                                        "implied", "implied_by", "implies"};
const std::set<std::string, std::less<>> known_example = {
    "instruction", "formula", "roles", "subgoals", "explanation", "rationale"};

// Unknown keys are errors: a misspelt key ("phrase" for "phrases") would otherwise be ignored.
result<void> check_keys(std::string_view source, const toml::table& table,
                        const std::set<std::string, std::less<>>& known, std::string_view what) {
  for (const auto& [key, value] : table) {
    if (!known.contains(key.str())) {
      return fail(errc::invalid_input,
                  "unknown key '" + std::string(key.str()) + "' in " + std::string(what),
                  place(source, key.source()));
    }
  }
  return {};
}

result<std::string> required_string(std::string_view source, const toml::table& table,
                                    std::string_view key, std::string_view what) {
  const toml::node* node = table.get(key);
  if (node == nullptr) {
    return bad(source, table, std::string(what) + " has no '" + std::string(key) + "'");
  }
  const auto* value = node->as_string();
  if (value == nullptr) {
    return bad(source, *node, "'" + std::string(key) + "' of " + std::string(what) +
                                  " must be a string");
  }
  std::string text = value->get();
  if (trim(text).empty()) {
    return bad(source, *node, "'" + std::string(key) + "' of " + std::string(what) +
                                  " is empty");
  }
  return text;
}

result<std::string> optional_string(std::string_view source, const toml::table& table,
                                    std::string_view key, std::string_view what) {
  const toml::node* node = table.get(key);
  if (node == nullptr) return std::string();
  const auto* value = node->as_string();
  if (value == nullptr) {
    return bad(source, *node, "'" + std::string(key) + "' of " + std::string(what) +
                                  " must be a string");
  }
  return value->get();
}

result<std::vector<std::string>> string_list(std::string_view source, const toml::table& table,
                                             std::string_view key, std::string_view what) {
  std::vector<std::string> out;
  const toml::node* node = table.get(key);
  if (node == nullptr) return out;
  const auto* array = node->as_array();
  if (array == nullptr) {
    return bad(source, *node, "'" + std::string(key) + "' of " + std::string(what) +
                                  " must be an array of strings");
  }
  for (const auto& item : *array) {
    const auto* value = item.as_string();
    if (value == nullptr) {
      return bad(source, item, "'" + std::string(key) + "' of " + std::string(what) +
                                   " must contain only strings");
    }
    if (trim(value->get()).empty()) {
      return bad(source, item, "an empty string in '" + std::string(key) + "' of " +
                                   std::string(what));
    }
    out.push_back(value->get());
  }
  return out;
}

result<std::map<std::string, std::string>> string_table(std::string_view source,
                                                        const toml::table& parent,
                                                        std::string_view key,
                                                        std::string_view what) {
  std::map<std::string, std::string> out;
  const toml::node* node = parent.get(key);
  if (node == nullptr) return out;
  const auto* table = node->as_table();
  if (table == nullptr) {
    return bad(source, *node, "'" + std::string(key) + "' of " + std::string(what) +
                                  " must be a table of strings");
  }
  for (const auto& [k, v] : *table) {
    const auto* value = v.as_string();
    if (value == nullptr) {
      return bad(source, v, "'" + std::string(key) + "." + std::string(k.str()) +
                                "' must be a string");
    }
    out.emplace(std::string(k.str()), value->get());
  }
  return out;
}

// Lower-cased, with runs of white space collapsed: how duplicate names and phrases compare.
std::string fold(std::string_view text) {
  std::string out;
  bool space = false;
  for (const char c : trim(text)) {
    if (c == ' ' || c == '\t') {
      space = true;
      continue;
    }
    if (space && !out.empty()) out += ' ';
    space = false;
    out += (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
  }
  return out;
}

result<proposition> read_proposition(std::string_view source, const toml::table& table,
                                     std::size_t index) {
  const std::string what = "proposition #" + std::to_string(index + 1);
  COTTL_RETURN_IF_ERROR(check_keys(source, table, known_prop, what));
  proposition p;
  COTTL_ASSIGN_OR_RETURN(p.name, required_string(source, table, "name", what));
  if (p.name != trim(p.name)) {
    return bad(source, *table.get("name"), "proposition name '" + p.name +
                                               "' has leading or trailing spaces");
  }
  if (p.name.find_first_of("()\"\n\t;") != std::string::npos) {
    return bad(source, *table.get("name"),
               "proposition name '" + p.name + "' contains a character formulas cannot hold");
  }
  COTTL_ASSIGN_OR_RETURN(p.phrases, string_list(source, table, "phrases", "proposition '" + p.name + "'"));
  COTTL_ASSIGN_OR_RETURN(p.description,
                         optional_string(source, table, "description", "proposition '" + p.name + "'"));
  COTTL_ASSIGN_OR_RETURN(p.implied,
                         optional_string(source, table, "implied", "proposition '" + p.name + "'"));
  if (!p.implied.empty() && p.implied != "always" && p.implied != "otherwise") {
    return bad(source, *table.get("implied"),
               "unknown 'implied' value (expected \"always\" or \"otherwise\")");
  }
  COTTL_ASSIGN_OR_RETURN(p.implied_by,
                         string_list(source, table, "implied_by", "proposition '" + p.name + "'"));
  COTTL_ASSIGN_OR_RETURN(p.implies,
                         string_list(source, table, "implies", "proposition '" + p.name + "'"));
  const auto* phrase_nodes = table.get_as<toml::array>("phrases");
  for (std::size_t i = 0; i < p.phrases.size(); ++i) {
    auto compiled = detail::compile_phrase(p.phrases[i]);
    if (!compiled) {
      return bad(source, *phrase_nodes->get(i),
                 "bad phrase '" + p.phrases[i] + "' of '" + p.name + "': " + compiled.error().message);
    }
  }
  if (auto compiled = detail::compile_phrase(p.name); !compiled) {
    return bad(source, *table.get("name"), "proposition name '" + p.name + "' has no words");
  }
  return p;
}

result<example> read_example(std::string_view source, const toml::table& table,
                             std::size_t index) {
  const std::string what = "example #" + std::to_string(index + 1);
  COTTL_RETURN_IF_ERROR(check_keys(source, table, known_example, what));
  example e;
  COTTL_ASSIGN_OR_RETURN(e.instruction, required_string(source, table, "instruction", what));
  COTTL_ASSIGN_OR_RETURN(e.formula, required_string(source, table, "formula", what));
  COTTL_ASSIGN_OR_RETURN(e.roles, optional_string(source, table, "roles", what));
  COTTL_ASSIGN_OR_RETURN(e.subgoals, string_list(source, table, "subgoals", what));
  COTTL_ASSIGN_OR_RETURN(e.explanation, string_table(source, table, "explanation", what));
  COTTL_ASSIGN_OR_RETURN(e.rationale, optional_string(source, table, "rationale", what));
  return e;
}

template <class Fn>
result<void> for_each_table(std::string_view source, const toml::table& root, std::string_view key,
                            Fn&& fn) {
  const toml::node* node = root.get(key);
  if (node == nullptr) return {};
  const auto* array = node->as_array();
  if (array == nullptr) {
    return bad(source, *node, "'" + std::string(key) + "' must be an array of tables ([[" +
                                  std::string(key) + "]])");
  }
  std::size_t index = 0;
  for (const auto& item : *array) {
    const auto* table = item.as_table();
    if (table == nullptr) {
      return bad(source, item, "each '" + std::string(key) + "' must be a table");
    }
    COTTL_RETURN_IF_ERROR(fn(*table, index));
    ++index;
  }
  return {};
}

}  // namespace

std::vector<std::string> domain::proposition_names() const {
  std::vector<std::string> out;
  out.reserve(propositions.size());
  for (const auto& p : propositions) out.push_back(p.name);
  return out;
}

ltl::parse_options domain::parse_options() const {
  ltl::parse_options options;
  options.notation = syntax;
  options.propositions = proposition_names();
  return options;
}

const proposition* domain::find(std::string_view name) const {
  for (const auto& p : propositions) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

std::string domain::convention(std::string_view key, std::string_view fallback) const {
  const auto it = conventions.find(std::string(key));
  return it != conventions.end() ? it->second : std::string(fallback);
}

result<domain> parse_domain(std::string_view toml_text, std::string_view source_name) {
  toml::table root;
  try {
    root = toml::parse(toml_text, source_name);
  } catch (const toml::parse_error& err) {
    return fail(errc::parse, std::string(err.description()), place(source_name, err.source()));
  }
  COTTL_RETURN_IF_ERROR(check_keys(source_name, root, known_top, "the domain"));

  domain d;
  COTTL_ASSIGN_OR_RETURN(d.name, required_string(source_name, root, "name", "the domain"));

  const toml::node* syntax_node = root.get("syntax");
  if (syntax_node == nullptr) {
    return bad(source_name, root, "the domain has no 'syntax' (infix or prefix)");
  }
  if (const auto* s = syntax_node->as_string(); s != nullptr && s->get() == "infix") {
    d.syntax = ltl::syntax::infix;
  } else if (s != nullptr && s->get() == "prefix") {
    d.syntax = ltl::syntax::prefix;
  } else {
    return bad(source_name, *syntax_node, "unknown syntax (expected \"infix\" or \"prefix\")");
  }
  d.style = d.syntax == ltl::syntax::prefix ? ltl::notation::prefix : ltl::notation::spot;
  if (const toml::node* style_node = root.get("style"); style_node != nullptr) {
    const auto* s = style_node->as_string();
    const std::string value = s != nullptr ? s->get() : std::string();
    if (value == "spot") {
      d.style = ltl::notation::spot;
    } else if (value == "spaced") {
      d.style = ltl::notation::spaced;
    } else if (value == "prefix") {
      d.style = ltl::notation::prefix;
    } else {
      return bad(source_name, *style_node,
                 "unknown style (expected \"spot\", \"spaced\" or \"prefix\")");
    }
  }
  COTTL_ASSIGN_OR_RETURN(d.description,
                         optional_string(source_name, root, "description", "the domain"));

  std::map<std::string, std::string> seen_phrase;  // folded phrase -> proposition
  std::set<std::string> seen_name;
  COTTL_RETURN_IF_ERROR(for_each_table(
      source_name, root, "proposition",
      [&](const toml::table& table, std::size_t index) -> result<void> {
        COTTL_ASSIGN_OR_RETURN(proposition p, read_proposition(source_name, table, index));
        if (!seen_name.insert(p.name).second) {
          return bad(source_name, *table.get("name"), "duplicate proposition '" + p.name + "'");
        }
        // The name is a phrase too; a phrase shared by two propositions is made ambiguous
        // on purpose only by listing it twice, which is an error here (the grounder already
        // reports shared words such as a colour as ambiguous).
        std::vector<std::pair<std::string, const toml::node*>> phrases;
        phrases.emplace_back(fold(p.name), table.get("name"));
        if (const auto* arr = table.get_as<toml::array>("phrases"); arr != nullptr) {
          for (std::size_t i = 0; i < p.phrases.size(); ++i) {
            phrases.emplace_back(fold(p.phrases[i]), arr->get(i));
          }
        }
        std::set<std::string> own;
        for (const auto& [phrase, node] : phrases) {
          if (!own.insert(phrase).second) continue;  // "red room" as name and phrase: harmless
          const auto [it, inserted] = seen_phrase.emplace(phrase, p.name);
          if (!inserted) {
            return bad(source_name, node != nullptr ? *node : static_cast<const toml::node&>(table),
                       "phrase '" + phrase + "' of '" + p.name + "' already names '" +
                           it->second + "'");
          }
        }
        d.propositions.push_back(std::move(p));
        return {};
      }));
  if (d.propositions.empty()) {
    return bad(source_name, root, "the domain has no [[proposition]]");
  }
  {
    const auto* props = root.get_as<toml::array>("proposition");
    for (std::size_t i = 0; i < d.propositions.size(); ++i) {
      for (const auto& other : d.propositions[i].implies) {
        if (d.find(other) == nullptr || other == d.propositions[i].name) {
          const toml::node* node = props->get(i)->as_table()->get("implies");
          return bad(source_name, *node, "'implies' of '" + d.propositions[i].name +
                                             "' names '" + other + "', which is no other proposition");
        }
      }
    }
  }

  COTTL_ASSIGN_OR_RETURN(d.ignore, string_list(source_name, root, "ignore", "the domain"));
  if (const auto* arr = root.get_as<toml::array>("ignore"); arr != nullptr) {
    for (std::size_t i = 0; i < d.ignore.size(); ++i) {
      if (auto compiled = detail::compile_phrase(d.ignore[i]); !compiled) {
        return bad(source_name, *arr->get(i),
                   "bad phrase '" + d.ignore[i] + "' in 'ignore': " + compiled.error().message);
      }
    }
  }
  COTTL_ASSIGN_OR_RETURN(d.conventions,
                         string_table(source_name, root, "conventions", "the domain"));

  const ltl::parse_options options = d.parse_options();
  COTTL_RETURN_IF_ERROR(for_each_table(
      source_name, root, "example",
      [&](const toml::table& table, std::size_t index) -> result<void> {
        COTTL_ASSIGN_OR_RETURN(example e, read_example(source_name, table, index));
        auto parsed_formula = ltl::parse_formula(e.formula, options);
        if (!parsed_formula) {
          return bad(source_name, *table.get("formula"),
                     "example formula does not parse: " + parsed_formula.error().what());
        }
        d.examples.push_back(std::move(e));
        return {};
      }));

  d.source = std::filesystem::path(source_name);
  return d;
}

result<domain> load_domain_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail(errc::io, "cannot read the domain file", path.string());
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return fail(errc::io, "cannot read the domain file", path.string());
  return parse_domain(text.str(), path.string());
}

result<domain> load_domain(std::string_view name_or_path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const bool looks_like_path = name_or_path.find('/') != std::string_view::npos ||
                               name_or_path.ends_with(".toml");
  if (!looks_like_path && !name_or_path.empty()) {
    const fs::path builtin = data_dir() / "domains" / (std::string(name_or_path) + ".toml");
    if (fs::is_regular_file(builtin, ec)) return load_domain_file(builtin);
    // Built-in names use underscores; accept the dashed spelling too ("clean-up").
    std::string underscored(name_or_path);
    std::replace(underscored.begin(), underscored.end(), '-', '_');
    const fs::path alt = data_dir() / "domains" / (underscored + ".toml");
    if (fs::is_regular_file(alt, ec)) return load_domain_file(alt);
  }
  const fs::path path{std::string(name_or_path)};
  if (!name_or_path.empty() && fs::is_regular_file(path, ec)) return load_domain_file(path);
  std::string known;
  for (const auto& n : builtin_domains()) known += (known.empty() ? "" : ", ") + n;
  return fail(errc::not_found,
              "no built-in domain or file by that name (built-in: " + known + ")",
              std::string(name_or_path));
}

std::vector<std::string> builtin_domains() {
  namespace fs = std::filesystem;
  std::vector<std::string> out;
  std::error_code ec;
  const fs::path dir = data_dir() / "domains";
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->path().extension() == ".toml") out.push_back(it->path().stem().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace cottl::nlp
