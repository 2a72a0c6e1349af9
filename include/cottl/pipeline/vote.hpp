#pragma once
// Self-consistency (Wang et al. 2023) over the valid answers of k samples, grouped by LTL
// equivalence rather than by string, with the CoT-TL paper's confidence score to break ties.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "cottl/automata/tgba.hpp"
#include "cottl/base/error.hpp"
#include "cottl/ltl/formula.hpp"
#include "cottl/ltl/print.hpp"

namespace cottl::pipeline {

/// One equivalence class of answers.
struct candidate {
  ltl::formula value{};              ///< the first answer of the class
  std::vector<std::size_t> members{};///< indices into the answers, ascending
  double share = 0.0;                ///< members / answers
  double score = 0.0;                ///< confidence_score of `value`
};

struct vote_result {
  std::vector<candidate> classes{};///< largest first; ties by first member
  std::size_t winner = 0;          ///< index into `classes`
  bool tie = false;                ///< several classes were largest; the score decided
};

struct vote_options {
  bool strict = false;  ///< a tie is an errc::model ambiguity error listing the candidates
  ltl::notation style = ltl::notation::spot;  ///< how the error message prints candidates
  automata::limits bounds{.max_states = 200'000, .time = std::chrono::milliseconds{5'000}};
};

/// The paper's confidence score of `f` among `answers`: the mean, over the propositions and
/// operators occurring in `f`, of the fraction of answers in which each occurs. In [0, 1].
[[nodiscard]] double confidence_score(ltl::formula f, std::span<const ltl::formula> answers);

/// Groups `answers` (valid formulas, at least one) by equivalence; the largest class wins, and
/// among equally large classes the highest confidence score (then the earliest). An equivalence
/// check that hits the bounds counts as "not equivalent".
[[nodiscard]] result<vote_result> vote(std::span<const ltl::formula> answers,
                                       const vote_options& o = {});

}  // namespace cottl::pipeline
