// The translator backends behind `cottl translate` and `cottl eval`.

#include "common_backend.hpp"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string_view>

#include <nlohmann/json.hpp>

#include "cottl/llm/openai.hpp"
#include "cottl/llm/replay.hpp"
#include "cottl/pipeline/cot_tl.hpp"
#include "cottl/rules/translator.hpp"

namespace cottl::cli {

void add_backend_options(CLI::App& app, backend_options& o) {
  app.add_option("--backend", o.backend,
                 "translator: rules (offline, no model), openai (any OpenAI-compatible server), "
                 "replay (answers from a --record file)")
      ->check(CLI::IsMember({"rules", "openai", "replay"}))
      ->capture_default_str();
  app.add_option("--model", o.model, "model name sent to the server (openai; replay: as recorded)");
  app.add_option("--base-url", o.base_url,
                 "server URL including the version path, e.g. http://127.0.0.1:8080/v1 "
                 "(default: $OPENAI_BASE_URL, else https://api.openai.com/v1)");
  app.add_option("--api-key-env", o.api_key_env,
                 "name of the environment variable holding the API key (the key itself is never "
                 "an option)")
      ->capture_default_str();
  app.add_option("--samples", o.samples, "samples k voted on (self-consistency)")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  app.add_option("--prompt-style", o.prompt_style, "cot-tl, classical-cot or io")
      ->check(CLI::IsMember({"cot-tl", "classical-cot", "io"}))
      ->capture_default_str();
  app.add_flag("--no-srl", o.no_srl, "leave the semantic roles out of the prompt");
  app.add_flag("--no-check", o.no_check,
               "do not model-check the answers (no re-prompts; syntax and propositions only)");
  app.add_flag("--strict", o.strict,
               "when the samples have no majority, fail with the candidates instead of choosing "
               "by confidence score");
  app.add_option("--record", o.record,
                 "openai: write every exchange to this JSONL file (written at the end; "
                 "FILE.partial meanwhile)");
  app.add_option("--replay", o.replay, "replay: the JSONL file written by --record");
  app.add_option("--temperature", o.temperature, "sampling temperature")
      ->check(CLI::Range(0.0, 2.0))
      ->capture_default_str();
  app.add_option("--max-tokens", o.max_tokens, "completion length bound")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--seed", o.seed, "sampling seed sent to the server (negative: none)");
  app.add_option("--timeout", o.timeout_s, "seconds allowed for one HTTP request")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--max-in-flight", o.max_in_flight, "HTTP requests in flight at once")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
}

namespace {

/// The model of the first exchange of a recording, so that --replay needs no --model.
std::string recorded_model(const std::string& file) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    const auto j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_object() && j.contains("request") && j["request"].is_object() &&
        j["request"].contains("model") && j["request"]["model"].is_string())
      return j["request"]["model"].get<std::string>();
  }
  return {};
}

}  // namespace

result<std::unique_ptr<nlp::translator>> make_translator(const backend_options& o,
                                                         const nlp::domain& d) {
  if (o.backend == "rules") {
    COTTL_ASSIGN_OR_RETURN(auto t, rules::rules_translator::make(d));
    return std::unique_ptr<nlp::translator>(std::move(t));
  }
  if (o.backend != "openai" && o.backend != "replay")
    return fail(errc::invalid_input, "unknown backend '" + o.backend + "' (rules, openai or replay)",
                "--backend");

  pipeline::pipeline_options p;
  COTTL_ASSIGN_OR_RETURN(p.prompt.style, pipeline::prompt_style_from_string(o.prompt_style));
  p.prompt.srl = !o.no_srl;
  p.model = o.model;
  p.samples = o.samples;
  p.max_tries = o.max_tries;
  p.check = !o.no_check;
  p.strict = o.strict;
  p.sampling.temperature = o.temperature;
  p.sampling.max_tokens = o.max_tokens;
  if (o.seed >= 0) p.sampling.seed = o.seed;

  std::shared_ptr<const llm::backend> b;
  if (o.backend == "replay") {
    if (o.replay.empty())
      return fail(errc::invalid_input, "--backend replay needs --replay FILE", "--replay");
    if (!o.record.empty())
      return fail(errc::invalid_input, "--record goes with --backend openai", "--record");
    COTTL_ASSIGN_OR_RETURN(auto r, llm::make_replay_backend(o.replay));
    if (p.model.empty()) p.model = recorded_model(o.replay);
    b = std::move(r);
  } else {
    if (o.model.empty())
      return fail(errc::invalid_input, "--backend openai needs --model NAME", "--model");
    if (!o.replay.empty())
      return fail(errc::invalid_input, "--replay goes with --backend replay", "--replay");
    llm::http_options h;
    h.base_url = o.base_url;
    h.api_key_env = o.api_key_env;
    h.timeout = std::chrono::milliseconds(static_cast<long long>(o.timeout_s * 1000.0));
    h.max_in_flight = o.max_in_flight;
    h.log = [](std::string_view line) {
      std::fprintf(stderr, "cottl: %.*s\n", static_cast<int>(line.size()), line.data());
    };
    COTTL_ASSIGN_OR_RETURN(auto http, llm::make_openai_backend(std::move(h)));
    if (!o.record.empty()) {
      COTTL_ASSIGN_OR_RETURN(http, llm::make_recording_backend(std::move(http), o.record));
    }
    b = std::move(http);
  }
  return pipeline::make_llm_translator(d, std::move(b), std::move(p));
}

}  // namespace cottl::cli
