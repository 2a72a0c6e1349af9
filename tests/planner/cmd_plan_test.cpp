// `cottl plan` end to end: the built binary, its exit statuses, JSON and SVG output.

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

namespace {

struct outcome {
  int status = -1;
  std::string out;
};

outcome run(const std::string& args) {
  const std::string command = std::string(COTTL_BINARY_DIR) + "/bin/cottl plan " + args + " 2>&1";
  outcome o;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return o;
  std::array<char, 4096> buf{};
  while (std::size_t n = std::fread(buf.data(), 1, buf.size(), pipe)) o.out.append(buf.data(), n);
  const int raw = ::pclose(pipe);
  o.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return o;
}

TEST(cmd_plan, text_plan_exit_zero) {
  const outcome o = run("--map drone_plan --formula 'F (red_room & F blue_room)'");
  EXPECT_EQ(o.status, 0) << o.out;
  EXPECT_NE(o.out.find("cost 8"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("2. red_room  — fulfils F (red_room & F blue_room)"), std::string::npos)
      << o.out;
  EXPECT_NE(o.out.find("then stay forever at:\n  L1. blue_room  — fulfils F blue_room"),
            std::string::npos)
      << o.out;
}

TEST(cmd_plan, json_plan_and_no_plan) {
  const outcome yes = run("--map drone_plan --json --formula 'G F red_room & G F yellow_room'");
  ASSERT_EQ(yes.status, 0) << yes.out;
  const auto j = nlohmann::json::parse(yes.out);
  EXPECT_TRUE(j["exists"].get<bool>());
  EXPECT_EQ(j["steps"].at(0), "hall_1");
  EXPECT_DOUBLE_EQ(j["cost"].get<double>(), 5.0);
  EXPECT_GE(j["loop"].size(), 2u);

  const outcome no = run("--map drone_plan --json --formula 'G !blue_room & F green_room'");
  ASSERT_EQ(no.status, 1) << no.out;
  const auto k = nlohmann::json::parse(no.out);
  EXPECT_FALSE(k["exists"].get<bool>());
  EXPECT_TRUE(k["steps"].empty());
  EXPECT_NE(k["reason"].get<std::string>().find("blue_room"), std::string::npos);
}

TEST(cmd_plan, prefix_syntax_and_clean_up) {
  const outcome o = run("--map clean_up --syntax prefix --json --formula 'F & B F C'");
  ASSERT_EQ(o.status, 0) << o.out;
  const auto j = nlohmann::json::parse(o.out);
  EXPECT_EQ(j["steps"].at(0), "red_room");
  EXPECT_EQ(j["loop"].at(0), "green_room");
}

TEST(cmd_plan, instruction_through_the_rules_translator) {
  const outcome o = run("--map drone_plan --domain drone_plan --json --instruction "
                        "'go to the red room and then to the third floor'");
  ASSERT_EQ(o.status, 0) << o.out;
  const auto j = nlohmann::json::parse(o.out);
  EXPECT_TRUE(j["exists"].get<bool>());
  EXPECT_NE(j["formula"].get<std::string>().find("third_floor"), std::string::npos);
}

TEST(cmd_plan, errors_exit_two_with_the_place) {
  const outcome bad_map = run("--map no_such_map --formula 'F a'");
  EXPECT_EQ(bad_map.status, 2);
  EXPECT_EQ(bad_map.out.rfind("cottl plan: error: no_such_map: no built-in map", 0), 0u)
      << bad_map.out;
  const outcome bad_formula = run("--map drone_plan --formula 'F ('");
  EXPECT_EQ(bad_formula.status, 2);
  EXPECT_NE(bad_formula.out.find("--formula: column"), std::string::npos) << bad_formula.out;
  const outcome neither = run("--map drone_plan");
  EXPECT_EQ(neither.status, 2);
}

TEST(cmd_plan, writes_an_svg) {
  namespace fs = std::filesystem;
  const fs::path file = fs::temp_directory_path() / ("cottl_plan_" + std::to_string(::getpid()) + ".svg");
  // Map propositions are known names to the parser: no quotes needed around spaces.
  const outcome o =
      run("--map city_blocks --formula \"F (Fox Theatre & F Joe's Diner)\" --svg " + file.string());
  ASSERT_EQ(o.status, 0) << o.out;
  std::ifstream in(file);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("<svg "), std::string::npos);
  EXPECT_NE(text.find("Fox Theatre"), std::string::npos);
  fs::remove(file);
}

}  // namespace
