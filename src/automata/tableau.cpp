#include "tableau_internal.hpp"

#include "cottl/base/assert.hpp"

#include <algorithm>
#include <bit>
#include <iterator>
#include <map>
#include <unordered_set>

namespace cottl::automata::detail {

namespace {

using ltl::formula;
using ltl::op;

bool id_less(formula a, formula b) noexcept { return a.id() < b.id(); }

std::vector<formula> merge_next(const std::vector<formula>& a, const std::vector<formula>& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  std::vector<formula> out;
  out.reserve(a.size() + b.size());
  std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out), id_less);
  return out;
}

std::vector<term> product(const std::vector<term>& x, const std::vector<term>& y,
                          bool ignore_labels) {
  std::vector<term> out;
  out.reserve(x.size() * y.size());
  for (const term& a : x) {
    for (const term& b : y) {
      const cube c{a.label.pos | b.label.pos, a.label.neg | b.label.neg};
      if ((c.pos & c.neg) != 0) continue;
      out.push_back(term{c, merge_next(a.next, b.next), a.postponed | b.postponed});
    }
  }
  reduce(out, ignore_labels);
  return out;
}

// `terms` with one more obligation `f` and postponements `p` on each term.
std::vector<term> with_next(std::vector<term> terms, formula f, acc_mask p) {
  for (term& t : terms) {
    const auto at = std::lower_bound(t.next.begin(), t.next.end(), f, id_less);
    if (at == t.next.end() || *at != f) t.next.insert(at, f);
    t.postponed |= p;
  }
  return terms;
}

void append(std::vector<term>& to, const std::vector<term>& from) {
  to.insert(to.end(), from.begin(), from.end());
}

bool weaker(const cube& a, const cube& b) noexcept {
  return (a.pos & ~b.pos) == 0 && (a.neg & ~b.neg) == 0;
}

// Reduces one group of terms that share their successor.
void reduce_group(std::vector<term*>& group, bool ignore_labels) {
  if (ignore_labels) {
    // Keep the terms whose postponement set is minimal (one per set).
    std::stable_sort(group.begin(), group.end(), [](const term* a, const term* b) {
      return std::popcount(a->postponed) < std::popcount(b->postponed);
    });
    std::vector<term*> kept;
    for (term* t : group) {
      bool dominated = false;
      for (const term* k : kept) {
        if ((k->postponed & ~t->postponed) == 0) {
          dominated = true;
          break;
        }
      }
      if (!dominated) kept.push_back(t);
    }
    group = std::move(kept);
    return;
  }
  std::vector<bool> removed(group.size(), false);
  bool changed = true;
  while (changed) {
    changed = false;
    for (std::size_t i = 0; i < group.size(); ++i) {
      if (removed[i]) continue;
      for (std::size_t j = 0; j < group.size(); ++j) {
        if (i == j || removed[j]) continue;
        term& a = *group[i];
        const term& b = *group[j];
        // a dominates b: b can be dropped.
        if (weaker(a.label, b.label) && (a.postponed & ~b.postponed) == 0) {
          removed[j] = true;
          changed = true;
          continue;
        }
        // c&x and c&!x with the same postponements: c.
        if (a.postponed == b.postponed) {
          const std::uint64_t d = a.label.pos ^ b.label.pos;
          if (std::has_single_bit(d) && (a.label.neg ^ b.label.neg) == d &&
              ((a.label.pos & d) != 0) == ((b.label.neg & d) != 0)) {
            a.label.pos &= ~d;
            a.label.neg &= ~d;
            removed[j] = true;
            changed = true;
          }
        }
      }
    }
  }
  std::size_t k = 0;
  for (std::size_t i = 0; i < group.size(); ++i) {
    if (!removed[i]) group[k++] = group[i];
  }
  group.resize(k);
}

// The terms grouped by their successor (the ids of `next`), in a stable order.
std::map<std::vector<std::uint32_t>, std::vector<term*>> by_successor(std::vector<term>& terms) {
  std::map<std::vector<std::uint32_t>, std::vector<term*>> groups;
  for (term& t : terms) {
    std::vector<std::uint32_t> k;
    k.reserve(t.next.size());
    for (const formula f : t.next) k.push_back(f.id());
    groups[std::move(k)].push_back(&t);
  }
  return groups;
}

// Within terms sharing successor: drop b when some a postpones no more and a's literals over
// `ctx` are among b's (its other literals cannot clash with anything to come).
void reduce_in(std::vector<term>& terms, std::uint64_t ctx) {
  if (terms.size() < 2) return;
  auto groups = by_successor(terms);
  std::vector<term> out;
  out.reserve(terms.size());
  for (auto& [k, group] : groups) {
    std::stable_sort(group.begin(), group.end(), [&](const term* a, const term* b) {
      const int la = std::popcount(a->postponed) * 64 + std::popcount((a->label.pos | a->label.neg) & ctx);
      const int lb = std::popcount(b->postponed) * 64 + std::popcount((b->label.pos | b->label.neg) & ctx);
      return la < lb;
    });
    std::vector<term*> kept;
    for (term* t : group) {
      bool dominated = false;
      for (const term* a : kept) {
        if ((a->postponed & ~t->postponed) == 0 && (a->label.pos & ctx & ~t->label.pos) == 0 &&
            (a->label.neg & ctx & ~t->label.neg) == 0) {
          dominated = true;
          break;
        }
      }
      if (!dominated) kept.push_back(t);
    }
    for (term* t : kept) out.push_back(std::move(*t));
  }
  terms = std::move(out);
}

}  // namespace

void reduce(std::vector<term>& terms, bool ignore_labels) {
  if (terms.size() < 2) return;
  auto groups = by_successor(terms);
  std::vector<term> out;
  out.reserve(terms.size());
  for (auto& [k, group] : groups) {
    if (group.size() <= 64 || ignore_labels) reduce_group(group, ignore_labels);
    for (term* t : group) out.push_back(std::move(*t));
  }
  terms = std::move(out);
}

result<tableau> tableau::make(const std::vector<formula>& roots, const limits& bounds,
                              bool emptiness_only) {
  tableau t;
  t.emptiness_only_ = emptiness_only;
  t.max_states_ = bounds.max_states;
  t.deadline_ = std::chrono::steady_clock::now() + bounds.time;
  std::unordered_set<formula> seen;
  std::vector<formula> todo(roots.rbegin(), roots.rend());
  while (!todo.empty()) {
    const formula f = todo.back();
    todo.pop_back();
    if (!seen.insert(f).second) continue;
    if (f.is(op::ap)) {
      if (!t.ap_bit_.contains(f.name())) {
        if (t.aps_.size() == 64) {
          return fail(errc::limit_exceeded,
                      "more than 64 atomic propositions (the automata engine handles at most 64)");
        }
        t.ap_bit_.emplace(f.name(), static_cast<unsigned>(t.aps_.size()));
        t.aps_.push_back(f.name());
      }
      continue;
    }
    if (f.is(op::until) || f.is(op::strong_release) || f.is(op::eventually)) {
      if (t.eventualities_.size() == 64) {
        return fail(errc::limit_exceeded,
                    "more than 64 distinct U/M/F subformulas (acceptance sets are limited to 64)");
      }
      t.eventualities_.emplace(f, static_cast<unsigned>(t.eventualities_.size()));
    }
    const auto ops = f.operands();
    for (auto it = ops.rbegin(); it != ops.rend(); ++it) todo.push_back(*it);
  }
  return t;
}

const std::vector<term>& tableau::expand(formula f) {
  if (auto it = memo_.find(f); it != memo_.end()) return it->second;
  std::vector<term> r;
  switch (f.kind()) {
    case op::tt: r.push_back(term{}); break;
    case op::ff: break;
    case op::ap: r.push_back(term{cube{std::uint64_t{1} << ap_bit_.at(f.name()), 0}, {}, 0}); break;
    case op::neg:
      COTTL_ASSERT(f[0].is(op::ap), "tableau formulas are in negation normal form");
      r.push_back(term{cube{0, std::uint64_t{1} << ap_bit_.at(f[0].name())}, {}, 0});
      break;
    case op::next: r.push_back(term{cube{}, {f[0]}, 0}); break;
    case op::conj: {
      r = expand(f[0]);
      for (std::size_t i = 1; i < f.arity() && !r.empty(); ++i) r = product(r, expand(f[i]), false);
      break;
    }
    case op::disj:
      for (const formula g : f.operands()) append(r, expand(g));
      reduce(r);
      break;
    case op::eventually: {
      r = expand(f[0]);
      r.push_back(term{cube{}, {f}, acc_mask{1} << eventualities_.at(f)});
      reduce(r);
      break;
    }
    case op::always: r = with_next(expand(f[0]), f, 0); break;
    case op::until: {
      r = expand(f[1]);
      append(r, with_next(expand(f[0]), f, acc_mask{1} << eventualities_.at(f)));
      reduce(r);
      break;
    }
    case op::weak_until: {
      r = expand(f[1]);
      append(r, with_next(expand(f[0]), f, 0));
      reduce(r);
      break;
    }
    case op::release: {  // b & (a | X(a R b))
      const std::vector<term>& b = expand(f[1]);
      r = product(b, expand(f[0]), false);
      append(r, with_next(b, f, 0));
      reduce(r);
      break;
    }
    case op::strong_release: {  // b & (a | X(a M b)), postponing
      const std::vector<term>& b = expand(f[1]);
      r = product(b, expand(f[0]), false);
      append(r, with_next(b, f, acc_mask{1} << eventualities_.at(f)));
      reduce(r);
      break;
    }
    default: COTTL_ASSERT(false, "tableau formulas are in negation normal form");
  }
  return memo_.emplace(f, std::move(r)).first->second;
}

std::uint64_t tableau::ap_mask(formula f) {
  if (f.is(op::ap)) return std::uint64_t{1} << ap_bit_.at(f.name());
  if (f.arity() == 0) return 0;
  if (auto it = ap_masks_.find(f); it != ap_masks_.end()) return it->second;
  std::uint64_t m = 0;
  for (const formula g : f.operands()) m |= ap_mask(g);
  ap_masks_.emplace(f, m);
  return m;
}

const std::vector<term>& tableau::expand_in(formula f, std::uint64_t ctx) {
  if (f.arity() == 0 || f.is_literal() || f.is(op::next)) return expand(f);
  const std::pair<std::uint32_t, std::uint64_t> key{f.id(), ctx};
  if (auto it = ctx_memo_.find(key); it != ctx_memo_.end()) return it->second;
  std::vector<term> r;
  auto prod = [&](const std::vector<term>& x, const std::vector<term>& y, std::uint64_t c) {
    std::vector<term> out = product(x, y, false);
    reduce_in(out, c);
    return out;
  };
  switch (f.kind()) {
    case op::conj: {
      const std::size_t n = f.arity();
      std::vector<std::uint64_t> masks(n), after(n + 1, 0);
      for (std::size_t i = 0; i < n; ++i) masks[i] = ap_mask(f[i]);
      for (std::size_t i = n; i-- > 0;) after[i] = after[i + 1] | masks[i];
      std::uint64_t before = 0;
      for (std::size_t i = 0; i < n; ++i) {
        // Operand i meets the operands before it, those after it, and the context.
        const std::vector<term>& e = expand_in(f[i], ctx | before | after[i + 1]);
        r = i == 0 ? e : prod(r, e, ctx | after[i + 1]);
        if (i == 0) reduce_in(r, ctx | after[1]);
        before |= masks[i];
        if (r.empty()) break;
      }
      break;
    }
    case op::disj:
      for (const formula g : f.operands()) append(r, expand_in(g, ctx));
      reduce_in(r, ctx);
      break;
    case op::eventually:
      r = expand_in(f[0], ctx);
      r.push_back(term{cube{}, {f}, acc_mask{1} << eventualities_.at(f)});
      reduce_in(r, ctx);
      break;
    case op::always: r = with_next(expand_in(f[0], ctx), f, 0); break;
    case op::until:
    case op::weak_until: {
      r = expand_in(f[1], ctx);
      const acc_mask p = f.is(op::until) ? acc_mask{1} << eventualities_.at(f) : 0;
      append(r, with_next(expand_in(f[0], ctx), f, p));
      reduce_in(r, ctx);
      break;
    }
    case op::release:
    case op::strong_release: {
      const std::vector<term>& b = expand_in(f[1], ctx | ap_mask(f[0]));
      r = prod(b, expand_in(f[0], ctx | ap_mask(f[1])), ctx);
      const acc_mask p = f.is(op::strong_release) ? acc_mask{1} << eventualities_.at(f) : 0;
      append(r, with_next(expand_in(f[1], ctx), f, p));
      reduce_in(r, ctx);
      break;
    }
    default: COTTL_ASSERT(false, "tableau formulas are in negation normal form");
  }
  return ctx_memo_.emplace(key, std::move(r)).first->second;
}

result<void> tableau::check_time() {
  if ((++tick_ & 255u) == 0 && std::chrono::steady_clock::now() > deadline_) {
    return fail(errc::timeout, "time limit reached while exploring the automaton (" +
                                   std::to_string(states_.size()) + " states)");
  }
  return {};
}

result<std::uint32_t> tableau::state(formula f) {
  if (auto it = ids_.find(f); it != ids_.end()) return it->second;
  if (states_.size() >= max_states_) {
    return fail(errc::limit_exceeded,
                "state limit reached (" + std::to_string(max_states_) + " states)");
  }
  const auto id = static_cast<std::uint32_t>(states_.size());
  ids_.emplace(f, id);
  states_.push_back(state_data{f, false, {}});
  return id;
}

result<const std::vector<tableau_edge>*> tableau::successors(std::uint32_t s) {
  if (states_[s].expanded) return &states_[s].out;
  COTTL_RETURN_IF_ERROR(check_time());
  // Copy: expand() may grow memo_, but element references stay valid; states_ may not.
  // Emptiness only: literals matter only while other conjuncts may still clash with them.
  const std::vector<term>* terms =
      emptiness_only_ ? &expand_in(states_[s].f, 0) : &expand(states_[s].f);
  std::vector<tableau_edge> out;
  out.reserve(terms->size());
  const acc_mask all = all_acc();
  for (const term& t : *terms) {
    const formula dst = t.next.empty() ? formula::tt() : formula::conj(t.next);
    if (dst.is(op::ff)) continue;
    COTTL_ASSIGN_OR_RETURN(const std::uint32_t d, state(dst));
    out.push_back(tableau_edge{d, t.label, all & ~t.postponed});
  }
  states_[s].out = std::move(out);
  states_[s].expanded = true;
  return &states_[s].out;
}

ltl::letter tableau::letter_of(const cube& c) const {
  ltl::letter l;
  for (std::size_t i = 0; i < aps_.size(); ++i) {
    if ((c.pos >> i) & 1u) l.insert(aps_[i]);
  }
  return l;
}

}  // namespace cottl::automata::detail
