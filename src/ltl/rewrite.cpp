// Negation normal form, proposition substitution and lifting. All rewrites memoise on the
// hash-consed nodes, so shared subformulas are rewritten once.

#include "cottl/ltl/rewrite.hpp"

#include <unordered_map>
#include <unordered_set>

#include "cottl/base/assert.hpp"

namespace cottl::ltl {

namespace {

class nnf_rewriter {
 public:
  formula run(formula f, bool negated) {
    auto& memo = negated ? negative_ : positive_;
    if (auto it = memo.find(f); it != memo.end()) return it->second;
    const formula r = compute(f, negated);
    memo.emplace(f, r);
    return r;
  }

 private:
  formula compute(formula f, bool n) {
    using F = formula;
    switch (f.kind()) {
      case op::tt:
      case op::ff:
      case op::ap: return n ? F::neg(f) : f;
      case op::neg: return run(f[0], !n);
      case op::next: return F::next(run(f[0], n));
      case op::eventually: return n ? F::always(run(f[0], true)) : F::eventually(run(f[0], false));
      case op::always: return n ? F::eventually(run(f[0], true)) : F::always(run(f[0], false));
      case op::conj:
      case op::disj: {
        std::vector<formula> parts;
        parts.reserve(f.arity());
        for (const formula g : f.operands()) parts.push_back(run(g, n));
        const bool conj = f.is(op::conj) != n;
        return conj ? F::conj(std::move(parts)) : F::disj(std::move(parts));
      }
      case op::implies:  // a -> b = !a | b
        return n ? F::conj(run(f[0], false), run(f[1], true))
                 : F::disj(run(f[0], true), run(f[1], false));
      case op::iff:
      case op::exclusive_or: {
        // a <-> b = (a & b) | (!a & !b); a xor b = !(a <-> b) = (a & !b) | (!a & b).
        const bool equal = f.is(op::iff) != n;
        const formula a = run(f[0], false);
        const formula na = run(f[0], true);
        const formula b = run(f[1], false);
        const formula nb = run(f[1], true);
        return equal ? F::disj(F::conj(a, b), F::conj(na, nb))
                     : F::disj(F::conj(a, nb), F::conj(na, b));
      }
      // !(a U b) = !a R !b, !(a W b) = !a M !b, and back.
      case op::until:
        return n ? F::release(run(f[0], true), run(f[1], true))
                 : F::until(run(f[0], false), run(f[1], false));
      case op::release:
        return n ? F::until(run(f[0], true), run(f[1], true))
                 : F::release(run(f[0], false), run(f[1], false));
      case op::weak_until:
        return n ? F::strong_release(run(f[0], true), run(f[1], true))
                 : F::weak_until(run(f[0], false), run(f[1], false));
      case op::strong_release:
        return n ? F::weak_until(run(f[0], true), run(f[1], true))
                 : F::strong_release(run(f[0], false), run(f[1], false));
    }
    COTTL_ASSERT(false, "unknown operator in nnf()");
    return f;
  }

  std::unordered_map<formula, formula> positive_;
  std::unordered_map<formula, formula> negative_;
};

// Rebuilds `f` bottom-up with `leaf` applied to each proposition.
template <class Leaf>
class mapper {
 public:
  explicit mapper(Leaf leaf) : leaf_(std::move(leaf)) {}

  formula run(formula f) {
    if (f.arity() == 0) return f.is(op::ap) ? leaf_(f) : f;
    if (auto it = memo_.find(f); it != memo_.end()) return it->second;
    formula r;
    if (f.arity() == 1) {
      r = formula::unary(f.kind(), run(f[0]));
    } else if (f.is(op::conj) || f.is(op::disj)) {
      std::vector<formula> parts;
      parts.reserve(f.arity());
      for (const formula g : f.operands()) parts.push_back(run(g));
      r = formula::nary(f.kind(), std::move(parts));
    } else {
      r = formula::binary(f.kind(), run(f[0]), run(f[1]));
    }
    memo_.emplace(f, r);
    return r;
  }

 private:
  Leaf leaf_;
  std::unordered_map<formula, formula> memo_;
};

void collect(formula f, std::vector<std::string>& out, std::unordered_set<formula>& seen) {
  if (!seen.insert(f).second) return;  // a shared subformula adds nothing new
  if (f.is(op::ap)) {
    out.push_back(f.name());
    return;
  }
  for (const formula g : f.operands()) collect(g, out, seen);
}

}  // namespace

formula nnf(formula f) {
  COTTL_ASSERT(f.valid(), "nnf() of a null formula");
  nnf_rewriter r;
  return r.run(f, false);
}

std::vector<std::string> atomic_propositions(formula f) {
  COTTL_ASSERT(f.valid(), "atomic_propositions() of a null formula");
  std::vector<std::string> out;
  std::unordered_set<formula> seen;
  collect(f, out, seen);
  return out;
}

formula substitute(formula f, const std::map<std::string, formula, std::less<>>& map) {
  COTTL_ASSERT(f.valid(), "substitute() of a null formula");
  mapper m([&](formula p) {
    const auto it = map.find(p.name());
    return it == map.end() ? p : it->second;
  });
  return m.run(f);
}

formula rename(formula f, const std::map<std::string, std::string, std::less<>>& map) {
  COTTL_ASSERT(f.valid(), "rename() of a null formula");
  mapper m([&](formula p) {
    const auto it = map.find(p.name());
    return it == map.end() ? p : formula::ap(it->second);
  });
  return m.run(f);
}

std::string placeholder(std::size_t i) { return "p" + std::to_string(i + 1); }

lifted lift(formula f) {
  lifted l;
  l.names = atomic_propositions(f);
  std::map<std::string, std::string, std::less<>> map;
  for (std::size_t i = 0; i < l.names.size(); ++i) map.emplace(l.names[i], placeholder(i));
  l.shape = rename(f, map);
  return l;
}

formula unlift(const lifted& l) {
  std::map<std::string, std::string, std::less<>> map;
  for (std::size_t i = 0; i < l.names.size(); ++i) map.emplace(placeholder(i), l.names[i]);
  return rename(l.shape, map);
}

}  // namespace cottl::ltl
