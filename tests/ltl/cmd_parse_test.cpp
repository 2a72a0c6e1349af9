// The `cottl parse` subcommand, run as the built binary.

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace {

struct run_result {
  int status = -1;
  std::string out;
};

// Runs `cottl parse ARGS` with stderr discarded (or merged when `merge_stderr`).
run_result cottl_parse(const std::string& args, bool merge_stderr = false) {
  const std::string cmd = std::string(COTTL_BINARY_DIR) + "/bin/cottl parse " + args +
                          (merge_stderr ? " 2>&1" : " 2>/dev/null");
  run_result r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::filesystem::path temp_file(const std::string& name, const std::string& content) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("cottl_parse_test_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

TEST(CmdParse, PrintsInEveryStyle) {
  EXPECT_EQ(cottl_parse("'G F a'").out, "GFa\n");
  EXPECT_EQ(cottl_parse("--to spaced 'F(a & F b)'").out, "F ( a & F ( b ) )\n");
  EXPECT_EQ(cottl_parse("--syntax prefix --aps B,C,R,Y,X,Z --to prefix 'F & R F X'").out,
            "F & R F X\n");
  EXPECT_EQ(cottl_parse("--syntax prefix --aps B,C,R,Y,X,Z 'F & R F X'").out, "F(R & FX)\n");
  EXPECT_EQ(cottl_parse("--syntax prefix 'F & B F C'").out, "F(B & FC)\n");
  EXPECT_EQ(cottl_parse("--aps \"Fox Theatre,Joe's Diner\" \"Fox Theatre U Joe's Diner\"").out,
            "\"Fox Theatre\" U \"Joe's Diner\"\n");
  EXPECT_EQ(cottl_parse("--to utf8 'G(a -> F b)'").out, "\u25A1(a \u2192 \u25C7b)\n");
  EXPECT_EQ(cottl_parse("'a U'").status, 2);
  EXPECT_EQ(cottl_parse("'a U'", true).out, "cottl parse: error: column 3: operator 'U' is missing its operand\n");
  EXPECT_EQ(cottl_parse("--to dot a").status, 2);
  EXPECT_EQ(cottl_parse("").status, 2);
}

TEST(CmdParse, FileWithJsonOneObjectPerLine) {
  const auto path = temp_file("json.txt", "F a\n\na &\n(b\xff\n--> x\n");
  const run_result r = cottl_parse("--json -F " + path.string());
  EXPECT_EQ(r.status, 2);
  std::istringstream in(r.out);
  std::string line;
  std::vector<nlohmann::json> objects;
  while (std::getline(in, line)) objects.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(objects.size(), 4u);
  EXPECT_EQ(objects[0]["ok"], true);
  EXPECT_EQ(objects[0]["formula"], "Fa");
  EXPECT_EQ(objects[0]["input"], "F a");
  EXPECT_EQ(objects[0]["line"], 1);
  EXPECT_EQ(objects[1]["ok"], false);
  EXPECT_EQ(objects[1]["column"], 3);
  EXPECT_EQ(objects[1]["line"], 3);
  EXPECT_EQ(objects[2]["ok"], false);
  EXPECT_EQ(objects[2]["column"], 3);
  EXPECT_EQ(objects[2]["input"], "(b\\xFF");  // non-UTF-8 echoed printable
  EXPECT_NE(objects[2]["error"].get<std::string>().find("UTF-8"), std::string::npos);
  EXPECT_EQ(objects[3]["ok"], false);
  std::filesystem::remove(path);
}

TEST(CmdParse, FileErrorsNameTheLineAndColumn) {
  const auto path = temp_file("plain.txt", "x;F & B F C\ny;F & B\n");
  const run_result r = cottl_parse("--gold --syntax auto -F " + path.string(), true);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("F(B & FC)\n"), std::string::npos);
  EXPECT_NE(r.out.find(path.string() + ":2:"), std::string::npos) << r.out;
  const run_result missing = cottl_parse("-F /nonexistent/formulas.txt", true);
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.out.find("cottl parse: error: /nonexistent/formulas.txt"), std::string::npos);
  std::filesystem::remove(path);
}

}  // namespace
