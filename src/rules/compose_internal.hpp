#pragma once
// The composition behind the rules translator: semantic roles -> subgoals -> relations ->
// formula, with the steps that explain it.

#include <optional>
#include <vector>

#include "cottl/base/error.hpp"
#include "cottl/ltl/formula.hpp"
#include "cottl/nlp/domain.hpp"
#include "cottl/nlp/ground.hpp"
#include "cottl/nlp/srl.hpp"
#include "cottl/nlp/translation.hpp"
#include "cottl/rules/conventions.hpp"

namespace cottl::rules::detail {

struct plan {
  ltl::formula value;  ///< null on failure
  std::vector<nlp::step> steps;
  double confidence = 0.0;
  std::optional<error> failure;
};

/// Composes the formula for one labelled instruction. `g` re-grounds composed phrases
/// ("chair to the blue room") when a carried object reaches a destination.
[[nodiscard]] plan make_plan(const nlp::labelling& l, const nlp::domain& d,
                             const conventions& c, const nlp::grounder& g);

}  // namespace cottl::rules::detail
