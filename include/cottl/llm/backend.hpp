#pragma once
// The language-model backend interface: chat messages and sampling settings in, n completions
// with token usage out. The HTTP client, the replay file and the recorder all implement it.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "cottl/base/error.hpp"

namespace cottl::llm {

/// One chat message; `role` is "system", "user" or "assistant".
struct message {
  std::string role{};
  std::string content{};
  friend bool operator==(const message&, const message&) = default;
};

/// Sampling settings, with the paper's defaults.
struct sampling {
  double temperature = 0.2;
  int max_tokens = 400;
  std::vector<std::string> stop{"FINISH"};
  int n = 1;                          ///< completions wanted
  std::optional<std::int64_t> seed{};  ///< sent only when set
};

struct request {
  std::string model{};
  std::vector<message> messages{};
  sampling params{};
};

struct token_usage {
  std::size_t requests = 0;  ///< HTTP requests that got an answer (retries not counted)
  std::size_t prompt_tokens = 0;
  std::size_t completion_tokens = 0;
  token_usage& operator+=(const token_usage& o) noexcept {
    requests += o.requests;
    prompt_tokens += o.prompt_tokens;
    completion_tokens += o.completion_tokens;
    return *this;
  }
};

struct completion {
  std::string text{};
  std::string finish_reason{};  ///< "stop", "length", ... as the server said ("" if not)
};

struct response {
  std::vector<completion> choices{};  ///< exactly `params.n` of them on success
  token_usage usage{};
};

/// A source of completions. `complete` is thread-safe, never throws, and reports transport,
/// server and format problems as errors (errc::network, errc::timeout, errc::model, ...).
class backend {
 public:
  virtual ~backend() = default;
  /// "openai", "replay", ...
  [[nodiscard]] virtual std::string_view name() const noexcept = 0;
  [[nodiscard]] virtual result<response> complete(const request& r) const = 0;
};

/// The OpenAI chat-completions request body for `r` (model, messages, temperature, max_tokens,
/// stop, n, seed). Never contains credentials.
[[nodiscard]] nlohmann::json request_body(const request& r);

/// A stable hex digest of the request body (64-bit FNV-1a of its canonical JSON, twice with two
/// offsets: 32 hex digits). Replay files are keyed by it.
[[nodiscard]] std::string request_hash(const request& r);

/// JSON round trip of a response, as replay files store it.
[[nodiscard]] nlohmann::json response_to_json(const response& r);
[[nodiscard]] result<response> response_from_json(const nlohmann::json& j);

}  // namespace cottl::llm
