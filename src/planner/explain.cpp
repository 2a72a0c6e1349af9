// Why there is no plan: cheap structural arguments over the formula's top-level conjuncts and
// the map's graph, tried in order from the most specific; a generic statement otherwise.

#include <algorithm>
#include <deque>
#include <map>
#include <optional>

#include "cottl/automata/check.hpp"
#include "cottl/ltl/lasso.hpp"
#include "cottl/ltl/print.hpp"
#include "cottl/ltl/rewrite.hpp"
#include "cottl/planner/plan.hpp"

namespace cottl::planner {

namespace {

bool holds_in(ltl::formula g, const region& r) {
  return ltl::holds(g, ltl::lasso{{}, {r.propositions}});
}

std::string quote(const std::string& s) { return "'" + s + "'"; }

std::string list(const map& m, const std::vector<std::uint32_t>& regions, std::size_t most = 6) {
  std::string out;
  for (std::size_t i = 0; i < regions.size() && i < most; ++i) {
    out += (i == 0 ? "" : ", ") + m.regions[regions[i]].id;
  }
  if (regions.size() > most) out += ", … (" + std::to_string(regions.size()) + " regions)";
  return out;
}

// Regions reachable from `from` through regions that satisfy `ok` (the sources included only if
// they satisfy it too).
std::vector<bool> closure(const map& m, const std::vector<std::uint32_t>& from,
                          const std::vector<bool>& ok) {
  std::vector<bool> seen(m.regions.size(), false);
  std::deque<std::uint32_t> queue;
  for (std::uint32_t r : from) {
    if (ok[r] && !seen[r]) {
      seen[r] = true;
      queue.push_back(r);
    }
  }
  while (!queue.empty()) {
    const std::uint32_t r = queue.front();
    queue.pop_front();
    for (const arc& a : m.out[r]) {
      if (ok[a.to] && !seen[a.to]) {
        seen[a.to] = true;
        queue.push_back(a.to);
      }
    }
  }
  return seen;
}

struct invariant {
  ltl::formula condition;
  std::string source;  // the conjunct it comes from
};

// The boolean part of a formula that must hold at the instant it is required, and the F-nested
// rest to be reached afterwards: F (a & F (b & c)) gives the chain [a, b & c].
void chain_of(ltl::formula g, std::vector<ltl::formula>& chain) {
  std::vector<ltl::formula> now;
  std::optional<ltl::formula> later;
  const auto parts = g.is(ltl::op::conj) ? std::vector<ltl::formula>(g.operands().begin(), g.operands().end())
                                         : std::vector<ltl::formula>{g};
  for (ltl::formula p : parts) {
    if (p.is_boolean()) {
      now.push_back(p);
    } else if (p.is(ltl::op::eventually) && !later) {
      later = p[0];
    }
  }
  chain.push_back(now.empty() ? ltl::formula::tt() : ltl::formula::conj(now));
  if (later) chain_of(*later, chain);
}

const char* symbol(ltl::op k) {
  switch (k) {
    case ltl::op::neg: return "!";
    case ltl::op::next: return "X ";
    case ltl::op::eventually: return "F ";
    case ltl::op::always: return "G ";
    case ltl::op::conj: return " & ";
    case ltl::op::disj: return " | ";
    case ltl::op::implies: return " -> ";
    case ltl::op::iff: return " <-> ";
    case ltl::op::exclusive_or: return " xor ";
    case ltl::op::until: return " U ";
    case ltl::op::release: return " R ";
    case ltl::op::weak_until: return " W ";
    case ltl::op::strong_release: return " M ";
    default: return "";
  }
}

}  // namespace

std::string readable(ltl::formula f) {
  switch (f.kind()) {
    case ltl::op::tt: return "true";
    case ltl::op::ff: return "false";
    case ltl::op::ap: return ltl::bare_name_ok(f.name()) ? f.name() : "\"" + f.name() + "\"";
    default: break;
  }
  if (f.arity() == 1) {
    const ltl::formula g = f[0];
    const bool wrap = g.arity() > 1;
    return std::string(symbol(f.kind())) + (wrap ? "(" + readable(g) + ")" : readable(g));
  }
  std::string out;
  for (std::size_t i = 0; i < f.arity(); ++i) {
    const ltl::formula g = f[i];
    const bool wrap = g.arity() > 1;
    if (i > 0) out += symbol(f.kind());
    out += wrap ? "(" + readable(g) + ")" : readable(g);
  }
  return out;
}

std::string explain_no_plan(const map& m, ltl::formula f, const plan_options& options) {
  const automata::limits& bounds = options.search.bounds;
  const std::string formula_text = readable(f);
  if (auto sat = automata::satisfiable(f, bounds); sat && !*sat) {
    return "the formula " + formula_text + " is unsatisfiable: no sequence of places satisfies it";
  }
  const std::size_t n = m.regions.size();
  const std::vector<bool> everything(n, true);
  const std::vector<bool> reachable = closure(m, {m.start}, everything);

  // A proposition the formula cannot do without, that no reachable region has.
  std::vector<std::string> absent;
  for (const std::string& p : ltl::atomic_propositions(f)) {
    bool found = false;
    for (std::size_t r = 0; r < n && !found; ++r) found = reachable[r] && m.regions[r].propositions.contains(p);
    if (!found) absent.push_back(p);
  }
  for (const std::string& p : absent) {
    const ltl::formula without = ltl::substitute(f, {{p, ltl::formula::ff()}});
    auto sat = automata::satisfiable(without, bounds);
    if (!sat || *sat) continue;
    std::vector<std::uint32_t> having;
    for (std::uint32_t r = 0; r < n; ++r) {
      if (m.regions[r].propositions.contains(p)) having.push_back(r);
    }
    if (having.empty()) {
      return "the formula requires " + p + " and no region of the map has it";
    }
    return "the formula requires " + p + " and no region with it (" + list(m, having) +
           ") can be reached from the start " + quote(m.regions[m.start].id);
  }

  // Invariants (G of a boolean condition) and what they forbid.
  const auto conjuncts = f.is(ltl::op::conj)
                             ? std::vector<ltl::formula>(f.operands().begin(), f.operands().end())
                             : std::vector<ltl::formula>{f};
  std::vector<invariant> invariants;
  for (ltl::formula c : conjuncts) {
    if (c.is(ltl::op::always) && c[0].is_boolean()) invariants.push_back({c[0], readable(c)});
    if (c.is_boolean()) {
      if (!holds_in(c, m.regions[m.start])) {
        return "the start region " + quote(m.regions[m.start].id) + " does not satisfy " +
               readable(c) + ", which the formula requires at the start";
      }
    }
  }
  std::vector<bool> allowed(n, true);
  for (std::uint32_t r = 0; r < n; ++r) {
    for (const invariant& inv : invariants) allowed[r] = allowed[r] && holds_in(inv.condition, m.regions[r]);
  }
  for (const invariant& inv : invariants) {
    if (!holds_in(inv.condition, m.regions[m.start])) {
      return "the start region " + quote(m.regions[m.start].id) + " violates " + inv.source;
    }
  }

  // Targets the formula must reach, in order, and whether the forbidden regions cut them off.
  for (ltl::formula c : conjuncts) {
    std::vector<ltl::formula> chain;
    std::optional<ltl::formula> guard;
    if (c.is(ltl::op::eventually)) {
      chain_of(c[0], chain);
    } else if (c.is(ltl::op::until) && c[0].is_boolean()) {
      guard = c[0];
      chain_of(c[1], chain);
    } else {
      continue;
    }
    std::vector<std::uint32_t> from{m.start};
    for (std::size_t step = 0; step < chain.size(); ++step) {
      const ltl::formula target = chain[step];
      std::vector<bool> ok = allowed;
      std::vector<bool> target_ok(n, false);
      for (std::uint32_t r = 0; r < n; ++r) target_ok[r] = allowed[r] && holds_in(target, m.regions[r]);
      if (guard && step == 0) {
        // Before the target is reached every instant satisfies the guard.
        for (std::uint32_t r = 0; r < n; ++r) ok[r] = target_ok[r] || (allowed[r] && holds_in(*guard, m.regions[r]));
      }
      const std::vector<bool> within = closure(m, from, ok);
      std::vector<std::uint32_t> hits;
      for (std::uint32_t r = 0; r < n; ++r) {
        if (within[r] && target_ok[r]) hits.push_back(r);
      }
      if (!hits.empty()) {
        from = hits;
        continue;
      }
      const std::string what = readable(target);
      const std::string where = step == 0 ? "the start " + quote(m.regions[m.start].id)
                                          : "the regions where " + readable(chain[step - 1]) + " holds";
      const std::vector<bool> free = closure(m, from, everything);
      std::vector<std::uint32_t> free_hits;
      for (std::uint32_t r = 0; r < n; ++r) {
        if (free[r] && holds_in(target, m.regions[r])) free_hits.push_back(r);
      }
      if (free_hits.empty()) {
        return "no region where " + what + " holds can be reached from " + where + " (needed by " +
               readable(c) + ")";
      }
      // The forbidden regions on the border of what can be reached.
      std::vector<std::uint32_t> blockers;
      std::vector<std::string> rules;
      for (std::uint32_t r = 0; r < n; ++r) {
        if (!within[r]) continue;
        for (const arc& a : m.out[r]) {
          if (within[a.to] || std::find(blockers.begin(), blockers.end(), a.to) != blockers.end()) continue;
          blockers.push_back(a.to);
          for (const invariant& inv : invariants) {
            if (!holds_in(inv.condition, m.regions[a.to]) &&
                std::find(rules.begin(), rules.end(), inv.source) == rules.end()) {
              rules.push_back(inv.source);
            }
          }
          if (guard && step == 0 && !holds_in(*guard, m.regions[a.to]) &&
              std::find(rules.begin(), rules.end(), readable(c)) == rules.end()) {
            rules.push_back(readable(c));
          }
        }
      }
      std::sort(blockers.begin(), blockers.end());
      std::string forbidding;
      for (std::size_t i = 0; i < rules.size(); ++i) forbidding += (i == 0 ? "" : " and ") + rules[i];
      return "every path from " + where + " to a region where " + what + " holds (" +
             list(m, free_hits) + ") passes through " + list(m, blockers) + ", which " +
             (forbidding.empty() ? std::string("the formula") : forbidding) +
             (blockers.size() == 1 ? " forbids" : " forbid");
    }
  }
  return "no run of the map satisfies " + formula_text + ": the product of the map (" +
         std::to_string(n) + " regions) with the formula's automaton has no reachable cycle that "
         "meets every acceptance condition (the formula needs something the map cannot repeat or "
         "order that way)";
}

}  // namespace cottl::planner
