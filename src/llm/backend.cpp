// Request bodies, request digests and the JSON form of responses.

#include "cottl/llm/backend.hpp"

#include <cstdio>

#include <nlohmann/json.hpp>

namespace cottl::llm {

nlohmann::json request_body(const request& r) {
  nlohmann::json messages = nlohmann::json::array();
  for (const message& m : r.messages) messages.push_back({{"role", m.role}, {"content", m.content}});
  nlohmann::json body = {
      {"model", r.model},
      {"messages", std::move(messages)},
      {"temperature", r.params.temperature},
      {"max_tokens", r.params.max_tokens},
      {"n", r.params.n},
  };
  if (!r.params.stop.empty()) body["stop"] = r.params.stop;
  if (r.params.seed) body["seed"] = *r.params.seed;
  return body;
}

namespace {
std::uint64_t fnv1a(std::string_view s, std::uint64_t h) {
  for (unsigned char c : s) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}
}  // namespace

std::string request_hash(const request& r) {
  // nlohmann::json objects are std::map-ordered, so dump() is canonical.
  const std::string text = request_body(r).dump();
  const std::uint64_t a = fnv1a(text, 0xcbf29ce484222325ULL);
  const std::uint64_t b = fnv1a(text, 0x84222325cbf29ce4ULL);
  char out[33];
  std::snprintf(out, sizeof out, "%016llx%016llx", static_cast<unsigned long long>(a),
                static_cast<unsigned long long>(b));
  return out;
}

nlohmann::json response_to_json(const response& r) {
  nlohmann::json choices = nlohmann::json::array();
  for (const completion& c : r.choices)
    choices.push_back({{"text", c.text}, {"finish_reason", c.finish_reason}});
  return {{"choices", std::move(choices)},
          {"usage",
           {{"requests", r.usage.requests},
            {"prompt_tokens", r.usage.prompt_tokens},
            {"completion_tokens", r.usage.completion_tokens}}}};
}

result<response> response_from_json(const nlohmann::json& j) {
  if (!j.is_object() || !j.contains("choices") || !j["choices"].is_array())
    return fail(errc::parse, "a response needs a \"choices\" array");
  response r;
  for (const auto& c : j["choices"]) {
    if (!c.is_object() || !c.contains("text") || !c["text"].is_string())
      return fail(errc::parse, "each choice needs a \"text\" string");
    r.choices.push_back({c["text"].get<std::string>(), c.value("finish_reason", std::string{})});
  }
  if (j.contains("usage") && j["usage"].is_object()) {
    const auto& u = j["usage"];
    r.usage.requests = u.value("requests", std::size_t{0});
    r.usage.prompt_tokens = u.value("prompt_tokens", std::size_t{0});
    r.usage.completion_tokens = u.value("completion_tokens", std::size_t{0});
  }
  return r;
}

}  // namespace cottl::llm
