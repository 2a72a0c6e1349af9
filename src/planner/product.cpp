#include "cottl/planner/product.hpp"

#include <algorithm>
#include <array>
#include <span>
#include <chrono>
#include <cmath>
#include <limits>
#include <queue>
#include <unordered_map>

#include "cottl/base/assert.hpp"

namespace cottl::planner {

namespace {

// Costs are compared as (cost, moves): among equally cheap plans the one with fewer moves wins,
// so free stays are not taken without a reason. Lexicographic pairs form an ordered monoid, so
// Dijkstra and the lower bounds below stay exact.
struct weight {
  double cost = 0.0;
  std::uint64_t moves = 0;
};
bool operator<(weight a, weight b) {
  return a.cost < b.cost || (a.cost == b.cost && a.moves < b.moves);
}
bool operator<=(weight a, weight b) { return !(b < a); }
weight operator+(weight a, weight b) { return {a.cost + b.cost, a.moves + b.moves}; }
const weight infinite{std::numeric_limits<double>::infinity(), 0};
bool is_infinite(weight w) { return std::isinf(w.cost); }
weight max_of(weight a, weight b) { return a < b ? b : a; }

constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();

struct pedge {
  std::uint32_t dst = 0;
  std::uint32_t acc = 0;
  double cost = 0.0;
};

// The reachable product in compressed rows: state s has edges[first[s] .. first[s+1]).
struct product {
  std::vector<std::uint32_t> region, state;
  std::vector<std::uint32_t> first;
  std::vector<pedge> edges;
  [[nodiscard]] std::size_t size() const { return region.size(); }
};

class deadline {
 public:
  explicit deadline(std::chrono::milliseconds budget)
      : end_(std::chrono::steady_clock::now() + budget) {}
  [[nodiscard]] bool passed() { return (++ticks_ & 1023) == 0 && std::chrono::steady_clock::now() > end_; }

 private:
  std::chrono::steady_clock::time_point end_;
  std::uint32_t ticks_ = 0;
};

tl::unexpected<error> timed_out() {
  return fail(errc::timeout, "the plan search ran out of time");
}

result<product> build_product(const map& m, const automata::tgba& a, const search_options& o,
                              deadline& clock) {
  const std::size_t q_count = a.num_states();
  std::vector<std::uint64_t> valuation(m.regions.size(), 0);
  for (std::size_t r = 0; r < m.regions.size(); ++r) {
    for (std::size_t i = 0; i < a.aps.size(); ++i) {
      if (m.regions[r].propositions.contains(a.aps[i])) valuation[r] |= std::uint64_t{1} << i;
    }
  }
  // A flat index while it is small enough (the common case), a hash map beyond.
  const std::uint64_t keys = std::uint64_t(m.regions.size()) * q_count;
  const bool flat = keys <= (std::uint64_t{1} << 26);
  std::vector<std::uint32_t> flat_index(flat ? keys : 0, none);
  std::unordered_map<std::uint64_t, std::uint32_t> index;
  product p;
  auto intern = [&](std::uint32_t r, std::uint32_t q) -> std::uint32_t {
    const std::uint64_t key = std::uint64_t(r) * q_count + q;
    std::uint32_t* slot = nullptr;
    if (flat) {
      slot = &flat_index[key];
    } else {
      slot = &index.try_emplace(key, none).first->second;
    }
    if (*slot == none) {
      *slot = static_cast<std::uint32_t>(p.size());
      p.region.push_back(r);
      p.state.push_back(q);
    }
    return *slot;
  };
  intern(m.start, a.initial);
  for (std::uint32_t s = 0; s < p.size(); ++s) {
    if (p.size() > o.bounds.max_states) {
      return fail(errc::limit_exceeded, "the product of the map and the automaton has more than " +
                                            std::to_string(o.bounds.max_states) + " states");
    }
    if (clock.passed()) return timed_out();
    p.first.push_back(static_cast<std::uint32_t>(p.edges.size()));
    const std::uint32_t r = p.region[s];
    const std::uint32_t q = p.state[s];
    for (const automata::edge& e : a.out[q]) {
      if (!e.label.matches(valuation[r])) continue;
      if (o.allow_stay) p.edges.push_back({intern(r, e.dst), e.acc, o.stay_cost});
      for (const arc& mv : m.out[r]) p.edges.push_back({intern(mv.to, e.dst), e.acc, mv.cost});
    }
  }
  p.first.push_back(static_cast<std::uint32_t>(p.edges.size()));
  return p;
}

using queue_item = std::pair<weight, std::uint64_t>;
struct later {
  bool operator()(const queue_item& x, const queue_item& y) const { return y.first < x.first; }
};
using min_queue = std::priority_queue<queue_item, std::vector<queue_item>, later>;

// Tarjan's algorithm without recursion (a 10,000-region map gives deep searches).
std::vector<std::uint32_t> components(const product& p, std::uint32_t& count) {
  const std::size_t n = p.size();
  std::vector<std::uint32_t> comp(n, none), low(n, 0), order(n, none);
  std::vector<std::uint32_t> stack, call, next_edge;
  std::vector<bool> on_stack(n, false);
  std::uint32_t counter = 0;
  count = 0;
  for (std::uint32_t root = 0; root < n; ++root) {
    if (order[root] != none) continue;
    call.push_back(root);
    next_edge.push_back(p.first[root]);
    order[root] = low[root] = counter++;
    stack.push_back(root);
    on_stack[root] = true;
    while (!call.empty()) {
      const std::uint32_t v = call.back();
      std::uint32_t& i = next_edge.back();
      if (i < p.first[v + 1]) {
        const std::uint32_t w = p.edges[i++].dst;
        if (order[w] == none) {
          order[w] = low[w] = counter++;
          stack.push_back(w);
          on_stack[w] = true;
          call.push_back(w);
          next_edge.push_back(p.first[w]);
        } else if (on_stack[w]) {
          low[v] = std::min(low[v], order[w]);
        }
        continue;
      }
      if (low[v] == order[v]) {
        std::uint32_t w = 0;
        do {
          w = stack.back();
          stack.pop_back();
          on_stack[w] = false;
          comp[w] = count;
        } while (w != v);
        ++count;
      }
      call.pop_back();
      next_edge.pop_back();
      if (!call.empty()) low[call.back()] = std::min(low[call.back()], low[v]);
    }
  }
  return comp;
}

}  // namespace

double move_cost(const map& m, std::uint32_t from, std::uint32_t to, const search_options& o) {
  double best = -1.0;
  if (from == to && o.allow_stay) best = o.stay_cost;
  for (const arc& mv : m.out.at(from)) {
    if (mv.to == to && (best < 0 || mv.cost < best)) best = mv.cost;
  }
  return best;
}

ltl::lasso word_of(const map& m, const region_lasso& run) {
  ltl::lasso w;
  for (std::uint32_t r : run.prefix) w.prefix.push_back(m.regions[r].propositions);
  for (std::uint32_t r : run.loop) w.loop.push_back(m.regions[r].propositions);
  return w;
}

result<region_lasso> cheapest_lasso(const map& m, const automata::tgba& a,
                                    const search_options& o) {
  COTTL_ASSERT(m.out.size() == m.regions.size(), "map::finish() was not called");
  if (a.num_states() == 0) return region_lasso{};  // the empty language
  COTTL_ASSERT(a.initial < a.num_states(), "the initial state is out of range");
  deadline clock(o.bounds.time);
  region_lasso answer;
  answer.stats.automaton_states = a.num_states();
  COTTL_ASSIGN_OR_RETURN(product p, build_product(m, a, o, clock));
  const std::size_t n = p.size();
  answer.stats.product_states = n;
  answer.stats.product_edges = p.edges.size();

  // Costs of reaching every product state from (start, initial).
  std::vector<weight> dist(n, infinite);
  std::vector<std::uint32_t> parent(n, none);
  {
    min_queue queue;
    dist[0] = {};
    queue.push({dist[0], 0});
    while (!queue.empty()) {
      const auto [w, s] = queue.top();
      queue.pop();
      if (dist[s] < w) continue;
      if (clock.passed()) return timed_out();
      for (std::uint32_t i = p.first[s]; i < p.first[s + 1]; ++i) {
        const weight next = w + weight{p.edges[i].cost, 1};
        if (next < dist[p.edges[i].dst]) {
          dist[p.edges[i].dst] = next;
          parent[p.edges[i].dst] = static_cast<std::uint32_t>(s);
          queue.push({next, p.edges[i].dst});
        }
      }
    }
  }

  std::uint32_t comp_count = 0;
  const std::vector<std::uint32_t> comp = components(p, comp_count);
  const std::uint32_t all = a.all_acc();
  std::vector<std::uint32_t> comp_acc(comp_count, 0);
  std::vector<bool> comp_cycle(comp_count, false);
  for (std::uint32_t s = 0; s < n; ++s) {
    for (std::uint32_t i = p.first[s]; i < p.first[s + 1]; ++i) {
      if (comp[p.edges[i].dst] != comp[s]) continue;
      comp_cycle[comp[s]] = true;
      comp_acc[comp[s]] |= p.edges[i].acc;
    }
  }
  std::vector<bool> accepting(comp_count, false);
  for (std::uint32_t c = 0; c < comp_count; ++c) {
    accepting[c] = comp_cycle[c] && (comp_acc[c] & all) == all;
    if (accepting[c]) ++answer.stats.accepting_sccs;
  }
  if (answer.stats.accepting_sccs == 0) return answer;

  // The edges inside accepting components, forwards and backwards.
  auto inside = [&](std::uint32_t s, const pedge& e) {
    return comp[e.dst] == comp[s] && accepting[comp[s]];
  };
  std::vector<std::uint32_t> rfirst(n + 1, 0);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> redges;  // (source, edge index)
  for (std::uint32_t s = 0; s < n; ++s) {
    for (std::uint32_t i = p.first[s]; i < p.first[s + 1]; ++i) {
      if (inside(s, p.edges[i])) ++rfirst[p.edges[i].dst + 1];
    }
  }
  for (std::size_t s = 0; s < n; ++s) rfirst[s + 1] += rfirst[s];
  redges.resize(rfirst[n]);
  {
    std::vector<std::uint32_t> fill(rfirst.begin(), rfirst.end() - 1);
    for (std::uint32_t s = 0; s < n; ++s) {
      for (std::uint32_t i = p.first[s]; i < p.first[s + 1]; ++i) {
        if (inside(s, p.edges[i])) redges[fill[p.edges[i].dst]++] = {s, i};
      }
    }
  }

  // Lower bounds: to_set[j][s] = cheapest way from s through an edge of set j (inclusive);
  // from_set[j][s] = cheapest way from the end of such an edge to s. With no acceptance sets the
  // "set" is every internal edge (a loop needs at least one move).
  const unsigned sets = std::max(1u, a.acc_sets);
  auto in_set = [&](const pedge& e, unsigned j) {
    return a.acc_sets == 0 || ((e.acc >> j) & 1u) != 0;
  };
  std::vector<std::vector<weight>> to_set(sets), from_set(sets);
  for (unsigned j = 0; j < sets; ++j) {
    std::vector<weight>& fwd = from_set[j];
    std::vector<weight>& bwd = to_set[j];
    fwd.assign(n, infinite);
    bwd.assign(n, infinite);
    min_queue qf, qb;
    for (std::uint32_t s = 0; s < n; ++s) {
      for (std::uint32_t i = p.first[s]; i < p.first[s + 1]; ++i) {
        const pedge& e = p.edges[i];
        if (!inside(s, e) || !in_set(e, j)) continue;
        if (weight{} < fwd[e.dst]) {
          fwd[e.dst] = {};
          qf.push({{}, e.dst});
        }
        const weight via{e.cost, 1};
        if (via < bwd[s]) {
          bwd[s] = via;
          qb.push({via, s});
        }
      }
    }
    while (!qf.empty()) {
      const auto [w, s] = qf.top();
      qf.pop();
      if (fwd[s] < w) continue;
      if (clock.passed()) return timed_out();
      for (std::uint32_t i = p.first[s]; i < p.first[s + 1]; ++i) {
        const pedge& e = p.edges[i];
        if (!inside(static_cast<std::uint32_t>(s), e)) continue;
        const weight next = w + weight{e.cost, 1};
        if (next < fwd[e.dst]) {
          fwd[e.dst] = next;
          qf.push({next, e.dst});
        }
      }
    }
    while (!qb.empty()) {
      const auto [w, s] = qb.top();
      qb.pop();
      if (bwd[s] < w) continue;
      if (clock.passed()) return timed_out();
      for (std::uint32_t k = rfirst[s]; k < rfirst[s + 1]; ++k) {
        const auto [src, i] = redges[k];
        const weight next = w + weight{p.edges[i].cost, 1};
        if (next < bwd[src]) {
          bwd[src] = next;
          qb.push({next, src});
        }
      }
    }
  }
  // between[i][j]: the cheapest way from the end of an edge of set i through an edge of set j
  // (zero when one edge is in both). A loop that meets the sets first in the order
  // π1, π2, ..., πk costs at least to_set[π1] + between[π1][π2] + ... + from_set[πk]; the
  // minimum over orders is a lower bound that sees the tour between the sets, not only the
  // farthest one.
  std::vector<std::vector<weight>> between(sets, std::vector<weight>(sets, infinite));
  for (std::uint32_t s = 0; s < n; ++s) {
    for (std::uint32_t i = p.first[s]; i < p.first[s + 1]; ++i) {
      const pedge& e = p.edges[i];
      if (!inside(s, e)) continue;
      for (unsigned x = 0; x < sets; ++x) {
        if (!in_set(e, x)) continue;
        for (unsigned y = 0; y < sets; ++y) {
          const weight w = in_set(e, y) ? weight{} : to_set[y][e.dst];
          if (w < between[x][y]) between[x][y] = w;
        }
      }
    }
  }
  // Sets that hold on most edges (an until already met, say) would make every tour look free
  // (any edge reaches them); ordering only the rare sets keeps the bound valid and tight.
  std::vector<std::size_t> set_edges(sets, 0);
  std::size_t inside_edges = 0;
  for (std::uint32_t s = 0; s < n; ++s) {
    for (std::uint32_t i = p.first[s]; i < p.first[s + 1]; ++i) {
      if (!inside(s, p.edges[i])) continue;
      ++inside_edges;
      for (unsigned j = 0; j < sets; ++j) set_edges[j] += in_set(p.edges[i], j) ? 1 : 0;
    }
  }
  std::uint32_t rare = 0;
  for (unsigned j = 0; j < sets && j < 32; ++j) {
    if (set_edges[j] * 2 <= inside_edges) rare |= 1u << j;
  }
  const bool orders = sets <= 6;
  // The cheapest order through the sets in `missing`, from state s, ending back at `back`.
  auto tour_bound = [&](std::uint32_t s, std::uint32_t back, std::uint32_t missing) {
    weight single{};
    for (unsigned j = 0; j < sets; ++j) {
      if ((missing >> j) & 1u) single = max_of(single, to_set[j][s] + from_set[j][back]);
    }
    std::array<unsigned, 32> slots{};
    std::size_t count = 0;
    for (unsigned j = 0; j < sets; ++j) {
      if (((missing & rare) >> j) & 1u) slots[count++] = j;
    }
    if (!orders || count <= 1) return single;
    const std::span<unsigned> order(slots.data(), count);
    weight cheapest = infinite;
    do {
      weight w = to_set[order.front()][s];
      for (std::size_t i = 0; i + 1 < order.size() && !is_infinite(w); ++i) {
        w = w + between[order[i]][order[i + 1]];
      }
      w = w + from_set[order.back()][back];
      if (w < cheapest) cheapest = w;
    } while (std::next_permutation(order.begin(), order.end()));
    return max_of(single, cheapest);
  };
  const std::uint32_t every_set = sets >= 32 ? ~0u : (1u << sets) - 1u;
  auto cycle_bound = [&](std::uint32_t s) { return tour_bound(s, s, every_set); };

  std::vector<std::pair<weight, std::uint32_t>> entries;
  for (std::uint32_t s = 0; s < n; ++s) {
    if (!accepting[comp[s]] || is_infinite(dist[s])) continue;
    const weight bound = cycle_bound(s);
    if (!is_infinite(bound)) entries.push_back({dist[s] + bound, s});
  }
  std::sort(entries.begin(), entries.end(), [](const auto& x, const auto& y) {
    return x.first < y.first || (!(y.first < x.first) && x.second < y.second);
  });

  weight best = infinite;
  std::uint32_t best_entry = none;
  std::vector<std::uint32_t> best_cycle;
  const std::uint64_t masks = std::uint64_t(all) + 1;
  if (n * masks > o.bounds.max_states * std::uint64_t{64}) {
    return fail(errc::limit_exceeded, "the loop search needs more than " +
                                          std::to_string(o.bounds.max_states * 64) +
                                          " (state, acceptance) pairs");
  }
  // The loop searches' (state, mask) table: flat when small, hashed when large (a reach task's
  // single search settles a handful of pairs; a patrol's hundreds of searches need speed).
  struct slot {
    weight dist;
    std::uint64_t parent = 0;
    std::uint32_t stamp = 0;
  };
  const bool flat_table = n * masks <= (std::uint64_t{1} << 20);
  std::vector<slot> flat_slots(flat_table ? n * masks : 0);
  std::unordered_map<std::uint64_t, slot> hashed_slots;
  std::uint32_t stamp = 0;
  auto table = [&](std::uint64_t k) -> slot& {
    return flat_table ? flat_slots[k] : hashed_slots[k];
  };
  for (const auto& [key, entry] : entries) {
    if (best <= key) break;
    ++answer.stats.cycle_searches;
    // A partial loop of weight w cannot beat the best plan once dist + w >= best.
    auto over = [&](weight w) { return !is_infinite(best) && !(dist[entry] + w < best); };
    // Dijkstra over (state, mask of acceptance sets met) from `entry` back to (entry, all).
    ++stamp;
    hashed_slots.clear();
    min_queue queue;
    const std::uint64_t origin = std::numeric_limits<std::uint64_t>::max();
    const std::uint64_t goal = entry * masks + all;
    auto remaining = [&](std::uint32_t s, std::uint32_t mask) {
      // The cheap per-set bound here (this runs for every relaxed pair); orders at the entries.
      weight h{};
      for (unsigned j = 0; j < a.acc_sets; ++j) {
        if (((mask >> j) & 1u) == 0) h = max_of(h, to_set[j][s] + from_set[j][entry]);
      }
      if (s != entry) h = max_of(h, weight{0, 1});
      return h;
    };
    auto relax = [&](std::uint64_t from, std::uint32_t s, std::uint32_t mask, weight w) {
      if (over(w + remaining(s, mask))) return;
      const std::uint64_t k = s * masks + mask;
      slot& t = table(k);
      if (t.stamp == stamp && !(w < t.dist)) return;
      t = {w, from, stamp};
      queue.push({w, k});
    };
    for (std::uint32_t i = p.first[entry]; i < p.first[entry + 1]; ++i) {
      const pedge& e = p.edges[i];
      if (inside(entry, e)) relax(origin, e.dst, e.acc & all, {e.cost, 1});
    }
    bool reached = false;
    while (!queue.empty()) {
      const auto [w, k] = queue.top();
      queue.pop();
      if (table(k).dist < w) continue;
      if (over(w)) break;
      if (clock.passed()) return timed_out();
      ++answer.stats.cycle_states;
      if (k == goal) {
        reached = true;
        break;
      }
      const auto s = static_cast<std::uint32_t>(k / masks);
      const auto mask = static_cast<std::uint32_t>(k % masks);
      for (std::uint32_t i = p.first[s]; i < p.first[s + 1]; ++i) {
        const pedge& e = p.edges[i];
        if (inside(s, e)) relax(k, e.dst, (mask | e.acc) & all, w + weight{e.cost, 1});
      }
    }
    if (!reached) continue;
    const weight total = dist[entry] + table(goal).dist;
    if (!(total < best)) continue;
    best = total;
    best_entry = entry;
    best_cycle.clear();
    for (std::uint64_t k = table(goal).parent; k != origin; k = table(k).parent) {
      best_cycle.push_back(static_cast<std::uint32_t>(k / masks));
    }
    best_cycle.push_back(entry);
    std::reverse(best_cycle.begin(), best_cycle.end());
  }
  if (best_entry == none) return answer;

  std::vector<std::uint32_t> prefix;
  for (std::uint32_t s = parent[best_entry]; s != none; s = parent[s]) prefix.push_back(p.region[s]);
  std::reverse(prefix.begin(), prefix.end());
  std::vector<std::uint32_t> loop;
  for (std::uint32_t s : best_cycle) loop.push_back(p.region[s]);

  // The same word with less repetition: the loop cut to its primitive period, the prefix tail
  // rolled into the loop. Neither raises the cost.
  for (std::size_t period = 1; period <= loop.size(); ++period) {
    if (loop.size() % period != 0) continue;
    bool periodic = true;
    for (std::size_t i = period; i < loop.size() && periodic; ++i) periodic = loop[i] == loop[i - period];
    if (periodic) {
      loop.resize(period);
      break;
    }
  }
  while (!prefix.empty() && prefix.back() == loop.back()) {
    prefix.pop_back();
    std::rotate(loop.rbegin(), loop.rbegin() + 1, loop.rend());
  }
  COTTL_ASSERT((prefix.empty() ? loop.front() : prefix.front()) == m.start,
               "a plan must begin at the start region");

  answer.found = true;
  answer.prefix = std::move(prefix);
  answer.loop = std::move(loop);
  double cost = 0.0;
  auto add = [&](std::uint32_t from, std::uint32_t to) {
    const double c = move_cost(m, from, to, o);
    COTTL_ASSERT(c >= 0, "a plan takes a move the map does not have");
    cost += c;
    ++answer.moves;
  };
  for (std::size_t i = 0; i + 1 < answer.prefix.size(); ++i) add(answer.prefix[i], answer.prefix[i + 1]);
  if (!answer.prefix.empty()) add(answer.prefix.back(), answer.loop.front());
  for (std::size_t i = 0; i < answer.loop.size(); ++i) {
    add(answer.loop[i], answer.loop[(i + 1) % answer.loop.size()]);
  }
  answer.cost = cost;
  return answer;
}

}  // namespace cottl::planner
