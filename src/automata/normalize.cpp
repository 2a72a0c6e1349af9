#include "normalize_internal.hpp"

#include <unordered_map>
#include <vector>

#include "cottl/base/assert.hpp"
#include "cottl/ltl/rewrite.hpp"

namespace cottl::automata::detail {

namespace {

using ltl::formula;
using ltl::op;

// F x, after the operand is normalized.
formula mk_eventually(formula x) {
  if (x.is(op::until)) return mk_eventually(x[1]);                       // F(a U b) = F b
  if (x.is(op::strong_release)) return mk_eventually(formula::conj(x[0], x[1]));  // F(a M b)
  if (x.is(op::always) && x[0].is(op::eventually)) return x;            // F G F a = G F a
  if (x.is(op::next) && x[0].is(op::eventually)) return x;              // F X F a = X F a
  return formula::eventually(x);
}

// G x, after the operand is normalized.
formula mk_always(formula x) {
  if (x.is(op::release)) return mk_always(x[1]);                         // G(a R b) = G b
  if (x.is(op::weak_until)) return mk_always(formula::disj(x[0], x[1]));  // G(a W b)
  if (x.is(op::eventually) && x[0].is(op::always)) return x;            // G F G a = F G a
  if (x.is(op::next) && x[0].is(op::always)) return x;                  // G X G a = X G a
  return formula::always(x);
}

formula mk_until(formula a, formula b) {
  if (b.is(op::eventually)) return b;  // a U F b = F b
  return formula::until(a, b);
}

formula mk_release(formula a, formula b) {
  if (b.is(op::always)) return b;  // a R G b = G b
  return formula::release(a, b);
}

// n-ary & or |, merging the operands of one temporal operator: G a & G b = G(a & b),
// X a & X b = X(a & b), F a | F b = F(a | b), X a | X b = X(a | b).
formula mk_nary(op kind, std::vector<formula> in) {
  const formula folded = formula::nary(kind, std::move(in));
  if (!folded.is(kind)) return folded;
  const op merge = kind == op::conj ? op::always : op::eventually;
  std::vector<formula> rest;
  std::vector<formula> merged;
  std::vector<formula> nexts;
  for (const formula f : folded.operands()) {
    if (f.is(merge)) {
      merged.push_back(f[0]);
    } else if (f.is(op::next)) {
      nexts.push_back(f[0]);
    } else {
      rest.push_back(f);
    }
  }
  if (merged.size() < 2 && nexts.size() < 2) return folded;
  if (merged.size() == 1) rest.push_back(formula::unary(merge, merged[0]));
  if (merged.size() >= 2) {
    const formula inner = mk_nary(kind, std::move(merged));
    rest.push_back(kind == op::conj ? mk_always(inner) : mk_eventually(inner));
  }
  if (nexts.size() == 1) rest.push_back(formula::next(nexts[0]));
  if (nexts.size() >= 2) rest.push_back(formula::next(mk_nary(kind, std::move(nexts))));
  return formula::nary(kind, std::move(rest));
}

// Rebuilds an NNF formula bottom-up through the simplifying constructors above.
class simplifier {
 public:
  formula run(formula f) {
    if (f.arity() == 0 || f.is_literal()) return f;
    if (auto it = memo_.find(f); it != memo_.end()) return it->second;
    const formula r = compute(f);
    memo_.emplace(f, r);
    return r;
  }

 private:
  formula compute(formula f) {
    switch (f.kind()) {
      case op::next: return formula::next(run(f[0]));
      case op::eventually: return mk_eventually(run(f[0]));
      case op::always: return mk_always(run(f[0]));
      case op::conj:
      case op::disj: {
        std::vector<formula> ops;
        ops.reserve(f.arity());
        for (const formula g : f.operands()) ops.push_back(run(g));
        return mk_nary(f.kind(), std::move(ops));
      }
      case op::until: return mk_until(run(f[0]), run(f[1]));
      case op::release: return mk_release(run(f[0]), run(f[1]));
      case op::weak_until: return formula::weak_until(run(f[0]), run(f[1]));
      case op::strong_release: return formula::strong_release(run(f[0]), run(f[1]));
      default: break;
    }
    COTTL_ASSERT(false, "simplifier expects negation normal form");
    return f;
  }

  std::unordered_map<formula, formula> memo_;
};

}  // namespace

formula normalize(formula f, bool negate) {
  simplifier s;
  return s.run(ltl::nnf(negate ? formula::neg(f) : f));
}

}  // namespace cottl::automata::detail
