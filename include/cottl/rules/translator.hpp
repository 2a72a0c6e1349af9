#pragma once
// The offline translator: a deterministic chain of thought from semantic roles to LTL
// (key propositions and roles -> one subgoal per clause -> relations -> composed formula),
// every answer checked with the automata core. No model, no key, no network.

#include <memory>
#include <string_view>

#include "cottl/base/error.hpp"
#include "cottl/nlp/domain.hpp"
#include "cottl/nlp/srl.hpp"
#include "cottl/nlp/translation.hpp"
#include "cottl/rules/conventions.hpp"

namespace cottl::rules {

struct translator_options {
  /// Learn conventions the domain leaves unset from its `[[example]]` pairs.
  bool learn_from_examples = true;
  /// Check each answer with the automata core (satisfiable, not a tautology).
  bool check = true;
};

/// The `rules` backend. Bound to one domain, which must outlive it. `translate` is const,
/// thread-safe and never throws.
class rules_translator final : public nlp::translator {
 public:
  /// Builds the translator; errors come from the domain's `[conventions]`.
  [[nodiscard]] static result<std::unique_ptr<rules_translator>> make(
      const nlp::domain& d, const translator_options& options = {});

  [[nodiscard]] std::string_view name() const noexcept override { return "rules"; }
  [[nodiscard]] nlp::translation translate(std::string_view instruction) const override;

  /// The semantic roles the translation starts from.
  [[nodiscard]] nlp::labelling label(std::string_view instruction) const {
    return labeller_.label(instruction);
  }
  [[nodiscard]] const conventions& domain_conventions() const noexcept { return conventions_; }

  rules_translator(const nlp::domain& d, conventions c, const translator_options& options);

 private:
  [[nodiscard]] nlp::translation compose(const nlp::labelling& l) const;

  const nlp::domain& domain_;
  nlp::role_labeller labeller_;
  conventions conventions_;
  translator_options options_;
};

}  // namespace cottl::rules
