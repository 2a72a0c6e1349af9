// The translator: prompt, sample, check and re-prompt, vote.

#include "cottl/pipeline/cot_tl.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "cottl/ltl/print.hpp"
#include "cottl/nlp/srl.hpp"
#include "cottl/pipeline/extract.hpp"
#include "cottl/pipeline/verify.hpp"
#include "cottl/pipeline/vote.hpp"

namespace cottl::pipeline {

namespace {

std::string percent(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f%%", 100.0 * x);
  return buf;
}

struct sample_outcome {
  nlp::sample s;
  ltl::formula value;  ///< null unless accepted
  std::string completion;
};

class llm_translator final : public nlp::translator {
 public:
  llm_translator(const nlp::domain& d, std::shared_ptr<const llm::backend> b, pipeline_options o)
      : domain_(d), backend_(std::move(b)), options_(std::move(o)), labeller_(domain_) {
    options_.samples = std::max(1, options_.samples);
    options_.max_tries = options_.check ? std::max(1, options_.max_tries) : 1;
  }

  std::string_view name() const noexcept override { return backend_->name(); }

  nlp::translation translate(std::string_view instruction) const override {
    const auto start = std::chrono::steady_clock::now();
    nlp::translation t = run(instruction);
    t.latency_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return t;
  }

 private:
  llm::request make_request(std::vector<llm::message> messages, int n) const {
    llm::request r{.model = options_.model, .messages = std::move(messages), .params = options_.sampling};
    r.params.n = n;
    return r;
  }

  void add_usage(nlp::translation& t, const llm::token_usage& u) const {
    t.tokens.requests += u.requests;
    t.tokens.prompt_tokens += u.prompt_tokens;
    t.tokens.completion_tokens += u.completion_tokens;
  }

  /// Checks one sample, re-prompting with the checker's message until it passes or runs out.
  sample_outcome settle(const std::vector<llm::message>& prompt, std::string completion,
                        nlp::translation& t) const {
    sample_outcome out;
    const check_options co{.semantic = options_.check, .bounds = options_.bounds};
    for (int tries = 1;; ++tries) {
      const std::string answer = extract_formula(completion).value_or("");
      const check_result c = check_answer(domain_, answer, co);
      out.s.text = completion;
      out.s.formula = answer;
      out.s.verdict = c.message;
      out.s.tries = tries;
      out.completion = completion;
      if (c.accepted()) {
        out.value = c.value;
        return out;
      }
      if (tries >= options_.max_tries) return out;
      auto retry = backend_->complete(make_request(render_retry(prompt, completion, c.message), 1));
      if (!retry || retry->choices.empty()) {
        out.s.verdict += retry ? "; the re-prompt got no answer"
                               : "; the re-prompt failed: " + retry.error().what();
        return out;
      }
      add_usage(t, retry->usage);
      completion = retry->choices.front().text;
    }
  }

  nlp::translation run(std::string_view instruction) const {
    nlp::translation t;
    std::string roles;
    if (options_.prompt.srl && options_.prompt.style == prompt_style::cot_tl)
      roles = labeller_.label(instruction).bracketed();
    const auto prompt = render_prompt(domain_, instruction, roles, options_.prompt);
    if (!roles.empty()) t.steps.push_back({"roles", roles, ""});

    auto first = backend_->complete(make_request(prompt, options_.samples));
    if (!first) {
      t.failure = first.error();
      return t;
    }
    add_usage(t, first->usage);

    std::vector<sample_outcome> outcomes;
    for (const llm::completion& c : first->choices) outcomes.push_back(settle(prompt, c.text, t));

    std::vector<ltl::formula> valid;
    std::vector<std::size_t> valid_index;
    for (std::size_t i = 0; i < outcomes.size(); ++i) {
      const auto& o = outcomes[i];
      t.samples.push_back(o.s);
      t.steps.push_back({"sample",
                         "sample " + std::to_string(i + 1) + ": " + o.s.verdict + " (" +
                             std::to_string(o.s.tries) + (o.s.tries == 1 ? " try)" : " tries)"),
                         o.value ? ltl::to_string(o.value) : ""});
      if (o.value) {
        valid.push_back(o.value);
        valid_index.push_back(i);
      }
    }
    if (valid.empty()) {
      std::string msg = "no valid answer in " + std::to_string(outcomes.size()) + " sample(s)";
      for (std::size_t i = 0; i < outcomes.size(); ++i)
        msg += (i == 0 ? ": " : "; ") + std::string("sample ") + std::to_string(i + 1) + ": " +
               outcomes[i].s.verdict;
      t.failure = error{errc::model, std::move(msg), ""};
      return t;
    }
    const auto v = vote(valid, {.strict = options_.strict, .style = domain_.style, .bounds = options_.bounds});
    if (!v) {
      t.failure = v.error();
      return t;
    }
    const candidate& win = v->classes[v->winner];
    t.value = win.value;
    t.text = ltl::print(win.value, domain_.style);
    t.confidence = win.share;
    t.reasoning = outcomes[valid_index[win.members.front()]].completion;
    std::string why = std::to_string(v->classes.size()) + " equivalence class(es) among " +
                      std::to_string(valid.size()) + " valid answer(s); the winner has " +
                      percent(win.share);
    if (v->tie) why += ", tie broken by confidence score " + percent(win.score);
    t.steps.push_back({"vote", why, ltl::to_string(win.value)});
    return t;
  }

  nlp::domain domain_;
  std::shared_ptr<const llm::backend> backend_;
  pipeline_options options_;
  nlp::role_labeller labeller_;
};

}  // namespace

std::unique_ptr<nlp::translator> make_llm_translator(const nlp::domain& d,
                                                     std::shared_ptr<const llm::backend> b,
                                                     pipeline_options o) {
  return std::make_unique<llm_translator>(d, std::move(b), std::move(o));
}

}  // namespace cottl::pipeline
