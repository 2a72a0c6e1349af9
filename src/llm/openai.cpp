// The OpenAI-compatible HTTP backend over libcurl: retries with backoff and jitter, Retry-After,
// a bound on requests in flight, and the fallback to separate requests when `n` is ignored.

#include "cottl/llm/openai.hpp"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <condition_variable>
#include <cstdlib>
#include <ctime>
#include <mutex>
#include <random>
#include <thread>

#include <curl/curl.h>
#include <nlohmann/json.hpp>

#include "cottl/base/text.hpp"

namespace cottl::llm {

std::string default_base_url() {
  const char* env = std::getenv("OPENAI_BASE_URL");
  if (env != nullptr && *env != '\0') return env;
  return std::string(openai_base_url);
}

namespace {

void global_init() {
  static std::once_flag once;
  std::call_once(once, [] { curl_global_init(CURL_GLOBAL_DEFAULT); });
}

/// A counting gate for the in-flight bound.
class gate {
 public:
  explicit gate(int slots) : free_(std::max(1, slots)) {}
  void acquire() {
    std::unique_lock lock(m_);
    cv_.wait(lock, [&] { return free_ > 0; });
    --free_;
  }
  void release() {
    {
      std::lock_guard lock(m_);
      ++free_;
    }
    cv_.notify_one();
  }

 private:
  std::mutex m_;
  std::condition_variable cv_;
  int free_;
};

struct held {
  gate& g;
  explicit held(gate& x) : g(x) { g.acquire(); }
  ~held() { g.release(); }
  held(const held&) = delete;
  held& operator=(const held&) = delete;
};

/// What one HTTP exchange produced.
struct exchange {
  CURLcode transport = CURLE_OK;
  std::string transport_message;
  long status = 0;
  std::string body;
  std::optional<std::chrono::milliseconds> retry_after;
};

std::size_t on_body(char* data, std::size_t size, std::size_t count, void* user) {
  static_cast<std::string*>(user)->append(data, size * count);
  return size * count;
}

/// Retry-After: delta-seconds (integer or, leniently, decimal) or an HTTP date.
std::optional<std::chrono::milliseconds> parse_retry_after(std::string_view value) {
  value = trim(value);
  if (value.empty()) return std::nullopt;
  const std::string text(value);
  if (std::isdigit(static_cast<unsigned char>(text[0]))) {
    char* end = nullptr;
    const double seconds = std::strtod(text.c_str(), &end);
    if (end != nullptr && *end == '\0' && seconds >= 0 && std::isfinite(seconds))
      return std::chrono::milliseconds(static_cast<long long>(seconds * 1000.0));
    return std::nullopt;
  }
  const std::time_t when = curl_getdate(text.c_str(), nullptr);
  if (when < 0) return std::nullopt;
  const std::time_t now = std::time(nullptr);
  return std::chrono::milliseconds(when > now ? (when - now) * 1000LL : 0);
}

std::size_t on_header(char* data, std::size_t size, std::size_t count, void* user) {
  const std::string_view line(data, size * count);
  const auto colon = line.find(':');
  if (colon != std::string_view::npos) {
    std::string name(trim(line.substr(0, colon)));
    std::transform(name.begin(), name.end(), name.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (name == "retry-after")
      static_cast<exchange*>(user)->retry_after = parse_retry_after(line.substr(colon + 1));
  }
  return size * count;
}

bool retryable(const exchange& x) {
  if (x.transport != CURLE_OK) return true;
  return x.status == 429 || (x.status >= 500 && x.status <= 599);
}

/// The server's own error message, when the body is OpenAI's {"error": {"message": ...}}.
std::string server_message(const std::string& body) {
  const auto j = nlohmann::json::parse(body, nullptr, false);
  if (j.is_object() && j.contains("error")) {
    const auto& e = j["error"];
    if (e.is_object() && e.contains("message") && e["message"].is_string())
      return printable(e["message"].get<std::string>(), 200);
    if (e.is_string()) return printable(e.get<std::string>(), 200);
  }
  return printable(body, 200);
}

class openai_backend final : public backend {
 public:
  openai_backend(http_options o, std::string url, std::string key)
      : options_(std::move(o)), url_(std::move(url)), key_(std::move(key)),
        gate_(options_.max_in_flight), rng_(options_.jitter_seed) {
    if (!options_.sleep) options_.sleep = [](std::chrono::milliseconds d) { std::this_thread::sleep_for(d); };
  }

  std::string_view name() const noexcept override { return "openai"; }

  result<response> complete(const request& r) const override {
    const int wanted = std::max(1, r.params.n);
    request first = r;
    first.params.n = n_ignored_.load() ? 1 : wanted;
    COTTL_ASSIGN_OR_RETURN(response out, complete_once(first));
    if (static_cast<int>(out.choices.size()) > wanted) out.choices.resize(wanted);
    if (static_cast<int>(out.choices.size()) < wanted && first.params.n > 1) {
      if (!n_ignored_.exchange(true) && options_.log)
        options_.log("server returned " + std::to_string(out.choices.size()) + " of " +
                     std::to_string(wanted) + " choices; using separate requests");
    }
    request single = r;
    single.params.n = 1;
    while (static_cast<int>(out.choices.size()) < wanted) {
      COTTL_ASSIGN_OR_RETURN(response more, complete_once(single));
      if (more.choices.empty()) return fail(errc::model, "the server returned no choices", url_);
      out.choices.push_back(std::move(more.choices.front()));
      out.usage += more.usage;
    }
    return out;
  }

 private:
  result<response> complete_once(const request& r) const {
    const std::string body = request_body(r).dump();
    for (int attempt = 0;; ++attempt) {
      exchange x;
      {
        held in_flight(gate_);
        x = post(body);
      }
      if (x.transport == CURLE_OK && x.status >= 200 && x.status <= 299) return parse(x.body);
      const bool last = attempt >= options_.max_retries;
      if (!retryable(x) || last) return tl::unexpected(describe(x, attempt + 1));
      const auto wait = delay(attempt, x.retry_after);
      if (options_.log)
        options_.log("retrying " + url_ + " in " + std::to_string(wait.count()) + " ms after " +
                     (x.transport != CURLE_OK ? x.transport_message
                                              : "HTTP " + std::to_string(x.status)));
      options_.sleep(wait);
    }
  }

  std::chrono::milliseconds delay(int attempt, std::optional<std::chrono::milliseconds> asked) const {
    const double base = static_cast<double>(options_.backoff_base.count());
    const double cap = static_cast<double>(options_.backoff_max.count());
    const double exp = std::min(cap, base * std::ldexp(1.0, std::min(attempt, 30)));
    double jitter = 1.0;
    {
      std::lock_guard lock(rng_mutex_);
      jitter = std::uniform_real_distribution<double>(0.5, 1.0)(rng_);
    }
    auto wait = std::chrono::milliseconds(static_cast<long long>(exp * jitter));
    if (asked) wait = std::max(wait, std::min(*asked, options_.retry_after_max));
    return wait;
  }

  exchange post(const std::string& body) const {
    exchange x;
    CURL* curl = curl_easy_init();
    if (curl == nullptr) {
      x.transport = CURLE_FAILED_INIT;
      x.transport_message = "cannot initialise libcurl";
      return x;
    }
    curl_slist* headers = curl_slist_append(nullptr, "Content-Type: application/json");
    headers = curl_slist_append(headers, "Accept: application/json");
    if (!key_.empty()) {
      std::string auth = "Authorization: Bearer " + key_;
      headers = curl_slist_append(headers, auth.c_str());
      std::fill(auth.begin(), auth.end(), '\0');
    }
    char errbuf[CURL_ERROR_SIZE] = {0};
    curl_easy_setopt(curl, CURLOPT_URL, url_.c_str());
    curl_easy_setopt(curl, CURLOPT_HTTPHEADER, headers);
    curl_easy_setopt(curl, CURLOPT_POSTFIELDS, body.data());
    curl_easy_setopt(curl, CURLOPT_POSTFIELDSIZE_LARGE, static_cast<curl_off_t>(body.size()));
    curl_easy_setopt(curl, CURLOPT_NOSIGNAL, 1L);
    curl_easy_setopt(curl, CURLOPT_CONNECTTIMEOUT_MS, static_cast<long>(options_.connect_timeout.count()));
    curl_easy_setopt(curl, CURLOPT_TIMEOUT_MS, static_cast<long>(options_.timeout.count()));
    curl_easy_setopt(curl, CURLOPT_WRITEFUNCTION, on_body);
    curl_easy_setopt(curl, CURLOPT_WRITEDATA, &x.body);
    curl_easy_setopt(curl, CURLOPT_HEADERFUNCTION, on_header);
    curl_easy_setopt(curl, CURLOPT_HEADERDATA, &x);
    curl_easy_setopt(curl, CURLOPT_ERRORBUFFER, errbuf);
    curl_easy_setopt(curl, CURLOPT_USERAGENT, "cottl/0.1");
    x.transport = curl_easy_perform(curl);
    if (x.transport != CURLE_OK)
      x.transport_message = errbuf[0] != '\0' ? errbuf : curl_easy_strerror(x.transport);
    else
      curl_easy_getinfo(curl, CURLINFO_RESPONSE_CODE, &x.status);
    curl_slist_free_all(headers);
    curl_easy_cleanup(curl);
    return x;
  }

  error describe(const exchange& x, int tries) const {
    const std::string after = " (after " + std::to_string(tries) + (tries == 1 ? " try)" : " tries)");
    if (x.transport == CURLE_OPERATION_TIMEDOUT)
      return {errc::timeout, "no answer within the time limit: " + x.transport_message + after, url_};
    if (x.transport != CURLE_OK) return {errc::network, x.transport_message + after, url_};
    std::string hint;
    if (x.status == 401 || x.status == 403)
      hint = key_.empty() ? " (no API key: $" + options_.api_key_env + " is not set)"
                          : " (check the key in $" + options_.api_key_env + ")";
    return {errc::network, "HTTP " + std::to_string(x.status) + ": " + server_message(x.body) + hint + after,
            url_};
  }

  result<response> parse(const std::string& body) const {
    const auto j = nlohmann::json::parse(body, nullptr, false);
    if (j.is_discarded() || !j.is_object())
      return fail(errc::model, "the server's answer is not JSON: " + printable(body, 120), url_);
    if (!j.contains("choices") || !j["choices"].is_array())
      return fail(errc::model, "the server's answer has no \"choices\" array", url_);
    response out;
    out.usage.requests = 1;
    for (const auto& c : j["choices"]) {
      completion got;
      if (c.contains("message") && c["message"].is_object() && c["message"].contains("content") &&
          c["message"]["content"].is_string())
        got.text = c["message"]["content"].get<std::string>();
      else if (c.contains("text") && c["text"].is_string())  // completions-style servers
        got.text = c["text"].get<std::string>();
      if (c.contains("finish_reason") && c["finish_reason"].is_string())
        got.finish_reason = c["finish_reason"].get<std::string>();
      out.choices.push_back(std::move(got));
    }
    if (j.contains("usage") && j["usage"].is_object()) {
      const auto& u = j["usage"];
      if (u.contains("prompt_tokens") && u["prompt_tokens"].is_number_unsigned())
        out.usage.prompt_tokens = u["prompt_tokens"].get<std::size_t>();
      if (u.contains("completion_tokens") && u["completion_tokens"].is_number_unsigned())
        out.usage.completion_tokens = u["completion_tokens"].get<std::size_t>();
    }
    return out;
  }

  http_options options_;
  std::string url_;
  std::string key_;
  mutable gate gate_;
  mutable std::mutex rng_mutex_;
  mutable std::mt19937_64 rng_;
  mutable std::atomic<bool> n_ignored_{false};
};

}  // namespace

result<std::unique_ptr<backend>> make_openai_backend(http_options options) {
  global_init();
  std::string base = options.base_url.empty() ? default_base_url() : options.base_url;
  while (!base.empty() && base.back() == '/') base.pop_back();
  if (base.rfind("http://", 0) != 0 && base.rfind("https://", 0) != 0)
    return fail(errc::invalid_input, "the base URL must start with http:// or https://: " + printable(base),
                "--base-url");
  std::string key;
  if (!options.api_key_env.empty()) {
    if (const char* v = std::getenv(options.api_key_env.c_str()); v != nullptr) key = v;
  }
  if (key.empty() && base == openai_base_url)
    return fail(errc::invalid_input,
                "no API key: set the environment variable " + options.api_key_env +
                    " (or choose another with --api-key-env)",
                "--api-key-env");
  if (key.find_first_of("\r\n") != std::string::npos)
    return fail(errc::invalid_input, "the API key in $" + options.api_key_env + " contains a line break",
                "--api-key-env");
  std::string url = base + "/chat/completions";
  return std::make_unique<openai_backend>(std::move(options), std::move(url), std::move(key));
}

}  // namespace cottl::llm
