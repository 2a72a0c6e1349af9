#include "cottl/eval/error_kind.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "cottl/ltl/rewrite.hpp"

namespace cottl::eval {

namespace {

constexpr const char* kind_names[] = {"wrong_proposition",  "wrong_operator",
                                      "wrong_nesting",      "missing_constraint",
                                      "extra_constraint",   "other"};

// The tree with operators erased: leaves keep their names, inner nodes keep only their arity,
// and operands of nodes with two or more operands are sorted, so that a changed operator which
// re-sorts a conjunction still compares equal.
std::string skeleton(ltl::formula f) {
  switch (f.kind()) {
    case ltl::op::ap: return "'" + f.name() + "'";
    case ltl::op::tt:
    case ltl::op::ff: return "c";
    default: break;
  }
  std::vector<std::string> parts;
  for (const ltl::formula& g : f.operands()) parts.push_back(skeleton(g));
  if (parts.size() >= 2) std::sort(parts.begin(), parts.end());
  std::string out = std::to_string(parts.size()) + "(";
  for (std::size_t i = 0; i < parts.size(); ++i) out += (i ? "," : "") + parts[i];
  return out + ")";
}

// How many nodes of each operator; n-ary nodes count (arity - 1) times so that `a & b & c`
// and `(a & b) & c` written binary agree.
void count_operators(ltl::formula f, std::map<ltl::op, std::size_t>& counts) {
  const ltl::op k = f.kind();
  if (k == ltl::op::ap || k == ltl::op::tt || k == ltl::op::ff) return;
  const std::size_t n = f.arity();
  counts[k] += (k == ltl::op::conj || k == ltl::op::disj) && n > 1 ? n - 1 : 1;
  for (const ltl::formula& g : f.operands()) count_operators(g, counts);
}

std::set<std::string> proposition_set(ltl::formula f) {
  const auto v = ltl::atomic_propositions(f);
  return {v.begin(), v.end()};
}

}  // namespace

const char* to_string(error_kind k) noexcept {
  return kind_names[static_cast<std::size_t>(k)];
}

error_kind error_kind_from_string(std::string_view name) noexcept {
  for (std::size_t i = 0; i < std::size(kind_names); ++i) {
    if (name == kind_names[i]) return static_cast<error_kind>(i);
  }
  return error_kind::other;
}

error_kind classify(ltl::formula prediction, ltl::formula gold, const implication_check& implies) {
  if (ltl::lift(prediction).shape == ltl::lift(gold).shape) return error_kind::wrong_proposition;
  if (skeleton(prediction) == skeleton(gold)) return error_kind::wrong_operator;
  std::map<ltl::op, std::size_t> ops_p, ops_g;
  count_operators(prediction, ops_p);
  count_operators(gold, ops_g);
  if (ops_p == ops_g && proposition_set(prediction) == proposition_set(gold)) {
    return error_kind::wrong_nesting;
  }
  if (implies) {
    const result<bool> g_to_p = implies(gold, prediction);
    const result<bool> p_to_g = implies(prediction, gold);
    if (g_to_p && p_to_g) {
      // Both true cannot happen (they are not equivalent); treat it as `other` if it does.
      if (*g_to_p && !*p_to_g) return error_kind::missing_constraint;
      if (*p_to_g && !*g_to_p) return error_kind::extra_constraint;
    }
  }
  return error_kind::other;
}

}  // namespace cottl::eval
