#pragma once
// A real OpenAI-compatible HTTP server on 127.0.0.1 for tests: it serves scripted replies to
// POST /v1/chat/completions and records every request it received.

#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

namespace cottl::testing {

/// One received request.
struct received {
  nlohmann::json body;  ///< parsed JSON (null when the body was not JSON)
  std::string raw_body;
  std::map<std::string, std::string> headers;  ///< lower-cased names
};

/// One scripted reply.
struct reply {
  int status = 200;
  std::string body{};  ///< sent as is
  std::map<std::string, std::string> headers{};
  bool hang = false;  ///< never answer (until the server stops)
};

/// A successful chat-completions body with these choices and usage.
[[nodiscard]] std::string completion_body(const std::vector<std::string>& choices,
                                          int prompt_tokens = 10, int completion_tokens = 5);

class fake_server {
 public:
  /// Answers each request with `handler(request, index)` (index counts from 0).
  using handler = std::function<reply(const received&, std::size_t)>;
  explicit fake_server(handler h);
  /// Answers with the scripted replies in order; when they run out, HTTP 500.
  explicit fake_server(std::vector<reply> script);
  ~fake_server();
  fake_server(const fake_server&) = delete;
  fake_server& operator=(const fake_server&) = delete;

  /// "http://127.0.0.1:PORT/v1"
  [[nodiscard]] std::string base_url() const;
  [[nodiscard]] std::vector<received> requests() const;

 private:
  struct impl;
  std::unique_ptr<impl> impl_;
};

}  // namespace cottl::testing
