// Recording exchanges and replaying them: the replay reproduces the recorded run exactly, the
// file is never partial, and the API key never reaches it.

#include "cottl/llm/replay.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cottl/llm/openai.hpp"
#include "llm/fake_server.hpp"

namespace cottl::llm {
namespace {

using testing::completion_body;
using testing::fake_server;
using testing::reply;

constexpr const char* key_value = "sk-replay-secret-0815";

std::filesystem::path temp_file(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() /
             ("cottl_llm_replay_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

request ask(std::string text, int n = 1) {
  request r;
  r.model = "m";
  r.messages = {{"user", std::move(text)}};
  r.params.n = n;
  return r;
}

TEST(RequestHash, DependsOnEveryField) {
  const auto base = request_hash(ask("a"));
  EXPECT_EQ(base.size(), 32u);
  EXPECT_EQ(base, request_hash(ask("a")));
  EXPECT_NE(base, request_hash(ask("b")));
  EXPECT_NE(base, request_hash(ask("a", 2)));
  auto r = ask("a");
  r.params.temperature = 0.7;
  EXPECT_NE(base, request_hash(r));
  r = ask("a");
  r.model = "other";
  EXPECT_NE(base, request_hash(r));
}

TEST(Replay, ReproducesARecordedRunExactly) {
  setenv("COTTL_TEST_REPLAY_KEY", key_value, 1);
  const auto file = temp_file("run.jsonl");
  std::filesystem::remove(file);
  std::vector<response> live;
  {
    fake_server server([](const testing::received& r, std::size_t i) {
      const int n = r.body["n"].get<int>();
      std::vector<std::string> c;
      for (int k = 0; k < n; ++k) c.push_back("answer " + std::to_string(i) + "." + std::to_string(k));
      return reply{.body = completion_body(c, 20 + static_cast<int>(i), 3)};
    });
    http_options opt;
    opt.base_url = server.base_url();
    opt.api_key_env = "COTTL_TEST_REPLAY_KEY";
    auto http = make_openai_backend(opt);
    ASSERT_TRUE(http);
    auto rec = make_recording_backend(std::move(*http), file);
    ASSERT_TRUE(rec) << rec.error().what();
    EXPECT_EQ((*rec)->name(), "openai");
    for (const auto& r : {ask("first", 3), ask("second"), ask("first", 3)}) {
      auto got = (*rec)->complete(r);
      ASSERT_TRUE(got) << got.error().what();
      live.push_back(*got);
    }
    EXPECT_FALSE(std::filesystem::exists(file));  // still partial, under another name
    ASSERT_TRUE(finish_recording(**rec));
  }
  ASSERT_TRUE(std::filesystem::exists(file));
  EXPECT_FALSE(std::filesystem::exists(file.string() + ".partial"));
  const std::string text = slurp(file);
  EXPECT_EQ(text.find(key_value), std::string::npos);
  EXPECT_EQ(text.find("Bearer"), std::string::npos);

  auto replay = make_replay_backend(file);
  ASSERT_TRUE(replay) << replay.error().what();
  EXPECT_EQ((*replay)->name(), "replay");
  std::vector<response> again;
  for (const auto& r : {ask("first", 3), ask("second"), ask("first", 3)}) {
    auto got = (*replay)->complete(r);
    ASSERT_TRUE(got) << got.error().what();
    again.push_back(*got);
  }
  ASSERT_EQ(again.size(), live.size());
  for (std::size_t i = 0; i < live.size(); ++i)
    EXPECT_EQ(response_to_json(again[i]).dump(), response_to_json(live[i]).dump()) << i;
  // The identical request was recorded twice, with different answers, replayed in order.
  EXPECT_EQ(again[0].choices[0].text, "answer 0.0");
  EXPECT_EQ(again[2].choices[0].text, "answer 2.0");
  // Asked a third time: not in the recording.
  auto extra = (*replay)->complete(ask("first", 3));
  ASSERT_FALSE(extra);
  EXPECT_EQ(extra.error().code, errc::not_found);
  auto unknown = (*replay)->complete(ask("never asked"));
  ASSERT_FALSE(unknown);
  EXPECT_NE(unknown.error().message.find(request_hash(ask("never asked"))), std::string::npos);
}

TEST(Replay, FailedExchangesAreNotRecorded) {
  const auto file = temp_file("failed.jsonl");
  std::filesystem::remove(file);
  fake_server server({reply{.status = 400, .body = "bad"}, reply{.body = completion_body({"ok"})}});
  http_options opt;
  opt.base_url = server.base_url();
  opt.api_key_env = "";
  auto http = make_openai_backend(opt);
  ASSERT_TRUE(http);
  {
    auto rec = make_recording_backend(std::move(*http), file);
    ASSERT_TRUE(rec);
    EXPECT_FALSE((*rec)->complete(ask("x")));
    EXPECT_TRUE((*rec)->complete(ask("y")));
  }  // the destructor finishes the recording
  std::ifstream in(file);
  std::string line;
  int lines = 0;
  while (std::getline(in, line)) {
    ++lines;
    EXPECT_EQ(nlohmann::json::parse(line)["hash"], request_hash(ask("y")));
  }
  EXPECT_EQ(lines, 1);
}

TEST(Replay, RecordingIntoAMissingFolderIsAnIoError) {
  auto inner = make_replay_backend(temp_file("does-not-matter.jsonl"));
  EXPECT_FALSE(inner);  // no such file
  EXPECT_EQ(inner.error().code, errc::io);
  std::ofstream(temp_file("empty.jsonl")).close();
  auto ok = make_replay_backend(temp_file("empty.jsonl"));
  ASSERT_TRUE(ok);
  auto rec = make_recording_backend(std::move(*ok), "/nonexistent-dir-cottl/x.jsonl");
  ASSERT_FALSE(rec);
  EXPECT_EQ(rec.error().code, errc::io);
}

TEST(Replay, BadLinesNameFileAndLine) {
  const auto file = temp_file("bad.jsonl");
  {
    std::ofstream out(file);
    out << R"({"hash":"00","response":{"choices":[{"text":"a"}]}})" << "\n\n"
        << R"({"hash":"01","response":{"choices":[{"nope":1}]}})" << "\n";
  }
  auto r = make_replay_backend(file);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, errc::parse);
  EXPECT_EQ(r.error().where, file.string() + ":3");
  {
    std::ofstream out(file);
    out << "not json\n";
  }
  r = make_replay_backend(file);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().where, file.string() + ":1");
}

}  // namespace
}  // namespace cottl::llm
