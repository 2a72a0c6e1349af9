#include "cottl/automata/translate.hpp"

#include <algorithm>
#include <bit>
#include <map>
#include <tuple>

#include "cottl/ltl/print.hpp"
#include "cottl/ltl/rewrite.hpp"
#include "normalize_internal.hpp"
#include "tableau_internal.hpp"

namespace cottl::automata {

namespace {

using detail::acc_mask;
using detail::tableau_edge;
using graph = std::vector<std::vector<tableau_edge>>;

// States from which an accepting cycle is reachable (Tarjan's SCCs, iterative).
std::vector<bool> useful_states(const graph& g, acc_mask all) {
  const std::size_t n = g.size();
  std::vector<std::int64_t> index(n, -1), low(n, 0);
  std::vector<bool> on_stack(n, false), useful(n, false);
  std::vector<std::int64_t> comp(n, -1);
  std::vector<std::uint32_t> stack;
  std::vector<std::pair<std::uint32_t, std::size_t>> call;
  std::int64_t counter = 0;
  for (std::uint32_t root = 0; root < n; ++root) {
    if (index[root] >= 0) continue;
    call.emplace_back(root, 0);
    index[root] = low[root] = counter++;
    stack.push_back(root);
    on_stack[root] = true;
    while (!call.empty()) {
      auto& [v, i] = call.back();
      if (i < g[v].size()) {
        const std::uint32_t w = g[v][i++].dst;
        if (index[w] < 0) {
          index[w] = low[w] = counter++;
          stack.push_back(w);
          on_stack[w] = true;
          call.emplace_back(w, 0);
        } else if (on_stack[w]) {
          low[v] = std::min(low[v], index[w]);
        }
        continue;
      }
      const std::uint32_t done = v;
      call.pop_back();
      if (!call.empty()) low[call.back().first] = std::min(low[call.back().first], low[done]);
      if (low[done] != index[done]) continue;
      // Pop the SCC of `done`; SCCs pop in reverse topological order, so successors' usefulness
      // is already known.
      std::vector<std::uint32_t> scc;
      std::uint32_t x = 0;
      do {
        x = stack.back();
        stack.pop_back();
        on_stack[x] = false;
        scc.push_back(x);
        comp[x] = done;
      } while (x != done);
      acc_mask acc = 0;
      bool cycle = false, reaches = false;
      auto member = [&](std::uint32_t s) { return comp[s] == static_cast<std::int64_t>(done); };
      for (const std::uint32_t s : scc) {
        for (const tableau_edge& e : g[s]) {
          if (member(e.dst)) {
            cycle = true;
            acc |= e.acc;
          } else if (useful[e.dst]) {
            reaches = true;
          }
        }
      }
      const bool u = reaches || (cycle && (acc & all) == all);
      for (const std::uint32_t s : scc) useful[s] = u;
    }
  }
  return useful;
}

// Merges states whose outgoing edges are identical (after mapping destinations to classes),
// iterated to a fixpoint. Returns the class of each state.
std::vector<std::uint32_t> merge_identical(const graph& g) {
  const std::size_t n = g.size();
  std::vector<std::uint32_t> cls(n, 0);
  std::size_t classes = 1;
  for (;;) {
    using sig = std::vector<std::tuple<std::uint32_t, std::uint64_t, std::uint64_t, acc_mask>>;
    std::map<std::pair<std::uint32_t, sig>, std::uint32_t> ids;
    std::vector<std::uint32_t> next(n);
    for (std::size_t s = 0; s < n; ++s) {
      sig k;
      for (const tableau_edge& e : g[s]) k.emplace_back(cls[e.dst], e.label.pos, e.label.neg, e.acc);
      std::sort(k.begin(), k.end());
      k.erase(std::unique(k.begin(), k.end()), k.end());
      auto [it, fresh] = ids.emplace(std::make_pair(cls[s], std::move(k)),
                                     static_cast<std::uint32_t>(ids.size()));
      next[s] = it->second;
    }
    const bool stable = ids.size() == classes;
    classes = ids.size();
    cls = std::move(next);
    if (stable) return cls;
  }
}

}  // namespace

result<tgba> translate(ltl::formula f, const limits& bounds, const translate_options& options) {
  const ltl::formula start = options.simplify ? detail::normalize(f) : ltl::nnf(f);
  COTTL_ASSIGN_OR_RETURN(detail::tableau t, detail::tableau::make({start}, bounds));
  COTTL_ASSIGN_OR_RETURN(const std::uint32_t init, t.state(start));
  graph g;
  for (std::uint32_t s = init; s < t.num_states(); ++s) {
    COTTL_ASSIGN_OR_RETURN(const std::vector<tableau_edge>* out, t.successors(s));
    g.push_back(*out);
  }
  const acc_mask all = t.all_acc();
  std::vector<std::uint32_t> cls(g.size());
  for (std::uint32_t s = 0; s < g.size(); ++s) cls[s] = s;
  if (options.reduce) {
    const std::vector<bool> useful = useful_states(g, all);
    for (std::uint32_t s = 0; s < g.size(); ++s) {
      if (!useful[s]) {
        g[s].clear();
        continue;
      }
      std::erase_if(g[s], [&](const tableau_edge& e) { return !useful[e.dst]; });
    }
    cls = merge_identical(g);
  }
  // Acceptance sets that some edge misses (the others constrain nothing).
  acc_mask used = 0;
  for (const auto& out : g) {
    for (const tableau_edge& e : out) used |= ~e.acc & all;
  }
  if (!options.reduce) used = all;
  if (std::popcount(used) > 32) {
    return fail(errc::limit_exceeded, "more than 32 acceptance sets (" +
                                          std::to_string(std::popcount(used)) +
                                          " eventualities) in the automaton");
  }
  auto compress = [&](acc_mask a) {
    std::uint32_t r = 0;
    unsigned j = 0;
    for (unsigned i = 0; i < 64; ++i) {
      if ((used >> i) & 1u) {
        if ((a >> i) & 1u) r |= 1u << j;
        ++j;
      }
    }
    return r;
  };
  // Renumber the classes reachable from the initial state, breadth first.
  tgba a;
  a.aps = t.aps();
  a.acc_sets = static_cast<unsigned>(std::popcount(used));
  std::map<std::uint32_t, std::uint32_t> number;  // class -> new state
  std::vector<std::uint32_t> repr;                // new state -> a state of the class
  auto number_of = [&](std::uint32_t s) {
    auto [it, fresh] = number.emplace(cls[s], static_cast<std::uint32_t>(repr.size()));
    if (fresh) repr.push_back(s);
    return it->second;
  };
  number_of(0);
  for (std::size_t i = 0; i < repr.size(); ++i) {
    std::vector<edge> out;
    for (const tableau_edge& e : g[repr[i]]) {
      out.push_back(edge{number_of(e.dst), e.label, compress(e.acc)});
    }
    std::sort(out.begin(), out.end(), [](const edge& x, const edge& y) {
      return std::tie(x.dst, x.label.pos, x.label.neg, x.acc) <
             std::tie(y.dst, y.label.pos, y.label.neg, y.acc);
    });
    out.erase(std::unique(out.begin(), out.end(),
                          [](const edge& x, const edge& y) {
                            return x.dst == y.dst && x.label == y.label && x.acc == y.acc;
                          }),
              out.end());
    a.out.push_back(std::move(out));
    if (options.state_names) a.names.push_back(ltl::to_string(t.formula_of(init + repr[i])));
  }
  a.initial = 0;
  return a;
}

}  // namespace cottl::automata
