// Voting by equivalence class.

#include "cottl/pipeline/vote.hpp"

#include <algorithm>
#include <cstdio>
#include <set>

#include "cottl/automata/check.hpp"

namespace cottl::pipeline {

namespace {

/// Propositions by name and operators by kind, as strings so that they share one set.
void symbols(ltl::formula f, std::set<std::string>& out) {
  if (f.is(ltl::op::ap)) {
    out.insert("ap:" + f.name());
    return;
  }
  out.insert(std::string("op:") + ltl::to_string(f.kind()));
  for (ltl::formula g : f.operands()) symbols(g, out);
}

}  // namespace

double confidence_score(ltl::formula f, std::span<const ltl::formula> answers) {
  if (answers.empty()) return 0.0;
  std::set<std::string> mine;
  symbols(f, mine);
  if (mine.empty()) return 0.0;
  std::vector<std::set<std::string>> theirs(answers.size());
  for (std::size_t i = 0; i < answers.size(); ++i) symbols(answers[i], theirs[i]);
  double total = 0.0;
  for (const auto& s : mine) {
    std::size_t in = 0;
    for (const auto& t : theirs) in += t.count(s);
    total += static_cast<double>(in) / static_cast<double>(answers.size());
  }
  return total / static_cast<double>(mine.size());
}

result<vote_result> vote(std::span<const ltl::formula> answers, const vote_options& o) {
  if (answers.empty()) return fail(errc::invalid_input, "no answers to vote on");
  vote_result r;
  for (std::size_t i = 0; i < answers.size(); ++i) {
    bool placed = false;
    for (candidate& c : r.classes) {
      bool same = c.value == answers[i];
      if (!same) {
        const auto eq = automata::equivalent(c.value, answers[i], o.bounds);
        same = eq && eq->equivalent;
      }
      if (same) {
        c.members.push_back(i);
        placed = true;
        break;
      }
    }
    if (!placed) r.classes.push_back({answers[i], {i}, 0.0, 0.0});
  }
  const double k = static_cast<double>(answers.size());
  for (candidate& c : r.classes) {
    c.share = static_cast<double>(c.members.size()) / k;
    c.score = confidence_score(c.value, answers);
  }
  std::stable_sort(r.classes.begin(), r.classes.end(), [](const candidate& a, const candidate& b) {
    if (a.members.size() != b.members.size()) return a.members.size() > b.members.size();
    return a.members.front() < b.members.front();
  });
  const std::size_t top = r.classes.front().members.size();
  std::size_t tied = 0;
  while (tied < r.classes.size() && r.classes[tied].members.size() == top) ++tied;
  r.tie = tied > 1;
  r.winner = 0;
  if (r.tie) {
    if (o.strict) {
      std::string msg = "ambiguous: no majority among " + std::to_string(answers.size()) +
                        " answers; candidates:";
      for (const candidate& c : r.classes) {
        char share[32];
        std::snprintf(share, sizeof share, "%.0f%%", 100.0 * c.share);
        msg += " `" + ltl::print(c.value, o.style) + "` (" + share + ")";
        if (&c != &r.classes.back()) msg += ",";
      }
      return fail(errc::model, std::move(msg));
    }
    for (std::size_t i = 1; i < tied; ++i)
      if (r.classes[i].score > r.classes[r.winner].score + 1e-12) r.winner = i;
  }
  return r;
}

}  // namespace cottl::pipeline
