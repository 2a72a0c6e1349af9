#include "cottl/rules/conventions.hpp"

#include <algorithm>

#include "cottl/base/text.hpp"
#include "cottl/ltl/parse.hpp"
#include "cottl/ltl/rewrite.hpp"

namespace cottl::rules {

const char* to_string(avoid_reading a) noexcept {
  switch (a) {
    case avoid_reading::always: return "always";
    case avoid_reading::at_goal: return "at_goal";
    case avoid_reading::until: return "until";
  }
  return "?";
}

namespace {

std::string where(const nlp::domain& d, std::string_view key) {
  std::string w = d.source.empty() ? d.name : d.source.string();
  return w + ": [conventions] " + std::string(key);
}

result<bool> read_bool(const nlp::domain& d, std::string_view key, const std::string& value) {
  if (value == "true" || value == "yes") return true;
  if (value == "false" || value == "no") return false;
  return fail(errc::invalid_input, "expected \"true\" or \"false\", got \"" + value + "\"",
              where(d, key));
}

}  // namespace

result<conventions> read_conventions(const nlp::domain& d) {
  conventions c;
  static const char* known[] = {"avoid", "avoid_route", "source", "regions", "ordered_and", "path_and", "task_template",
                                "task_slot", "task_default"};
  for (const auto& [key, value] : d.conventions) {
    if (std::none_of(std::begin(known), std::end(known),
                     [&key](const char* k) { return key == k; })) {
      return fail(errc::invalid_input,
                  "unknown convention (known: avoid, avoid_route, source, regions, ordered_and, path_and, "
                  "task_template, task_slot, task_default)",
                  where(d, key));
    }
  }
  auto get = [&d](std::string_view key) -> const std::string* {
    auto it = d.conventions.find(std::string(key));
    return it == d.conventions.end() ? nullptr : &it->second;
  };
  for (const char* key : {"avoid", "avoid_route"}) {
    const std::string* v = get(key);
    if (v == nullptr) continue;
    avoid_reading a = avoid_reading::always;
    if (*v == "always") {
      a = avoid_reading::always;
    } else if (*v == "at_goal") {
      a = avoid_reading::at_goal;
    } else if (*v == "until") {
      a = avoid_reading::until;
    } else {
      return fail(errc::invalid_input,
                  "expected \"always\", \"at_goal\" or \"until\", got \"" + *v + "\"",
                  where(d, key));
    }
    if (std::string_view(key) == "avoid") {
      c.avoid = a;
      c.avoid_origin = "domain";
    } else {
      c.avoid_route = a;
      c.avoid_route_origin = "domain";
    }
  }
  if (const std::string* v = get("ordered_and")) {
    COTTL_ASSIGN_OR_RETURN(c.ordered_and, read_bool(d, "ordered_and", *v));
    c.ordered_and_origin = "domain";
  }
  if (const std::string* v = get("path_and")) {
    if (*v != "all" && *v != "either") {
      return fail(errc::invalid_input, "expected \"all\" or \"either\", got \"" + *v + "\"",
                  where(d, "path_and"));
    }
    c.path_and_either = *v == "either";
  }
  if (const std::string* v = get("task_slot")) c.task_slot = *v;
  const std::vector<std::string> names = d.proposition_names();
  if (const std::string* v = get("source")) {
    if (*v != "visit" && *v != "ignore") {
      return fail(errc::invalid_input, "expected \"visit\" or \"ignore\", got \"" + *v + "\"",
                  where(d, "source"));
    }
    c.source_visited = *v == "visit";
  }
  if (const std::string* v = get("regions")) {
    for (std::string_view w : split(*v, ' ')) {
      if (w.empty()) continue;
      if (std::find(names.begin(), names.end(), w) == names.end()) {
        return fail(errc::invalid_input,
                    "\"" + std::string(w) + "\" is not a proposition of the domain",
                    where(d, "regions"));
      }
      c.regions.emplace_back(w);
    }
  }
  if (const std::string* v = get("task_default")) {
    if (std::find(names.begin(), names.end(), *v) == names.end()) {
      return fail(errc::invalid_input, "\"" + *v + "\" is not a proposition of the domain",
                  where(d, "task_default"));
    }
    c.task_default = *v;
  }
  if (const std::string* v = get("task_template")) {
    ltl::parse_options options = d.parse_options();
    options.propositions.push_back(c.task_slot);
    auto parsed = ltl::parse_formula(*v, options);
    if (!parsed) {
      return fail(errc::invalid_input, "the template does not parse: " + parsed.error().what(),
                  where(d, "task_template"));
    }
    const auto aps = ltl::atomic_propositions(*parsed);
    if (std::find(aps.begin(), aps.end(), c.task_slot) == aps.end()) {
      return fail(errc::invalid_input,
                  "the template does not contain the slot \"" + c.task_slot + "\"",
                  where(d, "task_template"));
    }
    for (const std::string& ap : aps) {
      if (ap != c.task_slot && std::find(names.begin(), names.end(), ap) == names.end()) {
        return fail(errc::invalid_input, "the template uses \"" + ap +
                                             "\", which is not a proposition of the domain",
                    where(d, "task_template"));
      }
    }
    c.task_template = *parsed;
  }
  return c;
}

}  // namespace cottl::rules
