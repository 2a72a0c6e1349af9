// The HTTP backend against a real loopback server: request body and headers, retries with
// Retry-After, timeouts, the n fallback, usage, and that the key never leaks into a log.

#include "cottl/llm/openai.hpp"

#include <chrono>
#include <cstdlib>
#include <mutex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "llm/fake_server.hpp"

namespace cottl::llm {
namespace {

using testing::completion_body;
using testing::fake_server;
using testing::reply;
using namespace std::chrono_literals;

constexpr const char* key_env = "COTTL_TEST_OPENAI_KEY";
constexpr const char* key_value = "sk-test-secret-4711";

struct observed {
  std::mutex m;
  std::vector<std::chrono::milliseconds> sleeps;
  std::vector<std::string> log;
};

http_options options_for(const fake_server& s, observed& o) {
  setenv(key_env, key_value, 1);
  http_options opt;
  opt.base_url = s.base_url();
  opt.api_key_env = key_env;
  opt.timeout = 5s;
  opt.connect_timeout = 2s;
  opt.sleep = [&o](std::chrono::milliseconds d) {
    std::lock_guard lock(o.m);
    o.sleeps.push_back(d);
  };
  opt.log = [&o](std::string_view line) {
    std::lock_guard lock(o.m);
    o.log.emplace_back(line);
  };
  return opt;
}

request sample_request(int n = 1) {
  request r;
  r.model = "test-model";
  r.messages = {{"system", "You translate."}, {"user", "go to the red room"}};
  r.params.n = n;
  r.params.seed = 7;
  return r;
}

TEST(OpenAi, SendsTheRequestBodyAndBearerHeader) {
  fake_server server({reply{.body = completion_body({"F red_room", "F ( red_room )"}, 31, 9)}});
  observed o;
  auto b = make_openai_backend(options_for(server, o));
  ASSERT_TRUE(b) << b.error().what();
  auto got = (*b)->complete(sample_request(2));
  ASSERT_TRUE(got) << got.error().what();
  ASSERT_EQ(got->choices.size(), 2u);
  EXPECT_EQ(got->choices[0].text, "F red_room");
  EXPECT_EQ(got->choices[1].finish_reason, "stop");
  EXPECT_EQ(got->usage.prompt_tokens, 31u);
  EXPECT_EQ(got->usage.completion_tokens, 9u);
  EXPECT_EQ(got->usage.requests, 1u);

  const auto reqs = server.requests();
  ASSERT_EQ(reqs.size(), 1u);
  const auto& body = reqs[0].body;
  EXPECT_EQ(body["model"], "test-model");
  EXPECT_DOUBLE_EQ(body["temperature"].get<double>(), 0.2);
  EXPECT_EQ(body["max_tokens"], 400);
  EXPECT_EQ(body["stop"], nlohmann::json::array({"FINISH"}));
  EXPECT_EQ(body["n"], 2);
  EXPECT_EQ(body["seed"], 7);
  ASSERT_EQ(body["messages"].size(), 2u);
  EXPECT_EQ(body["messages"][0]["role"], "system");
  EXPECT_EQ(body["messages"][1]["content"], "go to the red room");
  EXPECT_EQ(reqs[0].headers.at("authorization"), std::string("Bearer ") + key_value);
  EXPECT_EQ(reqs[0].headers.at("content-type"), "application/json");
}

TEST(OpenAi, NoAuthorizationHeaderWithoutKeyForLocalServers) {
  fake_server server({reply{.body = completion_body({"F a"})}});
  observed o;
  auto opt = options_for(server, o);
  opt.api_key_env = "COTTL_TEST_UNSET_KEY_VARIABLE";
  unsetenv("COTTL_TEST_UNSET_KEY_VARIABLE");
  auto b = make_openai_backend(opt);
  ASSERT_TRUE(b);
  ASSERT_TRUE((*b)->complete(sample_request()));
  EXPECT_EQ(server.requests().at(0).headers.count("authorization"), 0u);
}

TEST(OpenAi, OpenAisOwnUrlNeedsAKey) {
  http_options opt;
  opt.base_url = "https://api.openai.com/v1/";
  opt.api_key_env = "COTTL_TEST_UNSET_KEY_VARIABLE";
  unsetenv("COTTL_TEST_UNSET_KEY_VARIABLE");
  auto b = make_openai_backend(opt);
  ASSERT_FALSE(b);
  EXPECT_EQ(b.error().code, errc::invalid_input);
  EXPECT_NE(b.error().message.find("COTTL_TEST_UNSET_KEY_VARIABLE"), std::string::npos);
}

TEST(OpenAi, RejectsABaseUrlWithoutScheme) {
  http_options opt;
  opt.base_url = "127.0.0.1:8080/v1";
  auto b = make_openai_backend(opt);
  ASSERT_FALSE(b);
  EXPECT_EQ(b.error().where, "--base-url");
}

TEST(OpenAi, RetriesOn429And500HonouringRetryAfter) {
  fake_server server({
      reply{.status = 429, .body = R"({"error":{"message":"slow down"}})", .headers = {{"Retry-After", "3"}}},
      reply{.status = 500, .body = "oops", .headers = {{"Retry-After", "0.25"}}},
      reply{.status = 503, .body = "busy"},
      reply{.body = completion_body({"G a"})},
  });
  observed o;
  auto opt = options_for(server, o);
  opt.backoff_base = 10ms;
  auto b = make_openai_backend(opt);
  ASSERT_TRUE(b);
  auto got = (*b)->complete(sample_request());
  ASSERT_TRUE(got) << got.error().what();
  EXPECT_EQ(got->choices.at(0).text, "G a");
  EXPECT_EQ(server.requests().size(), 4u);
  ASSERT_EQ(o.sleeps.size(), 3u);
  EXPECT_EQ(o.sleeps[0], 3000ms);  // Retry-After: 3 beats the 5-10 ms backoff
  EXPECT_EQ(o.sleeps[1], 250ms);
  // No header: exponential backoff with jitter, base * 2^2 * [0.5, 1].
  EXPECT_GE(o.sleeps[2], 20ms);
  EXPECT_LE(o.sleeps[2], 40ms);
  ASSERT_EQ(o.log.size(), 3u);
  EXPECT_NE(o.log[0].find("HTTP 429"), std::string::npos);
}

TEST(OpenAi, GivesUpAfterMaxRetries) {
  fake_server server([](const testing::received&, std::size_t) {
    return reply{.status = 502, .body = R"({"error":{"message":"bad gateway"}})"};
  });
  observed o;
  auto opt = options_for(server, o);
  opt.max_retries = 2;
  opt.backoff_base = 1ms;
  auto b = make_openai_backend(opt);
  ASSERT_TRUE(b);
  auto got = (*b)->complete(sample_request());
  ASSERT_FALSE(got);
  EXPECT_EQ(got.error().code, errc::network);
  EXPECT_NE(got.error().message.find("HTTP 502: bad gateway"), std::string::npos);
  EXPECT_NE(got.error().message.find("3 tries"), std::string::npos);
  EXPECT_EQ(got.error().where, server.base_url() + "/chat/completions");
  EXPECT_EQ(server.requests().size(), 3u);
}

TEST(OpenAi, DoesNotRetryClientErrors) {
  fake_server server({reply{.status = 401, .body = R"({"error":{"message":"bad key"}})"}});
  observed o;
  auto b = make_openai_backend(options_for(server, o));
  ASSERT_TRUE(b);
  auto got = (*b)->complete(sample_request());
  ASSERT_FALSE(got);
  EXPECT_EQ(server.requests().size(), 1u);
  EXPECT_NE(got.error().message.find("HTTP 401: bad key"), std::string::npos);
  EXPECT_EQ(got.error().message.find(key_value), std::string::npos);
}

TEST(OpenAi, TimesOutOnAServerThatNeverAnswers) {
  fake_server server({reply{.hang = true}, reply{.hang = true}});
  observed o;
  auto opt = options_for(server, o);
  opt.timeout = 150ms;
  opt.max_retries = 1;
  opt.backoff_base = 1ms;
  auto b = make_openai_backend(opt);
  ASSERT_TRUE(b);
  auto got = (*b)->complete(sample_request());
  ASSERT_FALSE(got);
  EXPECT_EQ(got.error().code, errc::timeout);
  EXPECT_EQ(server.requests().size(), 2u);  // the timeout was retried once
}

TEST(OpenAi, TransportErrorOnAClosedPort) {
  std::string url;
  {
    fake_server gone(std::vector<reply>{});
    url = gone.base_url();
  }
  http_options opt;
  opt.base_url = url;
  opt.max_retries = 1;
  opt.sleep = [](std::chrono::milliseconds) {};
  auto b = make_openai_backend(opt);
  ASSERT_TRUE(b);
  auto got = (*b)->complete(sample_request());
  ASSERT_FALSE(got);
  EXPECT_EQ(got.error().code, errc::network);
}

TEST(OpenAi, FallsBackToSeparateRequestsWhenNIsIgnored) {
  fake_server server([](const testing::received& r, std::size_t i) {
    (void)r;
    return reply{.body = completion_body({"answer " + std::to_string(i)}, 10, 2)};
  });
  observed o;
  auto b = make_openai_backend(options_for(server, o));
  ASSERT_TRUE(b);
  auto got = (*b)->complete(sample_request(3));
  ASSERT_TRUE(got) << got.error().what();
  ASSERT_EQ(got->choices.size(), 3u);
  EXPECT_EQ(got->choices[0].text, "answer 0");
  EXPECT_EQ(got->choices[2].text, "answer 2");
  EXPECT_EQ(got->usage.requests, 3u);
  EXPECT_EQ(got->usage.prompt_tokens, 30u);
  const auto reqs = server.requests();
  ASSERT_EQ(reqs.size(), 3u);
  EXPECT_EQ(reqs[0].body["n"], 3);
  EXPECT_EQ(reqs[1].body["n"], 1);
  // Once known, later calls skip asking for n.
  ASSERT_TRUE((*b)->complete(sample_request(2)));
  EXPECT_EQ(server.requests().at(3).body["n"], 1);
}

TEST(OpenAi, NonJsonAnswerIsAModelError) {
  fake_server server({reply{.body = "<html>hello</html>"}});
  observed o;
  auto b = make_openai_backend(options_for(server, o));
  ASSERT_TRUE(b);
  auto got = (*b)->complete(sample_request());
  ASSERT_FALSE(got);
  EXPECT_EQ(got.error().code, errc::model);
}

TEST(OpenAi, BoundsRequestsInFlight) {
  std::mutex m;
  int now = 0, peak = 0;
  fake_server server([&](const testing::received&, std::size_t) {
    {
      std::lock_guard lock(m);
      peak = std::max(peak, ++now);
    }
    std::this_thread::sleep_for(30ms);
    {
      std::lock_guard lock(m);
      --now;
    }
    return reply{.body = completion_body({"F a"})};
  });
  observed o;
  auto opt = options_for(server, o);
  opt.max_in_flight = 2;
  auto b = make_openai_backend(opt);
  ASSERT_TRUE(b);
  std::vector<std::thread> threads;
  for (int i = 0; i < 6; ++i) threads.emplace_back([&] { EXPECT_TRUE((*b)->complete(sample_request())); });
  for (auto& t : threads) t.join();
  EXPECT_EQ(server.requests().size(), 6u);
  EXPECT_LE(peak, 2);
  EXPECT_GE(peak, 1);
}

TEST(OpenAi, KeyNeverInTheLog) {
  fake_server server({reply{.status = 500, .body = "x"}, reply{.status = 401, .body = "no"}});
  observed o;
  auto opt = options_for(server, o);
  auto b = make_openai_backend(opt);
  ASSERT_TRUE(b);
  auto got = (*b)->complete(sample_request());
  ASSERT_FALSE(got);
  ASSERT_FALSE(o.log.empty());
  for (const auto& line : o.log) EXPECT_EQ(line.find(key_value), std::string::npos) << line;
  EXPECT_EQ(got.error().what().find(key_value), std::string::npos);
}

}  // namespace
}  // namespace cottl::llm
