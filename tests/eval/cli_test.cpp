// The `cottl eval` and `cottl compare` executables, run as real processes. The kill test uses
// two hidden test hooks of `cottl eval`: --script FILE (a scripted backend answering from an
// 'instruction;formula' table) and --delay-ms N (a sleep before every translator call), so that
// a run lasts long enough to be killed with SIGKILL part-way through.

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cottl/eval/store.hpp"
#include "eval_fixture.hpp"

extern char** environ;

namespace cottl::eval {
namespace {

namespace fs = std::filesystem;
const std::string cottl_bin = COTTL_BINARY_DIR "/bin/cottl";

struct process_result {
  int status = -1;
  std::string out, err;
};

pid_t spawn(const std::vector<std::string>& args, const fs::path& out, const fs::path& err) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream b;
  b << in.rdbuf();
  return b.str();
}

struct cli : ::testing::Test {
  fs::path dir;
  void SetUp() override {
    if (!fs::exists(cottl_bin)) GTEST_SKIP() << "cottl binary not built at " << cottl_bin;
    dir = fs::temp_directory_path() /
          ("cottl_eval_cli_" + std::to_string(::getpid()) + "_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream(dir / "rooms.toml") << testing::rooms_toml;
  }
  void TearDown() override {
    if (!dir.empty()) fs::remove_all(dir);
  }

  process_result run(std::vector<std::string> args) {
    args.insert(args.begin(), cottl_bin);
    const pid_t pid = spawn(args, dir / "out.txt", dir / "err.txt");
    process_result r;
    if (pid < 0) return r;
    int status = 0;
    waitpid(pid, &status, 0);
    r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(dir / "out.txt");
    r.err = slurp(dir / "err.txt");
    return r;
  }

  // A synthetic dataset of n distinct instructions (no two share a lifted form), with wrong
  // answers at every third line and backend failures at every seventh.
  void write_synthetic(std::size_t n) {
    std::ofstream data(dir / "synthetic.txt"), script(dir / "script.txt");
    const char* rooms[] = {"red", "blue", "green"};
    for (std::size_t i = 1; i <= n; ++i) {
      const std::string room = rooms[i % 3];
      const std::string instruction = "task " + std::to_string(i) + " go to the " + room + " room";
      data << instruction << ";F " << room << "\n";
      if (i % 7 == 0) {
        script << instruction << ";!backend failure\n";
      } else {
        script << instruction << ";" << (i % 3 == 0 ? "G " : "F ") << room << "\n";
      }
      if (i == n / 2) data << "a line without separator\n";
    }
  }

  std::vector<std::string> eval_args(const fs::path& db, long long delay_ms) {
    return {"eval",     "--domain",   (dir / "rooms.toml").string(),
            "--dataset", (dir / "synthetic.txt").string(),
            "--script", (dir / "script.txt").string(),
            "--db",     db.string(),
            "--runs",   "2",
            "--jobs",   "2",
            "--delay-ms", std::to_string(delay_ms),
            "--json",   "--quiet"};
  }
};

nlohmann::json last_json_line(const std::string& out) {
  const auto trimmed = out.substr(0, out.find_last_not_of('\n') + 1);
  const auto start = trimmed.rfind('\n');
  return nlohmann::json::parse(start == std::string::npos ? trimmed : trimmed.substr(start + 1));
}

std::map<std::pair<int, std::size_t>, std::string> verdict_map(const fs::path& db) {
  auto s = store::open(db);
  std::map<std::pair<int, std::size_t>, std::string> out;
  const auto rows = s->rows();
  for (const auto& r : *rows) out[{r.run, r.line}] = r.verdict + "|" + r.prediction;
  return out;
}

TEST_F(cli, killed_with_sigkill_mid_run_then_resumed_gives_the_uninterrupted_figures) {
  constexpr std::size_t n = 240;
  write_synthetic(n);
  const auto reference = run(eval_args(dir / "whole.db", 0));
  ASSERT_EQ(reference.status, 0) << reference.err;
  const auto whole = last_json_line(reference.out);
  EXPECT_EQ(whole["total"], 2 * n);
  EXPECT_EQ(whole["malformed"], 1);

  const fs::path db = dir / "killed.db";
  const pid_t pid = spawn([&] {
    auto a = eval_args(db, 15);
    a.insert(a.begin(), cottl_bin);
    return a;
  }(), dir / "k_out.txt", dir / "k_err.txt");
  ASSERT_GT(pid, 0);
  // Wait until some rows, but not all, are committed; then kill -9.
  std::size_t rows = 0;
  for (int i = 0; i < 1000 && rows < 40; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (!fs::exists(db)) continue;
    if (auto s = store::open(db)) {
      if (auto c = s->row_count()) rows = *c;
    }
  }
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  std::size_t after_kill = 0;
  {
    auto s = store::open(db);
    ASSERT_TRUE(s);
    after_kill = *s->row_count();
  }
  EXPECT_GE(after_kill, 40u);
  EXPECT_LT(after_kill, 2 * n);

  const auto resumed = run(eval_args(db, 0));
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  const auto j = last_json_line(resumed.out);
  EXPECT_EQ(j["this_process"]["resumed"], after_kill);  // nothing done was lost...
  EXPECT_EQ(j["this_process"]["written"], 2 * n - after_kill);  // ...or recomputed
  for (const char* key : {"accuracy", "correct", "wrong", "no_answer", "total", "gold_unparseable",
                          "malformed", "mean", "stddev"}) {
    EXPECT_EQ(j[key], whole[key]) << key;
  }
  EXPECT_EQ(j["runs"], whole["runs"]);
  EXPECT_EQ(verdict_map(db), verdict_map(dir / "whole.db"));
  auto s = store::open(db);
  EXPECT_EQ(*s->row_count(), 2 * n);  // the primary key: no duplicated row
  // The figures: per run, n lines; every 7th fails, every 3rd (not 7th) is wrong.
  std::size_t fails = n / 7, wrong = n / 3 - n / 21;
  EXPECT_EQ(j["runs"][0]["no_answer"], fails);
  EXPECT_EQ(j["runs"][0]["wrong"], wrong);
  EXPECT_EQ(j["runs"][0]["correct"], n - fails - wrong);
}

TEST_F(cli, refuses_to_resume_with_another_configuration) {
  write_synthetic(12);
  ASSERT_EQ(run(eval_args(dir / "a.db", 0)).status, 0);
  std::ofstream(dir / "synthetic.txt", std::ios::app) << "go to the red room;F red\n";
  const auto again = run(eval_args(dir / "a.db", 0));
  EXPECT_EQ(again.status, 2);
  EXPECT_NE(again.err.find("cottl eval: error:"), std::string::npos) << again.err;
  EXPECT_NE(again.err.find("refusing to resume"), std::string::npos) << again.err;
  EXPECT_NE(again.err.find("dataset_hash"), std::string::npos) << again.err;
}

TEST_F(cli, small_dataset_json_report_and_compare) {
  std::ofstream(dir / "small.txt") << testing::small_dataset;
  std::ofstream(dir / "script.txt") << testing::small_script;
  const auto r = run({"eval", "--domain", (dir / "rooms.toml").string(), "--dataset",
                      (dir / "small.txt").string(), "--script", (dir / "script.txt").string(),
                      "--db", (dir / "s.db").string(), "--runs", "2", "--json", "--report",
                      (dir / "rep").string()});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = last_json_line(r.out);
  EXPECT_DOUBLE_EQ(j["accuracy"].get<double>(), 4.0 / 11.0);
  EXPECT_EQ(j["correct"], 8);
  EXPECT_EQ(j["total"], 22);
  EXPECT_EQ(j["gold_unparseable"], 1);
  EXPECT_EQ(j["malformed"], 1);
  EXPECT_EQ(j["cache_saved"], 4);
  EXPECT_EQ(j["runs"].size(), 2u);
  EXPECT_TRUE(fs::exists(dir / "rep" / "accuracy.svg"));
  EXPECT_NE(slurp(dir / "rep" / "report.md").find("| scripted | - | - | 36.4 ± 0.0 |"),
            std::string::npos);

  // The same, without the cache, into another db: identical verdicts.
  const auto nc = run({"eval", "--domain", (dir / "rooms.toml").string(), "--dataset",
                       (dir / "small.txt").string(), "--script", (dir / "script.txt").string(),
                       "--db", (dir / "n.db").string(), "--runs", "1", "--no-cache", "--json"});
  ASSERT_EQ(nc.status, 0) << nc.err;
  EXPECT_EQ(last_json_line(nc.out)["cache_saved"], 0);
  const auto same = run({"compare", (dir / "s.db:2").string(), (dir / "n.db").string()});
  EXPECT_EQ(same.status, 0) << same.out << same.err;
  EXPECT_NE(same.out.find("0 line(s) differ, 11 agree"), std::string::npos) << same.out;

  // Another script with line 5 right and line 1 failing: two lines differ.
  std::string other = testing::small_script;
  other.replace(other.find("forever;F red"), 13, "forever;G red");
  other.replace(other.find("red room;F red"), 14, "red room;!gone");
  std::ofstream(dir / "script2.txt") << other;
  ASSERT_EQ(run({"eval", "--domain", (dir / "rooms.toml").string(), "--dataset",
                 (dir / "small.txt").string(), "--script", (dir / "script2.txt").string(), "--db",
                 (dir / "o.db").string(), "--runs", "1", "--no-cache", "--quiet"})
                .status,
            0);
  const auto diff = run({"compare", (dir / "n.db").string(), (dir / "o.db").string(), "--json"});
  EXPECT_EQ(diff.status, 1);
  std::istringstream lines(diff.out);
  std::string line;
  std::vector<nlohmann::json> objects;
  while (std::getline(lines, line)) objects.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(objects.size(), 3u);
  EXPECT_EQ(objects[0]["line"], 1);
  EXPECT_EQ(objects[0]["b"]["verdict"], "no_answer");
  EXPECT_EQ(objects[1]["line"], 5);
  EXPECT_EQ(objects[1]["b"]["verdict"], "correct");
  EXPECT_EQ(objects[2]["differ"], 2);

  // The report subcommand aggregates databases into one table.
  const auto rep = run({"eval", "report", "--db", (dir / "s.db").string(), "--db",
                        (dir / "o.db").string(), "--out", (dir / "agg").string()});
  ASSERT_EQ(rep.status, 0) << rep.err;
  EXPECT_NE(rep.out.find("| Backend | Prompt style | Ablation | small |"), std::string::npos) << rep.out;
  EXPECT_TRUE(fs::exists(dir / "agg" / "results.csv"));
}

TEST_F(cli, bad_input_is_one_clear_error_line) {
  const auto missing = run({"eval", "--domain", (dir / "rooms.toml").string(), "--dataset",
                            (dir / "nope.txt").string()});
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("cottl eval: error:"), std::string::npos);
  EXPECT_NE(missing.err.find("nope.txt"), std::string::npos);
  const auto no_args = run({"eval"});
  EXPECT_EQ(no_args.status, 2);
  const auto bad_ref = run({"compare", (dir / "x.db").string(), (dir / "y.db:3").string()});
  EXPECT_EQ(bad_ref.status, 2);
  EXPECT_NE(bad_ref.err.find("cottl compare: error:"), std::string::npos);
}

}  // namespace
}  // namespace cottl::eval
