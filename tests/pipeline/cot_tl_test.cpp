// The pipeline end to end against a loopback OpenAI-compatible server: the first request, the
// re-prompts with the checker's message (Algorithm 1), the vote, and replay of a recorded run.

#include "cottl/pipeline/cot_tl.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cottl/llm/openai.hpp"
#include "cottl/llm/replay.hpp"
#include "llm/fake_server.hpp"
#include "pipeline/test_domain.hpp"

namespace cottl::pipeline {
namespace {

using cottl::testing::completion_body;
using cottl::testing::fake_server;
using cottl::testing::received;
using cottl::testing::reply;

constexpr const char* key_value = "sk-pipeline-secret-1234";

std::shared_ptr<const llm::backend> http_backend(const fake_server& s) {
  setenv("COTTL_TEST_PIPELINE_KEY", key_value, 1);
  llm::http_options o;
  o.base_url = s.base_url();
  o.api_key_env = "COTTL_TEST_PIPELINE_KEY";
  o.max_retries = 0;
  auto b = llm::make_openai_backend(o);
  EXPECT_TRUE(b);
  return std::shared_ptr<const llm::backend>(std::move(*b));
}

pipeline_options options(int samples = 3) {
  pipeline_options o;
  o.model = "test-model";
  o.samples = samples;
  return o;
}

std::string last_user(const received& r) {
  const auto& m = r.body["messages"];
  return m.back()["content"].get<std::string>();
}

/// First request: three answers, two of them broken; re-prompts are answered by what the
/// checker complained about.
reply script(const received& r, std::size_t) {
  if (r.body["messages"].size() == 2) {  // a first request, not a re-prompt
    return reply{.body = completion_body(
                     {"Reasoning: red first, blue after.\nFinal formula: F ( red_room & F ( blue_room ) )",
                      "Final formula: F ( red_room & ",  // unparseable
                      "So the answer is F ( kitchen )"},  // unknown proposition
                     100, 30)};
  }
  const std::string msg = last_user(r);
  if (msg.find("does not parse") != std::string::npos)
    return reply{.body = completion_body({"Final formula: F ( red_room & F blue_room )"}, 120, 10)};
  if (msg.find("unknown proposition") != std::string::npos)
    return reply{.body = completion_body({"Final formula: G ( red_room ) & F ( ! red_room )"}, 120, 10)};
  if (msg.find("unsatisfiable") != std::string::npos)
    return reply{.body = completion_body({"Final formula: F ( blue_room )"}, 130, 10)};
  return reply{.status = 400, .body = R"({"error":{"message":"unexpected re-prompt"}})"};
}

TEST(CotTl, RepromptsWithTheCheckersMessageAndVotes) {
  fake_server server(script);
  const auto d = cottl::testing::rooms_domain();
  const auto t = make_llm_translator(d, http_backend(server), options());
  EXPECT_EQ(t->name(), "openai");
  const auto r = t->translate("head to the red room and after that the blue room");
  ASSERT_FALSE(r.failure) << r.failure->what();

  const auto reqs = server.requests();
  ASSERT_EQ(reqs.size(), 4u);  // 1 with n = 3, then 1 + 2 re-prompts
  EXPECT_EQ(reqs[0].body["n"], 3);
  EXPECT_EQ(reqs[0].body["model"], "test-model");
  EXPECT_EQ(reqs[0].body["stop"], nlohmann::json::array({"FINISH"}));
  EXPECT_DOUBLE_EQ(reqs[0].body["temperature"].get<double>(), 0.2);
  EXPECT_EQ(reqs[0].headers.at("authorization"), std::string("Bearer ") + key_value);
  const auto& first = reqs[0].body["messages"];
  ASSERT_EQ(first.size(), 2u);
  EXPECT_NE(first[0]["content"].get<std::string>().find("red_room"), std::string::npos);
  const std::string query = first[1]["content"].get<std::string>();
  EXPECT_NE(query.find("Instruction: head to the red room and after that the blue room\nRoles: "), std::string::npos);

  // Re-prompt: the original prompt, the rejected answer, the checker's message.
  for (std::size_t i = 1; i < reqs.size(); ++i) {
    const auto& m = reqs[i].body["messages"];
    ASSERT_EQ(m.size(), 4u);
    EXPECT_EQ(m[0], first[0]);
    EXPECT_EQ(m[1], first[1]);
    EXPECT_EQ(m[2]["role"], "assistant");
    EXPECT_EQ(reqs[i].body["n"], 1);
  }
  EXPECT_NE(last_user(reqs[1]).find("does not parse"), std::string::npos);
  EXPECT_EQ(reqs[1].body["messages"][2]["content"], "Final formula: F ( red_room & ");
  EXPECT_NE(last_user(reqs[2]).find("unknown proposition: kitchen"), std::string::npos);
  EXPECT_NE(last_user(reqs[3]).find("unsatisfiable"), std::string::npos);

  ASSERT_EQ(r.samples.size(), 3u);
  EXPECT_EQ(r.samples[0].tries, 1);
  EXPECT_EQ(r.samples[0].verdict, "ok");
  EXPECT_EQ(r.samples[1].tries, 2);
  EXPECT_EQ(r.samples[1].formula, "F ( red_room & F blue_room )");
  EXPECT_EQ(r.samples[2].tries, 3);
  EXPECT_EQ(r.samples[2].formula, "F ( blue_room )");
  // Samples 1 and 2 are the same formula written differently: 2 of 3.
  EXPECT_EQ(r.text, "F ( red_room & F ( blue_room ) )");
  EXPECT_EQ(ltl::to_string(r.value), "F(red_room & Fblue_room)");
  EXPECT_DOUBLE_EQ(r.confidence, 2.0 / 3.0);
  EXPECT_NE(r.reasoning.find("red first, blue after"), std::string::npos);
  EXPECT_EQ(r.tokens.requests, 4u);
  EXPECT_EQ(r.tokens.prompt_tokens, 100u + 120 + 120 + 130);
  EXPECT_EQ(r.tokens.completion_tokens, 30u + 30);
  EXPECT_GT(r.latency_ms, 0.0);
  ASSERT_FALSE(r.steps.empty());
  EXPECT_EQ(r.steps.front().kind, "roles");
  EXPECT_EQ(r.steps.back().kind, "vote");
}

TEST(CotTl, ASampleFailingFiveTimesIsAnError) {
  fake_server server([](const received&, std::size_t) {
    return reply{.body = completion_body({"Final formula: F ( attic )"})};
  });
  const auto t = make_llm_translator(cottl::testing::rooms_domain(), http_backend(server), options(1));
  const auto r = t->translate("go to the attic");
  ASSERT_TRUE(r.failure);
  EXPECT_EQ(r.failure->code, errc::model);
  EXPECT_NE(r.failure->message.find("unknown proposition: attic"), std::string::npos);
  EXPECT_EQ(server.requests().size(), 5u);
  ASSERT_EQ(r.samples.size(), 1u);
  EXPECT_EQ(r.samples[0].tries, 5);
  EXPECT_FALSE(r.value.valid());
}

TEST(CotTl, TautologyIsRejected) {
  fake_server server([](const received& r, std::size_t i) {
    if (i == 0) return reply{.body = completion_body({"Final formula: F ( blue_room ) | G ( ! blue_room )"})};
    EXPECT_NE(last_user(r).find("tautology"), std::string::npos);
    return reply{.body = completion_body({"Final formula: F ( blue_room )"})};
  });
  const auto t = make_llm_translator(cottl::testing::rooms_domain(), http_backend(server), options(1));
  const auto r = t->translate("go to the blue room");
  ASSERT_FALSE(r.failure) << r.failure->what();
  EXPECT_EQ(r.text, "F ( blue_room )");
  EXPECT_EQ(r.samples.at(0).tries, 2);
}

TEST(CotTl, NoCheckAcceptsWithoutRepromptAndNoSrlDropsRoles) {
  fake_server server([](const received&, std::size_t) {
    return reply{.body = completion_body({"Final formula: G ( red_room ) & F ( ! red_room )"})};
  });
  auto o = options(1);
  o.check = false;
  o.prompt.srl = false;
  const auto t = make_llm_translator(cottl::testing::rooms_domain(), http_backend(server), o);
  const auto r = t->translate("stay in red and leave it");
  ASSERT_FALSE(r.failure) << r.failure->what();
  EXPECT_EQ(server.requests().size(), 1u);
  const std::string query = server.requests()[0].body["messages"][1]["content"];
  EXPECT_EQ(query.find("Roles:"), std::string::npos);
}

TEST(CotTl, StrictTieIsAnAmbiguityFailure) {
  fake_server server({reply{.body = completion_body({"Final formula: F ( red_room )",
                                                     "Final formula: F ( blue_room )"})}});
  auto o = options(2);
  o.strict = true;
  const auto t = make_llm_translator(cottl::testing::rooms_domain(), http_backend(server), o);
  const auto r = t->translate("go somewhere");
  ASSERT_TRUE(r.failure);
  EXPECT_NE(r.failure->message.find("ambiguous"), std::string::npos);
  EXPECT_NE(r.failure->message.find("`F ( red_room )` (50%)"), std::string::npos) << r.failure->message;
  EXPECT_EQ(r.samples.size(), 2u);
}

TEST(CotTl, BackendErrorIsTheFailure) {
  fake_server server({reply{.status = 401, .body = R"({"error":{"message":"bad key"}})"}});
  const auto t = make_llm_translator(cottl::testing::rooms_domain(), http_backend(server), options());
  const auto r = t->translate("go to the red room");
  ASSERT_TRUE(r.failure);
  EXPECT_EQ(r.failure->code, errc::network);
  EXPECT_EQ(r.failure->what().find(key_value), std::string::npos);
}

nlohmann::json as_json(const nlp::translation& t) {
  nlohmann::json samples = nlohmann::json::array();
  for (const auto& s : t.samples)
    samples.push_back({{"text", s.text}, {"formula", s.formula}, {"verdict", s.verdict}, {"tries", s.tries}});
  nlohmann::json steps = nlohmann::json::array();
  for (const auto& s : t.steps) steps.push_back({s.kind, s.text, s.formula});
  return {{"text", t.text},
          {"spot", t.value ? ltl::to_string(t.value) : ""},
          {"confidence", t.confidence},
          {"reasoning", t.reasoning},
          {"samples", samples},
          {"steps", steps},
          {"usage", {t.tokens.requests, t.tokens.prompt_tokens, t.tokens.completion_tokens}},
          {"failure", t.failure ? t.failure->what() : ""}};
}

TEST(CotTl, ReplayReproducesARecordedRunExactly) {
  const auto file = std::filesystem::temp_directory_path() /
                    ("cottl_pipeline_run_" + std::to_string(::getpid()) + ".jsonl");
  std::filesystem::remove(file);
  const auto d = cottl::testing::rooms_domain();
  const std::vector<std::string> instructions = {"head to the red room and after that the blue room",
                                                 "visit the blue room"};
  std::vector<nlohmann::json> live;
  {
    fake_server server(script);
    setenv("COTTL_TEST_PIPELINE_KEY", key_value, 1);
    llm::http_options o;
    o.base_url = server.base_url();
    o.api_key_env = "COTTL_TEST_PIPELINE_KEY";
    auto http = llm::make_openai_backend(o);
    ASSERT_TRUE(http);
    auto rec = llm::make_recording_backend(std::move(*http), file);
    ASSERT_TRUE(rec);
    std::shared_ptr<llm::backend> recorder(std::move(*rec));
    const auto t = make_llm_translator(d, recorder, options());
    for (const auto& i : instructions) live.push_back(as_json(t->translate(i)));
    ASSERT_TRUE(llm::finish_recording(*recorder));
  }
  std::stringstream ss;
  ss << std::ifstream(file).rdbuf();
  EXPECT_EQ(ss.str().find(key_value), std::string::npos);

  auto replay = llm::make_replay_backend(file);
  ASSERT_TRUE(replay) << replay.error().what();
  const auto t = make_llm_translator(d, std::shared_ptr<const llm::backend>(std::move(*replay)), options());
  EXPECT_EQ(t->name(), "replay");
  for (std::size_t i = 0; i < instructions.size(); ++i)
    EXPECT_EQ(as_json(t->translate(instructions[i])).dump(2), live[i].dump(2));
  for (const auto& l : live) EXPECT_TRUE(l["failure"].get<std::string>().empty()) << l.dump();
  EXPECT_DOUBLE_EQ(live[0]["confidence"].get<double>(), 2.0 / 3.0);
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace cottl::pipeline
