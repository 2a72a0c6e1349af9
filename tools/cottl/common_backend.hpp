#pragma once
// The translator options shared by `cottl translate` and `cottl eval`: which backend (the
// offline rules translator, an OpenAI-compatible server, or a replay file), how to prompt and
// sample it, and the factory that turns the options into a translator bound to a domain.

#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "cottl/base/error.hpp"
#include "cottl/nlp/domain.hpp"
#include "cottl/nlp/translation.hpp"

namespace cottl::cli {

/// Every option of the translator backends, with the command-line defaults. The API key is
/// never an option: only the *name* of the environment variable holding it is.
struct backend_options {
  std::string backend = "rules";          ///< rules | openai | replay
  std::string model{};                    ///< required for openai; replay: as recorded if empty
  std::string base_url{};                 ///< "" = $OPENAI_BASE_URL, else https://api.openai.com/v1
  std::string api_key_env = "OPENAI_API_KEY";
  int samples = 3;                        ///< k valid samples voted on
  std::string prompt_style = "cot-tl";    ///< cot-tl | classical-cot | io
  bool no_srl = false;                    ///< omit the semantic roles from the prompt
  bool no_check = false;                  ///< skip model checking and re-prompting
  bool strict = false;                    ///< no majority -> ambiguity error
  std::string record{};                   ///< openai: write the exchanges to this JSONL file
  std::string replay{};                   ///< replay: read the exchanges from this JSONL file
  double temperature = 0.2;
  int max_tokens = 400;
  long long seed = -1;                    ///< < 0: do not send a seed
  double timeout_s = 60.0;                ///< read timeout per request, seconds
  int max_in_flight = 4;                  ///< bound on concurrent requests
  int max_tries = 5;                      ///< tries per sample (Algorithm 1)
};

/// Adds --backend, --model, --base-url, --api-key-env, --samples, --prompt-style, --no-srl,
/// --no-check, --strict, --record, --replay, --temperature, --max-tokens, --seed, --timeout and
/// --max-in-flight to `app`, bound to `options` (whose current values are the defaults).
void add_backend_options(CLI::App& app, backend_options& options);

/// Builds the translator the options describe, bound to domain `d` (which must outlive it).
/// Errors: an unknown backend or prompt style, a missing --model or --replay file, a missing
/// API key variable (errc::invalid_input / errc::not_found / errc::io).
[[nodiscard]] result<std::unique_ptr<nlp::translator>> make_translator(
    const backend_options& options, const nlp::domain& d);

}  // namespace cottl::cli
