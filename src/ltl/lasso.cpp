// Reference semantics on lassos: each subformula is evaluated bottom-up at every position.
// The loop positions of U/F/M take the least fixpoint and R/G/W the greatest; both come out of
// two backward passes over the loop (the first pass fixes the value at the loop's first
// position, the second propagates it), then the prefix is one backward pass.

#include "cottl/ltl/lasso.hpp"

#include <unordered_map>

#include "cottl/base/assert.hpp"

namespace cottl::ltl {

namespace {

using values = std::vector<bool>;

class evaluator {
 public:
  explicit evaluator(const lasso& w)
      : w_(w), start_(w.prefix.size()), size_(w.prefix.size() + w.loop.size()) {}

  const values& eval(formula f) {
    if (auto it = memo_.find(f); it != memo_.end()) return it->second;
    values v = compute(f);
    return memo_.emplace(f, std::move(v)).first->second;
  }

 private:
  const letter& at(std::size_t i) const {
    return i < start_ ? w_.prefix[i] : w_.loop[i - start_];
  }
  std::size_t succ(std::size_t i) const { return i + 1 < size_ ? i + 1 : start_; }

  // v[i] = step(i, v[succ(i)]) as a fixpoint: `least` starts the loop from false.
  template <class Step>
  values fixpoint(bool least, Step step) const {
    values v(size_, !least);
    for (int pass = 0; pass < 2; ++pass) {
      for (std::size_t i = size_; i-- > start_;) v[i] = step(i, v[succ(i)]);
    }
    for (std::size_t i = start_; i-- > 0;) v[i] = step(i, v[i + 1]);
    return v;
  }

  values compute(formula f) {
    values v(size_);
    switch (f.kind()) {
      case op::tt: v.assign(size_, true); return v;
      case op::ff: return v;
      case op::ap:
        for (std::size_t i = 0; i < size_; ++i) v[i] = at(i).count(f.name()) > 0;
        return v;
      case op::neg: {
        const values& a = eval(f[0]);
        for (std::size_t i = 0; i < size_; ++i) v[i] = !a[i];
        return v;
      }
      case op::next: {
        const values& a = eval(f[0]);
        for (std::size_t i = 0; i < size_; ++i) v[i] = a[succ(i)];
        return v;
      }
      case op::conj:
      case op::disj: {
        const bool is_conj = f.is(op::conj);
        v.assign(size_, is_conj);
        for (const formula g : f.operands()) {
          const values& a = eval(g);
          for (std::size_t i = 0; i < size_; ++i) v[i] = is_conj ? (v[i] && a[i]) : (v[i] || a[i]);
        }
        return v;
      }
      default: break;
    }
    if (f.arity() == 1) {  // F, G
      const values a = eval(f[0]);
      if (f.is(op::eventually)) return fixpoint(true, [&](std::size_t i, bool x) { return a[i] || x; });
      return fixpoint(false, [&](std::size_t i, bool x) { return a[i] && x; });
    }
    const values a = eval(f[0]);
    const values b = eval(f[1]);
    switch (f.kind()) {
      case op::implies:
        for (std::size_t i = 0; i < size_; ++i) v[i] = !a[i] || b[i];
        return v;
      case op::iff:
        for (std::size_t i = 0; i < size_; ++i) v[i] = a[i] == b[i];
        return v;
      case op::exclusive_or:
        for (std::size_t i = 0; i < size_; ++i) v[i] = a[i] != b[i];
        return v;
      case op::until:
        return fixpoint(true, [&](std::size_t i, bool x) { return b[i] || (a[i] && x); });
      case op::weak_until:
        return fixpoint(false, [&](std::size_t i, bool x) { return b[i] || (a[i] && x); });
      case op::release:
        return fixpoint(false, [&](std::size_t i, bool x) { return b[i] && (a[i] || x); });
      case op::strong_release:
        return fixpoint(true, [&](std::size_t i, bool x) { return b[i] && (a[i] || x); });
      default: break;
    }
    COTTL_ASSERT(false, "unknown operator in holds()");
    return v;
  }

  const lasso& w_;
  std::size_t start_;
  std::size_t size_;
  std::unordered_map<formula, values> memo_;
};

}  // namespace

std::vector<bool> holds_at(formula f, const lasso& w) {
  COTTL_ASSERT(f.valid(), "holds() of a null formula");
  COTTL_ASSERT(!w.loop.empty(), "a lasso needs a non-empty loop");
  evaluator e(w);
  return e.eval(f);
}

bool holds(formula f, const lasso& w) { return holds_at(f, w).front(); }

std::string to_string(const lasso& w) {
  const auto show = [](const letter& l) {
    std::string s = "{";
    bool first = true;
    for (const std::string& p : l) {
      if (!first) s += ',';
      s += p;
      first = false;
    }
    return s + "}";
  };
  std::string out;
  for (const letter& l : w.prefix) out += show(l) + " ";
  out += "(";
  for (std::size_t i = 0; i < w.loop.size(); ++i) {
    if (i > 0) out += ' ';
    out += show(w.loop[i]);
  }
  return out + ")^w";
}

}  // namespace cottl::ltl
