#pragma once
// Emptiness of a lazily explored generalized Büchi graph: Couvreur's SCC algorithm
// ("On-the-fly verification of linear temporal logic", FM'99), iterative, with the accepting
// lasso rebuilt from the DFS stack (prefix) and breadth-first searches inside the SCC (cycle).
//
// Graph requirements: `result<const std::vector<E>*> successors(std::uint32_t)` (state ids are
// dense, created by the graph), `result<void> check_time()`, and E has `dst` and `acc`.

#include <cstdint>
#include <deque>
#include <optional>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

#include "cottl/base/assert.hpp"
#include "cottl/base/error.hpp"

namespace cottl::automata::detail {

/// One step of a run: the `edge`-th successor edge of state `src`.
struct run_step {
  std::uint32_t src = 0;
  std::uint32_t edge = 0;
};

/// An accepting run: `prefix` from an initial state to the cycle's first state, then `cycle`
/// (non-empty, returns to its first state, visits every acceptance set).
struct accepting_run {
  std::vector<run_step> prefix;
  std::vector<run_step> cycle;
};

template <class Graph>
class couvreur_search {
 public:
  couvreur_search(Graph& g, std::uint64_t all) : g_(g), all_(all) {}

  /// Searches from each initial state in turn; nullopt when no accepting run exists.
  result<std::optional<accepting_run>> run(const std::vector<std::uint32_t>& initial) {
    for (const std::uint32_t init : initial) {
      if (h(init) != 0) continue;
      COTTL_RETURN_IF_ERROR(push(init, 0));
      while (!todo_.empty()) {
        COTTL_RETURN_IF_ERROR(g_.check_time());
        frame& fr = todo_.back();
        if (fr.next < fr.succ->size()) {
          const auto& e = (*fr.succ)[fr.next++];
          const std::uint32_t d = e.dst;
          const std::int64_t hd = h(d);
          if (hd == 0) {
            COTTL_RETURN_IF_ERROR(push(d, e.acc));
            continue;
          }
          if (hd < 0) continue;
          std::uint64_t acc = e.acc;
          while (roots_.back().num > hd) {
            acc |= roots_.back().acc | roots_.back().in;
            roots_.pop_back();
          }
          roots_.back().acc |= acc;
          if ((roots_.back().acc & all_) == all_) return build();
        } else {
          const std::uint32_t s = fr.s;
          todo_.pop_back();
          if (roots_.back().num == h(s)) {
            roots_.pop_back();
            std::uint32_t x = 0;
            do {
              x = live_.back();
              live_.pop_back();
              h(x) = -1;
            } while (x != s);
          }
        }
      }
    }
    return std::optional<accepting_run>{};
  }

 private:
  struct root {
    std::int64_t num;
    std::uint64_t acc;
    std::uint64_t in;
  };
  using edges = std::remove_pointer_t<
      typename decltype(std::declval<Graph&>().successors(0))::value_type>;
  struct frame {
    std::uint32_t s;
    std::size_t next;
    const edges* succ;
  };

  std::int64_t& h(std::uint32_t s) {
    if (s >= h_.size()) h_.resize(static_cast<std::size_t>(s) + 1 + h_.size() / 2, 0);
    return h_[s];
  }

  result<void> push(std::uint32_t s, std::uint64_t in) {
    COTTL_ASSIGN_OR_RETURN(const edges* succ, g_.successors(s));
    h(s) = ++num_;
    roots_.push_back(root{num_, 0, in});
    todo_.push_back(frame{s, 0, succ});
    live_.push_back(s);
    return {};
  }

  bool in_scc(std::uint32_t s, std::int64_t root_num) { return h(s) >= root_num; }

  // Shortest non-empty path inside the SCC from `from` whose last edge satisfies `goal`.
  template <class Goal>
  std::vector<run_step> bfs(std::uint32_t from, std::int64_t root_num, Goal goal) {
    std::unordered_map<std::uint32_t, run_step> reached;
    std::deque<std::uint32_t> queue{from};
    std::unordered_map<std::uint32_t, bool> seen{{from, true}};
    while (!queue.empty()) {
      const std::uint32_t u = queue.front();
      queue.pop_front();
      const edges& out = *g_.successors(u).value();
      for (std::uint32_t i = 0; i < out.size(); ++i) {
        const auto& e = out[i];
        if (!in_scc(e.dst, root_num)) continue;
        if (goal(e)) {
          std::vector<run_step> path{run_step{u, i}};
          std::uint32_t x = u;
          while (x != from) {
            const run_step st = reached.at(x);
            path.push_back(st);
            x = st.src;
          }
          return {path.rbegin(), path.rend()};
        }
        if (seen.emplace(e.dst, true).second) {
          reached.emplace(e.dst, run_step{u, i});
          queue.push_back(e.dst);
        }
      }
    }
    return {};  // unreachable inside an SCC
  }

  result<std::optional<accepting_run>> build() {
    const std::int64_t root_num = roots_.back().num;
    accepting_run r;
    std::size_t i = 0;
    while (h(todo_[i].s) != root_num) {
      r.prefix.push_back(run_step{todo_[i].s, static_cast<std::uint32_t>(todo_[i].next - 1)});
      ++i;
    }
    const std::uint32_t start = todo_[i].s;
    std::uint32_t cur = start;
    std::uint64_t missing = all_;
    while (missing != 0) {
      auto path = bfs(cur, root_num, [&](const auto& e) { return (e.acc & missing) != 0; });
      COTTL_ASSERT(!path.empty(), "accepting SCC without the missing acceptance set");
      for (const run_step& st : path) {
        const auto& e = (*g_.successors(st.src).value())[st.edge];
        missing &= ~static_cast<std::uint64_t>(e.acc);
        cur = e.dst;
      }
      r.cycle.insert(r.cycle.end(), path.begin(), path.end());
    }
    if (cur != start || r.cycle.empty()) {
      auto path = bfs(cur, root_num, [&](const auto& e) { return e.dst == start; });
      COTTL_ASSERT(!path.empty(), "no way back to the SCC root");
      r.cycle.insert(r.cycle.end(), path.begin(), path.end());
    }
    return std::optional<accepting_run>{std::move(r)};
  }

  Graph& g_;
  std::uint64_t all_;
  std::vector<std::int64_t> h_;
  std::vector<root> roots_;
  std::vector<frame> todo_;
  std::vector<std::uint32_t> live_;
  std::int64_t num_ = 0;
};

}  // namespace cottl::automata::detail
