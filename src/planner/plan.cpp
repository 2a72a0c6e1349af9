#include "cottl/planner/plan.hpp"

#include <algorithm>
#include <set>
#include <unordered_map>

#include "cottl/ltl/lasso.hpp"
#include "cottl/ltl/print.hpp"

namespace cottl::planner {

namespace {

// Which instants serve which obligations: starting from "f holds at 0", each obligation is pushed
// down to the positions that discharge it (the first witness of an F or U; every position of a
// G, folded onto one turn of the loop). Positions past the end repeat the loop.
class tracer {
 public:
  tracer(const ltl::lasso& w, lasso_plan& out) : word_(w), out_(out) {
    n_ = w.prefix.size();
    k_ = w.loop.size();
  }

  void require(ltl::formula f, std::size_t i) {
    i = normal(i);
    if (!done_.insert({f.id(), i}).second) return;
    switch (f.kind()) {
      case ltl::op::conj:
        for (ltl::formula g : f.operands()) require(g, i);
        return;
      case ltl::op::disj:
        for (ltl::formula g : f.operands()) {
          if (truth(g, i)) {
            require(g, i);
            return;
          }
        }
        return;
      case ltl::op::next:
        require(f[0], i + 1);
        return;
      case ltl::op::eventually:
        if (const auto j = first(f[0], i)) {
          note(*j, "fulfils " + text(f));
          require(f[0], *j);
        }
        return;
      case ltl::op::until:
      case ltl::op::weak_until:
        if (const auto j = first(f[1], i)) {
          note(*j, "fulfils " + text(f));
          require(f[1], *j);
          for (std::size_t p = i; p < *j; ++p) require(f[0], p);
        } else {
          every(f[0], i);
        }
        return;
      case ltl::op::strong_release:
      case ltl::op::release: {
        // b holds until (and including) the instant where a & b holds.
        const ltl::formula both = ltl::formula::conj(f[0], f[1]);
        if (const auto j = first(both, i)) {
          if (f.is(ltl::op::strong_release)) note(*j, "fulfils " + text(f));
          for (std::size_t p = i; p <= *j; ++p) require(f[1], p);
        } else {
          every(f[1], i);
        }
        return;
      }
      case ltl::op::always:
        every(f[0], i);
        return;
      default:
        return;  // literals, constants, -> <-> xor: nothing to discharge
    }
  }

 private:
  [[nodiscard]] std::size_t normal(std::size_t i) const {
    return i < n_ + k_ ? i : n_ + (i - n_) % k_;
  }
  [[nodiscard]] bool truth(ltl::formula f, std::size_t i) {
    auto it = cache_.find(f);
    if (it == cache_.end()) it = cache_.emplace(f, ltl::holds_at(f, word_)).first;
    return it->second[normal(i)];
  }
  [[nodiscard]] std::optional<std::size_t> first(ltl::formula f, std::size_t i) {
    for (std::size_t j = i; j < i + n_ + k_ + 1; ++j) {
      if (truth(f, j)) return j;
    }
    return std::nullopt;
  }
  void every(ltl::formula g, std::size_t i) {
    if (g.is_boolean()) {
      const std::string t = "G " + text(g);
      if (std::find(out_.invariants.begin(), out_.invariants.end(), t) == out_.invariants.end()) {
        out_.invariants.push_back(t);
      }
      return;
    }
    const std::size_t end = std::max(i, n_) + k_;
    for (std::size_t p = i; p < end; ++p) require(g, p);
  }
  void note(std::size_t i, std::string what) {
    i = normal(i);
    std::vector<std::string>& serves =
        i < n_ ? out_.steps[i].serves : out_.loop[i - n_].serves;
    if (std::find(serves.begin(), serves.end(), what) == serves.end()) {
      serves.push_back(std::move(what));
    }
  }
  [[nodiscard]] static std::string text(ltl::formula f) { return readable(f); }

  const ltl::lasso& word_;
  lasso_plan& out_;
  std::size_t n_ = 0, k_ = 0;
  std::set<std::pair<std::uint32_t, std::size_t>> done_;
  std::unordered_map<ltl::formula, std::vector<bool>> cache_;
};

}  // namespace

lasso_plan annotate(const map& m, ltl::formula f, const region_lasso& run) {
  lasso_plan out;
  out.exists = run.found;
  out.cost = run.cost;
  out.moves = run.moves;
  out.stats = run.stats;
  if (!run.found) return out;
  for (std::uint32_t r : run.prefix) out.steps.push_back({r, {}});
  for (std::uint32_t r : run.loop) out.loop.push_back({r, {}});
  const ltl::lasso word = word_of(m, run);
  tracer t(word, out);
  t.require(f, 0);
  return out;
}

result<lasso_plan> plan(const map& m, ltl::formula f, const plan_options& options) {
  COTTL_ASSIGN_OR_RETURN(automata::tgba a,
                         automata::translate(f, options.search.bounds, options.translation));
  region_lasso run;
  if (a.num_states() > 0) {
    COTTL_ASSIGN_OR_RETURN(run, cheapest_lasso(m, a, options.search));
  }
  if (!run.found) {
    lasso_plan none;
    none.stats = run.stats;
    none.reason = explain_no_plan(m, f, options);
    return none;
  }
  // The independent check: the formula core's lasso semantics, not the automaton.
  const ltl::lasso word = word_of(m, run);
  if (!ltl::holds(f, word)) {
    return fail(errc::internal,
                "the plan found for " + readable(f) + " does not satisfy it: " +
                    ltl::to_string(word) + " (a bug in the automaton or the product)");
  }
  return annotate(m, f, run);
}

}  // namespace cottl::planner
