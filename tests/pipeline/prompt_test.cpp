// The prompt renderer: golden files for every style of every built-in domain (regenerate with
// COTTL_UPDATE_GOLDEN=1), and the properties each style must have.

#include "cottl/pipeline/prompt.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "pipeline/test_domain.hpp"

namespace cottl::pipeline {
namespace {

const std::filesystem::path golden_dir = std::filesystem::path(COTTL_SOURCE_DIR) / "tests/golden/prompts";

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string flatten(const std::vector<llm::message>& m) {
  std::string s;
  for (const auto& x : m) s += "=== " + x.role + "\n" + x.content + (x.content.ends_with('\n') ? "" : "\n");
  return s;
}

struct variant {
  const char* file_suffix;
  prompt_options options;
};

const variant variants[] = {
    {"cot-tl", {.style = prompt_style::cot_tl, .srl = true}},
    {"cot-tl-no-srl", {.style = prompt_style::cot_tl, .srl = false}},
    {"classical-cot", {.style = prompt_style::classical_cot, .srl = true}},
    {"io", {.style = prompt_style::io, .srl = true}},
};

TEST(PromptGolden, BuiltInDomains) {
  const bool update = std::getenv("COTTL_UPDATE_GOLDEN") != nullptr;
  // A fixed query with fixed roles, so that the files depend on the renderer and the examples only.
  const char* query = "go to the place named in the roles";
  const char* roles = "go [arg0] to the place [destination] named in the roles";
  for (const char* name : {"drone_plan", "clean_up", "pick_and_place"}) {
    auto d = nlp::load_domain(name);
    ASSERT_TRUE(d) << d.error().what();
    for (const variant& v : variants) {
      const std::string text = flatten(render_prompt(*d, query, roles, v.options));
      const auto file = golden_dir / (std::string(name) + "." + v.file_suffix + ".txt");
      if (update) {
        std::filesystem::create_directories(golden_dir);
        std::ofstream(file, std::ios::binary) << text;
        continue;
      }
      ASSERT_TRUE(std::filesystem::exists(file)) << file << " missing; run with COTTL_UPDATE_GOLDEN=1";
      EXPECT_EQ(text, slurp(file)) << file << " differs; if intended, rerun with COTTL_UPDATE_GOLDEN=1";
    }
  }
}

TEST(Prompt, StylesShowTheirReasoningFieldsOnly) {
  const auto d = testing::rooms_domain();
  const auto cot = render_query(d, "go to the blue room", "go [arg0] to the blue room [destination]", {});
  EXPECT_NE(cot.find("Roles: visit [arg0] the red room [destination]"), std::string::npos);
  EXPECT_NE(cot.find("Reasoning:\n1. first the red room\n2. then the blue room\n"), std::string::npos);
  EXPECT_NE(cot.find("Explanation: {\"red room\": \"red_room\", \"then\": \"sequence\"}"), std::string::npos);
  EXPECT_EQ(cot.find("Rationale:"), std::string::npos);
  // The query comes last, with its roles, and no answer.
  EXPECT_TRUE(cot.ends_with("Instruction: go to the blue room\nRoles: go [arg0] to the blue room [destination]\n"));

  const auto no_srl = render_query(d, "go to the blue room", "go [arg0] to the blue room [destination]",
                                   {.style = prompt_style::cot_tl, .srl = false});
  EXPECT_EQ(no_srl.find("Roles:"), std::string::npos);
  EXPECT_NE(no_srl.find("Reasoning:"), std::string::npos);

  const auto classical = render_query(d, "q", "r", {.style = prompt_style::classical_cot});
  EXPECT_NE(classical.find("Rationale: Two rooms in order.\n"), std::string::npos);
  EXPECT_EQ(classical.find("Reasoning:"), std::string::npos);
  EXPECT_EQ(classical.find("Roles:"), std::string::npos);

  const auto io = render_query(d, "q", "r", {.style = prompt_style::io});
  EXPECT_EQ(io.find("Rationale:"), std::string::npos);
  EXPECT_EQ(io.find("Reasoning:"), std::string::npos);
  EXPECT_NE(io.find("Instruction: avoid the green room until the blue room\n"
                    "Final formula: ! ( green_room ) U ( blue_room )\nFINISH\n"),
            std::string::npos);
}

TEST(Prompt, EveryExampleEndsWithFinish) {
  const auto d = testing::rooms_domain();
  for (const variant& v : variants)
    for (const auto& e : d.examples) EXPECT_TRUE(render_example(e, v.options).ends_with("\nFINISH\n"));
}

TEST(Prompt, HeaderListsPropositionsAndOperatorsOfTheSyntax) {
  const auto rooms = render_header(testing::rooms_domain(), {});
  EXPECT_NE(rooms.find("red_room"), std::string::npos);
  EXPECT_NE(rooms.find("infix"), std::string::npos);
  EXPECT_NE(rooms.find("  U  until"), std::string::npos);
  EXPECT_NE(rooms.find("( )"), std::string::npos);
  EXPECT_NE(rooms.find("FINISH"), std::string::npos);
  const auto letters = testing::letters_domain();
  const auto ops = allowed_operators(letters);
  for (const auto& [token, meaning] : ops) EXPECT_NE(token, "R") << "R is a proposition here";
  EXPECT_NE(render_header(letters, {}).find("prefix (Polish)"), std::string::npos);
}

TEST(Prompt, RetryCarriesTheCheckersMessage) {
  const std::vector<llm::message> original = {{"system", "h"}, {"user", "q"}};
  const auto m = render_retry(original, "Final formula: F kitchen", "uses an unknown proposition: kitchen");
  ASSERT_EQ(m.size(), 4u);
  EXPECT_EQ(m[0], original[0]);
  EXPECT_EQ(m[1], original[1]);
  EXPECT_EQ(m[2].role, "assistant");
  EXPECT_EQ(m[2].content, "Final formula: F kitchen");
  EXPECT_EQ(m[3].role, "user");
  EXPECT_NE(m[3].content.find("uses an unknown proposition: kitchen"), std::string::npos);
}

TEST(Prompt, StyleNames) {
  for (auto s : {prompt_style::cot_tl, prompt_style::classical_cot, prompt_style::io}) {
    auto back = prompt_style_from_string(to_string(s));
    ASSERT_TRUE(back);
    EXPECT_EQ(*back, s);
  }
  EXPECT_FALSE(prompt_style_from_string("zero-shot"));
}

}  // namespace
}  // namespace cottl::pipeline
