// Domain files: the shipped ones load, and every kind of bad file is reported with its
// file and line.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cottl/ltl/parse.hpp"
#include "cottl/nlp/domain.hpp"

namespace {

using cottl::nlp::load_domain;
using cottl::nlp::parse_domain;

TEST(domain, minimal_file_is_valid) {
  auto d = parse_domain(R"(name = "tiny"
syntax = "infix"
[[proposition]]
name = "a"
)",
                        "tiny.toml");
  ASSERT_TRUE(d) << d.error().what();
  EXPECT_EQ(d->name, "tiny");
  EXPECT_EQ(d->syntax, cottl::ltl::syntax::infix);
  EXPECT_EQ(d->style, cottl::ltl::notation::spot);
  ASSERT_EQ(d->propositions.size(), 1U);
  EXPECT_TRUE(d->propositions[0].phrases.empty());
  EXPECT_TRUE(d->examples.empty());
  EXPECT_EQ(d->source, "tiny.toml");
}

TEST(domain, issue_example_with_every_key) {
  auto d = parse_domain(R"toml(name = "city-blocks"
syntax = "infix"
style = "spaced"
description = "a few streets"
ignore = ["parking lot"]
[conventions]
avoid = "G ! a"
[[proposition]]
name = "Fox Theatre"
phrases = ["the fox", "fox theater"]
description = "a theatre"
[[proposition]]
name = "Joe's Diner"
implies = ["Fox Theatre"]
[[proposition]]
name = "home"
implied = "otherwise"
implied_by = ["sofa"]
[[example]]
instruction = "Visit the Fox Theatre, then Joe's Diner."
formula = "F ( Fox Theatre & F ( Joe's Diner ) )"
roles = "visit [arg0] Fox Theatre [destination]"
subgoals = ["go to the theatre", "then the diner"]
rationale = "sequence"
[example.explanation]
"then" = "F ( a & F ( b ) )"
)toml",
                        "city.toml");
  ASSERT_TRUE(d) << d.error().what();
  EXPECT_EQ(d->style, cottl::ltl::notation::spaced);
  EXPECT_EQ(d->description, "a few streets");
  EXPECT_EQ(d->convention("avoid"), "G ! a");
  EXPECT_EQ(d->convention("missing", "dflt"), "dflt");
  ASSERT_EQ(d->propositions.size(), 3U);
  EXPECT_EQ(d->propositions[0].phrases.size(), 2U);
  EXPECT_EQ(d->propositions[1].implies, std::vector<std::string>{"Fox Theatre"});
  EXPECT_EQ(d->propositions[2].implied, "otherwise");
  EXPECT_EQ(d->ignore, std::vector<std::string>{"parking lot"});
  ASSERT_EQ(d->examples.size(), 1U);
  const auto& e = d->examples[0];
  EXPECT_EQ(e.subgoals.size(), 2U);
  EXPECT_EQ(e.explanation.at("then"), "F ( a & F ( b ) )");
  EXPECT_EQ(e.rationale, "sequence");
  ASSERT_NE(d->find("Joe's Diner"), nullptr);
  EXPECT_EQ(d->find("nowhere"), nullptr);
  // The parse options read the domain's own formulas, names with spaces included.
  auto f = cottl::ltl::parse_formula(e.formula, d->parse_options());
  ASSERT_TRUE(f) << f.error().what();
}

TEST(domain, prefix_syntax_defaults_to_prefix_style) {
  auto d = parse_domain("name = \"p\"\nsyntax = \"prefix\"\n[[proposition]]\nname = \"B\"\n"
                        "[[example]]\ninstruction = \"go to b\"\nformula = \"F B\"\n",
                        "p.toml");
  ASSERT_TRUE(d) << d.error().what();
  EXPECT_EQ(d->style, cottl::ltl::notation::prefix);
  EXPECT_EQ(d->proposition_names(), std::vector<std::string>{"B"});
}

struct bad_case {
  const char* label;
  const char* text;
  const char* where;    // expected error place
  const char* message;  // a part of the expected message
};

class bad_domain : public ::testing::TestWithParam<bad_case> {};

TEST_P(bad_domain, names_file_and_line) {
  const bad_case& c = GetParam();
  auto d = parse_domain(c.text, "bad.toml");
  ASSERT_FALSE(d) << c.label;
  EXPECT_EQ(d.error().where.substr(0, std::string(c.where).size()), c.where)
      << c.label << ": " << d.error().what();
  EXPECT_NE(d.error().message.find(c.message), std::string::npos)
      << c.label << ": " << d.error().what();
}

INSTANTIATE_TEST_SUITE_P(
    errors, bad_domain,
    ::testing::Values(
        bad_case{"toml_syntax", "name = \"x\"\nsyntax = \n", "bad.toml:2", ""},
        bad_case{"no_name", "syntax = \"infix\"\n[[proposition]]\nname = \"a\"\n", "bad.toml:1",
                 "no 'name'"},
        bad_case{"no_syntax", "name = \"x\"\n[[proposition]]\nname = \"a\"\n", "bad.toml:1",
                 "no 'syntax'"},
        bad_case{"unknown_syntax", "name = \"x\"\nsyntax = \"lisp\"\n[[proposition]]\nname = \"a\"\n",
                 "bad.toml:2", "unknown syntax"},
        bad_case{"unknown_style",
                 "name = \"x\"\nsyntax = \"infix\"\nstyle = \"fancy\"\n[[proposition]]\nname = \"a\"\n",
                 "bad.toml:3", "unknown style"},
        bad_case{"proposition_without_name",
                 "name = \"x\"\nsyntax = \"infix\"\n[[proposition]]\nname = \"a\"\n[[proposition]]\n"
                 "phrases = [\"b\"]\n",
                 "bad.toml:5", "no 'name'"},
        bad_case{"duplicate_name",
                 "name = \"x\"\nsyntax = \"infix\"\n[[proposition]]\nname = \"a\"\n[[proposition]]\n"
                 "name = \"a\"\n",
                 "bad.toml:6", "duplicate proposition 'a'"},
        bad_case{"duplicate_phrase",
                 "name = \"x\"\nsyntax = \"infix\"\n[[proposition]]\nname = \"a\"\nphrases = [\"the hall\"]\n"
                 "[[proposition]]\nname = \"b\"\nphrases = [\n  \"the Hall\"]\n",
                 "bad.toml:9", "already names 'a'"},
        bad_case{"no_propositions", "name = \"x\"\nsyntax = \"infix\"\n", "bad.toml", "no [[proposition]]"},
        bad_case{"unknown_key",
                 "name = \"x\"\nsyntax = \"infix\"\n[[proposition]]\nname = \"a\"\nphrase = [\"b\"]\n",
                 "bad.toml:5", "unknown key 'phrase'"},
        bad_case{"phrases_not_strings",
                 "name = \"x\"\nsyntax = \"infix\"\n[[proposition]]\nname = \"a\"\nphrases = [1]\n",
                 "bad.toml:5", "only strings"},
        bad_case{"bad_phrase_pattern",
                 "name = \"x\"\nsyntax = \"infix\"\n[[proposition]]\nname = \"a\"\nphrases = [\"ok\", \"... a\"]\n",
                 "bad.toml:5", "'...' needs words before it"},
        bad_case{"bad_implied",
                 "name = \"x\"\nsyntax = \"infix\"\n[[proposition]]\nname = \"a\"\nimplied = \"often\"\n",
                 "bad.toml:5", "unknown 'implied'"},
        bad_case{"implies_unknown",
                 "name = \"x\"\nsyntax = \"infix\"\n[[proposition]]\nname = \"a\"\nimplies = [\"zz\"]\n",
                 "bad.toml:5", "no other proposition"},
        bad_case{"example_formula_does_not_parse",
                 "name = \"x\"\nsyntax = \"infix\"\n[[proposition]]\nname = \"a\"\n[[example]]\n"
                 "instruction = \"go\"\nformula = \"F ( a &\"\n",
                 "bad.toml:7", "does not parse"},
        bad_case{"example_without_formula",
                 "name = \"x\"\nsyntax = \"infix\"\n[[proposition]]\nname = \"a\"\n[[example]]\n"
                 "instruction = \"go\"\n",
                 "bad.toml:5", "no 'formula'"},
        bad_case{"conventions_not_strings",
                 "name = \"x\"\nsyntax = \"infix\"\n[conventions]\nk = 3\n[[proposition]]\nname = \"a\"\n",
                 "bad.toml:4", "must be a string"},
        bad_case{"name_with_parenthesis",
                 "name = \"x\"\nsyntax = \"infix\"\n[[proposition]]\nname = \"a(b)\"\n",
                 "bad.toml:4", "cannot hold"}),
    [](const auto& info) { return std::string(info.param.label); });

TEST(domain, builtin_domains_load_and_examples_parse) {
  const auto names = cottl::nlp::builtin_domains();
  for (const char* want : {"clean_up", "drone_plan", "pick_and_place", "city_blocks"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), want), names.end()) << want;
  }
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  for (const auto& name : names) {
    auto d = load_domain(name);
    ASSERT_TRUE(d) << name << ": " << d.error().what();
    EXPECT_FALSE(d->propositions.empty());
    for (const auto& e : d->examples) {
      EXPECT_TRUE(cottl::ltl::parse_formula(e.formula, d->parse_options())) << e.formula;
    }
  }
}

TEST(domain, builtin_propositions_match_the_datasets) {
  auto drone = load_domain("drone_plan");
  ASSERT_TRUE(drone);
  EXPECT_EQ(drone->propositions.size(), 12U);
  EXPECT_EQ(drone->syntax, cottl::ltl::syntax::infix);
  EXPECT_EQ(drone->style, cottl::ltl::notation::spaced);
  auto clean = load_domain("clean_up");
  ASSERT_TRUE(clean);
  EXPECT_EQ(clean->proposition_names(), (std::vector<std::string>{"B", "C", "R", "Y", "X", "Z"}));
  EXPECT_EQ(clean->syntax, cottl::ltl::syntax::prefix);
  auto pick = load_domain("pick-and-place");  // the dashed spelling finds the same file
  ASSERT_TRUE(pick) << pick.error().what();
  EXPECT_EQ(pick->proposition_names(), (std::vector<std::string>{"S", "A", "R", "B", "C", "Y"}));
}

TEST(domain, load_by_path_and_errors) {
  const auto dir = std::filesystem::temp_directory_path() / "cottl_domain_test";
  std::filesystem::create_directories(dir);
  const auto good = dir / "mine.toml";
  std::ofstream(good) << "name = \"mine\"\nsyntax = \"prefix\"\n[[proposition]]\nname = \"K\"\n";
  auto d = load_domain(good.string());
  ASSERT_TRUE(d) << d.error().what();
  EXPECT_EQ(d->name, "mine");
  EXPECT_EQ(d->source, good);

  const auto bad = dir / "bad.toml";
  std::ofstream(bad) << "name = \"bad\"\nsyntax = \"prefix\"\n\n[[proposition]]\nphrases = []\n";
  auto e = load_domain(bad.string());
  ASSERT_FALSE(e);
  EXPECT_EQ(e.error().where.rfind(bad.string() + ":4", 0), 0U) << e.error().what();

  auto missing = load_domain("no_such_domain");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().code, cottl::errc::not_found);
  EXPECT_NE(missing.error().message.find("drone_plan"), std::string::npos);
  auto missing_file = load_domain("/nonexistent/dir/x.toml");
  ASSERT_FALSE(missing_file);
  EXPECT_EQ(missing_file.error().where, "/nonexistent/dir/x.toml");
  std::filesystem::remove_all(dir);
}

}  // namespace
