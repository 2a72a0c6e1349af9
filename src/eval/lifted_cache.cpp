#include "cottl/eval/lifted_cache.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "cottl/ltl/rewrite.hpp"

namespace cottl::eval {

lifted_instruction lift_instruction(std::string_view instruction, const nlp::grounder& g) {
  const nlp::grounding gr = g.ground(instruction);
  lifted_instruction out;
  std::map<std::string, std::size_t> slot;  // proposition -> placeholder index
  std::size_t t = 0;
  std::size_t m = 0;
  auto append = [&out](std::string_view word) {
    if (!out.text.empty()) out.text += ' ';
    out.text += word;
  };
  while (t < gr.tokens.size()) {
    while (m < gr.mentions.size() && gr.mentions[m].last <= t) ++m;
    if (m < gr.mentions.size() && gr.mentions[m].first == t && gr.mentions[m].last > t) {
      const std::string& p = gr.mentions[m].proposition;
      auto [it, fresh] = slot.try_emplace(p, out.names.size());
      if (fresh) out.names.push_back(p);
      append("<" + ltl::placeholder(it->second) + ">");
      t = gr.mentions[m].last;
      continue;
    }
    append(gr.tokens[t].norm.empty() ? gr.tokens[t].text : gr.tokens[t].norm);
    ++t;
  }
  return out;
}

std::optional<ltl::formula> lift_prediction(ltl::formula prediction, const lifted_instruction& l) {
  std::map<std::string, std::string, std::less<>> names;
  for (std::size_t i = 0; i < l.names.size(); ++i) names[l.names[i]] = ltl::placeholder(i);
  std::set<std::string, std::less<>> placeholders;
  for (std::size_t i = 0; i < l.names.size() + 64; ++i) placeholders.insert(ltl::placeholder(i));
  for (const std::string& p : ltl::atomic_propositions(prediction)) {
    // A proposition the instruction does not mention was inferred from the words around the
    // mentions, which every instruction with this lifted text shares: it stays as it is. Only
    // a name that reads as a placeholder could be confused, so such answers are not cached.
    if (!names.contains(p) && placeholders.contains(p)) return std::nullopt;
  }
  return ltl::rename(prediction, names);
}

ltl::formula unlift_prediction(ltl::formula shape, const lifted_instruction& l) {
  std::map<std::string, std::string, std::less<>> names;
  for (std::size_t i = 0; i < l.names.size(); ++i) names[ltl::placeholder(i)] = l.names[i];
  return ltl::rename(shape, names);
}

std::optional<cache_hit> lifted_cache::lookup_or_claim(const std::string& key, int run) {
  std::unique_lock lock(mutex_);
  const auto k = std::make_pair(key, run);
  for (;;) {
    if (const auto it = entries_.find(k); it != entries_.end()) return it->second;
    if (!claimed_.contains(k)) {
      claimed_[k] = true;
      return std::nullopt;
    }
    changed_.wait(lock);
  }
}

void lifted_cache::fulfil(const std::string& key, int run, cache_hit hit) {
  {
    std::lock_guard lock(mutex_);
    const auto k = std::make_pair(key, run);
    entries_.emplace(k, std::move(hit));
    claimed_.erase(k);
  }
  changed_.notify_all();
}

void lifted_cache::abandon(const std::string& key, int run) {
  {
    std::lock_guard lock(mutex_);
    claimed_.erase(std::make_pair(key, run));
  }
  changed_.notify_all();
}

void lifted_cache::preload(const std::string& key, int run, cache_hit hit) {
  std::lock_guard lock(mutex_);
  entries_.emplace(std::make_pair(key, run), std::move(hit));
}

std::size_t lifted_cache::size() const {
  std::lock_guard lock(mutex_);
  return entries_.size();
}

}  // namespace cottl::eval
