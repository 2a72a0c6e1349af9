#pragma once
// The OpenAI-compatible chat-completions client (libcurl): OpenAI itself, Azure-style gateways,
// Hugging Face's router, vLLM, llama.cpp's llama-server, Ollama. `POST {base_url}/chat/completions`.

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include "cottl/base/error.hpp"
#include "cottl/llm/backend.hpp"

namespace cottl::llm {

/// The default base URL: $OPENAI_BASE_URL when set and non-empty, else OpenAI's.
[[nodiscard]] std::string default_base_url();

inline constexpr std::string_view openai_base_url = "https://api.openai.com/v1";

struct http_options {
  /// Including the version path, as the OpenAI SDKs take it (`http://127.0.0.1:8080/v1`);
  /// "" means default_base_url().
  std::string base_url;
  /// The environment variable that holds the API key. The key is read once, when the backend
  /// is made, and is only ever put in the Authorization header: never logged, stored or
  /// recorded. An unset variable sends no Authorization header (local servers need none),
  /// except for OpenAI's own URL, where it is an error.
  std::string api_key_env = "OPENAI_API_KEY";
  std::chrono::milliseconds connect_timeout{10'000};
  /// Bound on one whole HTTP exchange (connect, send, wait, read).
  std::chrono::milliseconds timeout{60'000};
  /// Retries after the first try on 429, 5xx and transport errors (timeouts included).
  int max_retries = 4;
  /// Exponential backoff: try i waits base * 2^i, capped at backoff_max, times a jitter factor
  /// drawn uniformly from [0.5, 1]; a Retry-After header (seconds or HTTP date) raises the wait
  /// to at least what it asks, up to retry_after_max.
  std::chrono::milliseconds backoff_base{500};
  std::chrono::milliseconds backoff_max{20'000};
  std::chrono::milliseconds retry_after_max{120'000};
  std::uint64_t jitter_seed = 0x5eed;
  /// Requests in flight at once across all threads using this backend (at least 1).
  int max_in_flight = 4;
  /// How waits happen; tests replace it to observe the delays. Default: sleep_for.
  std::function<void(std::chrono::milliseconds)> sleep;
  /// Receives one line per notable event (a retry and why, the n fallback). Never the key.
  std::function<void(std::string_view)> log;
};

/// Makes the HTTP backend. Errors: an invalid base URL, or no key for OpenAI's URL
/// (errc::invalid_input).
[[nodiscard]] result<std::unique_ptr<backend>> make_openai_backend(http_options options);

}  // namespace cottl::llm
