#pragma once
// The CoT-TL pipeline (Manas et al., IROS 2024) as a translator: a few-shot prompt with the
// instruction's semantic roles, k samples from a language model, each answer extracted and
// model-checked, a rejected answer re-prompted with the checker's message (Algorithm 1), and a
// vote by LTL equivalence between the valid answers.

#include <memory>
#include <string>

#include "cottl/automata/tgba.hpp"
#include "cottl/llm/backend.hpp"
#include "cottl/nlp/domain.hpp"
#include "cottl/nlp/translation.hpp"
#include "cottl/pipeline/prompt.hpp"

namespace cottl::pipeline {

struct pipeline_options {
  std::string model{};
  prompt_options prompt{};
  /// Temperature, max tokens, stop and seed of every request (`n` is set by the pipeline).
  llm::sampling sampling{};
  int samples = 3;    ///< k, the samples voted on (asked for in one request with n = k)
  int max_tries = 5;  ///< per sample, the first try included; then the sample is an error
  bool check = true;  ///< false: parse and propositions only, no re-prompts
  bool strict = false;  ///< a tie between classes is an ambiguity error
  automata::limits bounds{.max_states = 200'000, .time = std::chrono::milliseconds{5'000}};
};

/// A translator over `b` for domain `d` (copied). Its name is the backend's. `translate` fills
/// every field of nlp::translation: `steps` has one "sample" step per sample and a "vote" step;
/// `reasoning` is the winning answer's completion; `samples[i].verdict` is "ok" or the
/// checker's last message. Failures (in `translation::failure`): the backend's error on the
/// first request; errc::model when no sample is valid after its tries, or for a strict tie.
[[nodiscard]] std::unique_ptr<nlp::translator> make_llm_translator(
    const nlp::domain& d, std::shared_ptr<const llm::backend> b, pipeline_options o);

}  // namespace cottl::pipeline
