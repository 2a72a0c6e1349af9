#include "cottl/automata/check.hpp"

#include "emptiness_internal.hpp"
#include "normalize_internal.hpp"
#include "tableau_internal.hpp"

namespace cottl::automata {

namespace {

using ltl::formula;

// The tableau seen through the interface of detail::couvreur_search: only the states the
// search visits are ever expanded (the product f & !g is never built in full).
class tableau_graph {
 public:
  explicit tableau_graph(detail::tableau& t) : t_(t) {}
  result<const std::vector<detail::tableau_edge>*> successors(std::uint32_t s) {
    return t_.successors(s);
  }
  result<void> check_time() { return t_.check_time(); }

 private:
  detail::tableau& t_;
};

// A model of the normalized `root`, searched in `t` (which knows root's eventualities).
result<std::optional<ltl::lasso>> model_in(detail::tableau& t, formula root) {
  if (root.is(ltl::op::ff)) return std::optional<ltl::lasso>{};
  COTTL_ASSIGN_OR_RETURN(const std::uint32_t init, t.state(root));
  tableau_graph g(t);
  detail::couvreur_search<tableau_graph> search(g, t.all_acc());
  COTTL_ASSIGN_OR_RETURN(auto found, search.run({init}));
  if (!found) return std::optional<ltl::lasso>{};
  auto letter = [&](const detail::run_step& st) {
    return t.letter_of((*t.successors(st.src).value())[st.edge].label);
  };
  ltl::lasso w;
  for (const auto& st : found->prefix) w.prefix.push_back(letter(st));
  for (const auto& st : found->cycle) w.loop.push_back(letter(st));
  return std::optional<ltl::lasso>{std::move(w)};
}

result<std::optional<ltl::lasso>> model_of_normalized(formula root, const limits& bounds) {
  if (root.is(ltl::op::ff)) return std::optional<ltl::lasso>{};
  COTTL_ASSIGN_OR_RETURN(detail::tableau t, detail::tableau::make({root}, bounds, true));
  return model_in(t, root);
}

}  // namespace

result<std::optional<ltl::lasso>> find_model(formula f, const limits& bounds) {
  return model_of_normalized(detail::normalize(f), bounds);
}

result<bool> satisfiable(formula f, const limits& bounds) {
  COTTL_ASSIGN_OR_RETURN(auto m, find_model(f, bounds));
  return m.has_value();
}

result<bool> valid(formula f, const limits& bounds) {
  COTTL_ASSIGN_OR_RETURN(auto m, model_of_normalized(detail::normalize(f, true), bounds));
  return !m.has_value();
}

result<bool> implies(formula f, formula g, const limits& bounds) {
  const formula counter = detail::normalize(formula::conj(f, formula::neg(g)));
  COTTL_ASSIGN_OR_RETURN(auto m, model_of_normalized(counter, bounds));
  return !m.has_value();
}

result<equivalence> equivalent(formula f, formula g, const limits& bounds) {
  const formula nf = detail::normalize(f);
  const formula ng = detail::normalize(g);
  if (nf == ng) return equivalence{true, std::nullopt, false};
  // f & !g, then !f & g, sharing one tableau (and its memoized expansions).
  const formula left = detail::normalize(formula::conj(nf, detail::normalize(g, true)));
  const formula right = detail::normalize(formula::conj(detail::normalize(f, true), ng));
  COTTL_ASSIGN_OR_RETURN(detail::tableau t, detail::tableau::make({left, right}, bounds, true));
  COTTL_ASSIGN_OR_RETURN(auto l, model_in(t, left));
  if (l) return equivalence{false, std::move(l), true};
  COTTL_ASSIGN_OR_RETURN(auto r, model_in(t, right));
  if (r) return equivalence{false, std::move(r), false};
  return equivalence{true, std::nullopt, false};
}

}  // namespace cottl::automata
