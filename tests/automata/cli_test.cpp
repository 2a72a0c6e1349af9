// The equiv, check and automaton subcommands, run as the built binary.

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <string>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

namespace {

struct outcome {
  int status = -1;
  std::string out;
};

outcome run(const std::string& args) {
  const std::string cmd = std::string(COTTL_BINARY_DIR) + "/bin/cottl " + args + " 2>/dev/null";
  outcome o;
  if (FILE* p = ::popen(cmd.c_str(), "r")) {
    std::array<char, 4096> buf{};
    for (std::size_t n; (n = std::fread(buf.data(), 1, buf.size(), p)) > 0;) o.out.append(buf.data(), n);
    const int st = ::pclose(p);
    o.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  }
  return o;
}

TEST(Cli, EquivExitStatusAndJson) {
  EXPECT_EQ(run("equiv 'a U b' 'b | (a & X(a U b))'").status, 0);
  const outcome no = run("equiv 'F(a & F b)' 'F a & F b' --json");
  EXPECT_EQ(no.status, 1);
  const auto j = nlohmann::json::parse(no.out);
  EXPECT_FALSE(j["equivalent"].get<bool>());
  EXPECT_EQ(j["holds_on"], "right");
  EXPECT_TRUE(j["witness"].contains("loop"));
  EXPECT_EQ(run("equiv 'a U' b").status, 2);
  EXPECT_EQ(run("equiv 'F & B F C' '& F B F C' --syntax prefix --aps B,C,R").status, 1);
}

TEST(Cli, EquivFileOfPairs) {
  const std::string path = std::string(COTTL_BINARY_DIR) + "/automata_cli_pairs.tsv";
  {
    std::ofstream f(path);
    f << "G a\t!F !a\n\nF a\tG a\nno tab here\n";
  }
  const outcome o = run("equiv -F " + path + " --json");
  EXPECT_EQ(o.status, 2);  // one line is malformed
  std::size_t lines = 0;
  for (std::size_t at = 0; (at = o.out.find('\n', at)) != std::string::npos; ++at) ++lines;
  EXPECT_EQ(lines, 3u);
  EXPECT_NE(o.out.find("\"equivalent\":true"), std::string::npos);
  EXPECT_NE(o.out.find("\"equivalent\":false"), std::string::npos);
}

TEST(Cli, CheckAndAutomaton) {
  const outcome c = run("check 'G(a -> F b) & c' --aps a,b --json");
  EXPECT_EQ(c.status, 1);  // c is unknown
  const auto j = nlohmann::json::parse(c.out);
  EXPECT_EQ(j["unknown"], nlohmann::json::array({"c"}));
  EXPECT_TRUE(j["satisfiable"].get<bool>());
  EXPECT_FALSE(j["valid"].get<bool>());
  EXPECT_EQ(run("check 'F a & G !a'").status, 1);
  EXPECT_EQ(run("check 'G a | F !a'").status, 0);
  const outcome h = run("automaton 'G F a & G F b' --hoa");
  EXPECT_EQ(h.status, 0);
  EXPECT_EQ(h.out.rfind("HOA: v1", 0), 0u);
  EXPECT_NE(h.out.find("Acceptance: 2 Inf(0)&Inf(1)"), std::string::npos);
  const outcome d = run("automaton 'a U b' --dot");
  EXPECT_EQ(d.out.rfind("digraph", 0), 0u);
}

}  // namespace
