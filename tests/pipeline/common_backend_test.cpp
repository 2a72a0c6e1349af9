// The CLI glue of tools/cottl/common_backend.cpp: options as the command line gives them, and
// make_translator for each backend (the openai one against a loopback server, then replayed).

#include "common_backend.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "llm/fake_server.hpp"
#include "pipeline/test_domain.hpp"

namespace cottl::cli {
namespace {

using cottl::testing::completion_body;
using cottl::testing::fake_server;
using cottl::testing::reply;

backend_options parse_args(std::vector<std::string> args) {
  backend_options o;
  CLI::App app;
  add_backend_options(app, o);
  std::reverse(args.begin(), args.end());
  app.parse(args);
  return o;
}

TEST(CommonBackend, DefaultsAreThePapers) {
  const auto o = parse_args({});
  EXPECT_EQ(o.backend, "rules");
  EXPECT_EQ(o.samples, 3);
  EXPECT_EQ(o.prompt_style, "cot-tl");
  EXPECT_DOUBLE_EQ(o.temperature, 0.2);
  EXPECT_EQ(o.max_tokens, 400);
  EXPECT_EQ(o.api_key_env, "OPENAI_API_KEY");
}

TEST(CommonBackend, ParsesEveryOption) {
  const auto o = parse_args({"--backend", "openai", "--model", "m", "--base-url", "http://h/v1",
                             "--api-key-env", "K", "--samples", "5", "--prompt-style", "io",
                             "--no-srl", "--no-check", "--strict", "--record", "r.jsonl",
                             "--temperature", "0.7", "--max-tokens", "99", "--seed", "3",
                             "--timeout", "2.5", "--max-in-flight", "8"});
  EXPECT_EQ(o.backend, "openai");
  EXPECT_EQ(o.model, "m");
  EXPECT_EQ(o.base_url, "http://h/v1");
  EXPECT_EQ(o.api_key_env, "K");
  EXPECT_EQ(o.samples, 5);
  EXPECT_EQ(o.prompt_style, "io");
  EXPECT_TRUE(o.no_srl && o.no_check && o.strict);
  EXPECT_EQ(o.record, "r.jsonl");
  EXPECT_DOUBLE_EQ(o.temperature, 0.7);
  EXPECT_EQ(o.max_tokens, 99);
  EXPECT_EQ(o.seed, 3);
  EXPECT_DOUBLE_EQ(o.timeout_s, 2.5);
  EXPECT_EQ(o.max_in_flight, 8);
  EXPECT_THROW(parse_args({"--backend", "gpt"}), CLI::ValidationError);
  EXPECT_THROW(parse_args({"--prompt-style", "zero-shot"}), CLI::ValidationError);
  EXPECT_THROW(parse_args({"--api-key", "sk-x"}), CLI::ExtrasError);  // no such option, by design
}

TEST(CommonBackend, ErrorsNameTheOption) {
  const auto d = cottl::testing::rooms_domain();
  auto r = make_translator({.backend = "openai"}, d);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().where, "--model");
  r = make_translator({.backend = "replay"}, d);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().where, "--replay");
  r = make_translator({.backend = "replay", .replay = "/nonexistent/cottl.jsonl"}, d);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, errc::io);
}

TEST(CommonBackend, OpenAiRecordedThenReplayed) {
  const auto file = std::filesystem::temp_directory_path() /
                    ("cottl_common_backend_" + std::to_string(::getpid()) + ".jsonl");
  std::filesystem::remove(file);
  const auto d = cottl::testing::rooms_domain();
  setenv("COTTL_TEST_CB_KEY", "sk-cb-secret-99", 1);
  std::string live_text;
  {
    fake_server server({reply{.body = completion_body({"Final formula: F ( red_room )",
                                                       "Final formula: F red_room",
                                                       "Final formula: F ( blue_room )"})}});
    backend_options o{.backend = "openai", .model = "m", .base_url = server.base_url(),
                      .api_key_env = "COTTL_TEST_CB_KEY", .record = file.string()};
    auto t = make_translator(o, d);
    ASSERT_TRUE(t) << t.error().what();
    EXPECT_EQ((*t)->name(), "openai");
    const auto r = (*t)->translate("go to the red room");
    ASSERT_FALSE(r.failure) << r.failure->what();
    EXPECT_EQ(r.text, "F ( red_room )");
    EXPECT_DOUBLE_EQ(r.confidence, 2.0 / 3.0);
    live_text = r.text;
    EXPECT_EQ(server.requests().at(0).body["n"], 3);
  }  // the translator is gone: the recording is complete
  std::stringstream ss;
  ss << std::ifstream(file).rdbuf();
  EXPECT_EQ(ss.str().find("sk-cb-secret-99"), std::string::npos);
  auto t = make_translator({.backend = "replay", .replay = file.string()}, d);  // model as recorded
  ASSERT_TRUE(t) << t.error().what();
  const auto r = (*t)->translate("go to the red room");
  ASSERT_FALSE(r.failure) << r.failure->what();
  EXPECT_EQ(r.text, live_text);
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace cottl::cli
