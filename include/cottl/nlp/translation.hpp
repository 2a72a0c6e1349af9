#pragma once
// The one interface every translator backend implements (the offline rules translator, the
// language-model pipeline, replay), and the result it returns.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cottl/base/error.hpp"
#include "cottl/ltl/formula.hpp"

namespace cottl::nlp {

/// One step of the chain of thought.
struct step {
  std::string kind;     ///< "roles", "subgoal", "relation", "compose", "check", ...
  std::string text;     ///< what the step says, in words
  std::string formula;  ///< the formula it produces in Spot syntax, when it produces one
};

/// One language-model sample (empty for the rules backend).
struct sample {
  std::string text;     ///< the completion
  std::string formula;  ///< the extracted formula, domain syntax ("" when none)
  std::string verdict;  ///< "ok", or the checker's message
  int tries = 0;
};

struct usage {
  std::size_t requests = 0;
  std::size_t prompt_tokens = 0;
  std::size_t completion_tokens = 0;
};

struct translation {
  ltl::formula value;       ///< null when there is no answer
  std::string text;         ///< `value` in the domain's syntax ("" when none)
  double confidence = 0.0;  ///< 0 to 1
  std::vector<step> steps;
  std::string reasoning;    ///< the chain of thought as text
  std::optional<error> failure;  ///< set exactly when there is no answer
  std::vector<sample> samples;
  usage tokens;
  double latency_ms = 0.0;
};

/// A translator is bound to one domain when it is made. `translate` is thread-safe and never
/// throws; a failure is reported in `translation::failure`.
class translator {
 public:
  virtual ~translator() = default;
  /// The backend's name ("rules", "openai", "replay").
  [[nodiscard]] virtual std::string_view name() const noexcept = 0;
  [[nodiscard]] virtual translation translate(std::string_view instruction) const = 0;
};

}  // namespace cottl::nlp
