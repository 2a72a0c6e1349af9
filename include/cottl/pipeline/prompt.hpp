#pragma once
// Few-shot prompts for translating an instruction into LTL, in the paper's variants (CoT-TL,
// Manas et al. 2024, and its ablations): one renderer, the domain's [[example]] entries as shots.

#include <string>
#include <string_view>
#include <vector>

#include "cottl/base/error.hpp"
#include "cottl/llm/backend.hpp"
#include "cottl/nlp/domain.hpp"

namespace cottl::pipeline {

enum class prompt_style : unsigned char {
  cot_tl,         ///< semantic roles + subgoals solved in order + an explanation dictionary
  classical_cot,  ///< a short free-text rationale (Wei et al. 2022)
  io,             ///< instruction and formula only
};

/// "cot-tl", "classical-cot", "io".
[[nodiscard]] const char* to_string(prompt_style s) noexcept;
[[nodiscard]] result<prompt_style> prompt_style_from_string(std::string_view name);

struct prompt_options {
  prompt_style style = prompt_style::cot_tl;
  /// Show semantic roles: the examples' `roles` and, for the query, `query_roles`.
  /// Only the cot-tl style shows roles.
  bool srl = true;
};

/// The keyword that ends every answer (and the stop sequence sent to the model).
inline constexpr std::string_view finish_keyword = "FINISH";

/// The operators a formula may use in `d`'s syntax, as "token meaning" pairs; operator letters
/// that are also proposition names of `d` (CleanUp's `R`) are left out.
[[nodiscard]] std::vector<std::pair<std::string, std::string>> allowed_operators(const nlp::domain& d);

/// The header: the task, the domain's description, the allowed propositions and operators, and
/// the answer format. Sent as the system message.
[[nodiscard]] std::string render_header(const nlp::domain& d, const prompt_options& o);

/// One shot: an example rendered in the style, ending with `FINISH`.
[[nodiscard]] std::string render_example(const nlp::example& e, const prompt_options& o);

/// The user message: every example of `d`, then the query block for `instruction` (with
/// `query_roles`, the bracketed roles, when the style shows roles and it is non-empty).
[[nodiscard]] std::string render_query(const nlp::domain& d, std::string_view instruction,
                                       std::string_view query_roles, const prompt_options& o);

/// The chat messages of the first try: {system: header, user: examples + query}.
[[nodiscard]] std::vector<llm::message> render_prompt(const nlp::domain& d,
                                                      std::string_view instruction,
                                                      std::string_view query_roles,
                                                      const prompt_options& o);

/// The messages of a re-prompt (Algorithm 1): the original messages, the rejected answer, and a
/// user message carrying the checker's message.
[[nodiscard]] std::vector<llm::message> render_retry(const std::vector<llm::message>& original,
                                                     std::string_view rejected_answer,
                                                     std::string_view checker_message);

}  // namespace cottl::pipeline
