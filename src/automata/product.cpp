#include "cottl/automata/product.hpp"

#include <chrono>
#include <deque>
#include <unordered_map>

#include "emptiness_internal.hpp"

namespace cottl::automata {

namespace {

struct lazy_edge {
  std::uint32_t dst = 0;
  std::uint32_t acc = 0;
};

// The product explored on demand for detail::couvreur_search.
class lazy_product {
 public:
  lazy_product(const tgba& a, const labelled_graph& g, const limits& bounds)
      : a_(a), g_(g), max_states_(bounds.max_states),
        deadline_(std::chrono::steady_clock::now() + bounds.time) {
    for (const ltl::letter& l : g.labels) valuation_.push_back(valuation_of(a, l));
  }

  result<std::uint32_t> id(product_state p) {
    const std::uint64_t k = (static_cast<std::uint64_t>(p.node) << 32) | p.state;
    if (auto it = ids_.find(k); it != ids_.end()) return it->second;
    if (states_.size() >= max_states_) {
      return fail(errc::limit_exceeded,
                  "product state limit reached (" + std::to_string(max_states_) + " states)");
    }
    const auto n = static_cast<std::uint32_t>(states_.size());
    ids_.emplace(k, n);
    states_.push_back(p);
    out_.emplace_back();
    done_.push_back(false);
    return n;
  }

  result<const std::vector<lazy_edge>*> successors(std::uint32_t s) {
    if (!done_[s]) {
      const product_state p = states_[s];
      std::vector<lazy_edge> out;
      const std::uint64_t v = valuation_[p.node];
      for (const edge& e : a_.out[p.state]) {
        if (!e.label.matches(v)) continue;
        for (const std::uint32_t n : g_.succ[p.node]) {
          COTTL_ASSIGN_OR_RETURN(const std::uint32_t d, id(product_state{n, e.dst}));
          out.push_back(lazy_edge{d, e.acc});
        }
      }
      out_[s] = std::move(out);
      done_[s] = true;
    }
    return &out_[s];
  }

  result<void> check_time() {
    if ((++tick_ & 1023u) == 0 && std::chrono::steady_clock::now() > deadline_) {
      return fail(errc::timeout, "time limit reached exploring the product (" +
                                     std::to_string(states_.size()) + " states)");
    }
    return {};
  }

  const std::vector<product_state>& states() const { return states_; }
  const std::deque<std::vector<lazy_edge>>& out() const { return out_; }

 private:
  const tgba& a_;
  const labelled_graph& g_;
  std::size_t max_states_;
  std::chrono::steady_clock::time_point deadline_;
  unsigned tick_ = 0;
  std::vector<std::uint64_t> valuation_;
  std::unordered_map<std::uint64_t, std::uint32_t> ids_;
  std::vector<product_state> states_;
  std::deque<std::vector<lazy_edge>> out_;  // deque: successor lists never move
  std::vector<bool> done_;
};

result<void> check_graph(const tgba& a, const labelled_graph& g) {
  if (g.labels.size() != g.succ.size()) {
    return fail(errc::invalid_input, "labelled graph: " + std::to_string(g.labels.size()) +
                                         " labels but " + std::to_string(g.succ.size()) +
                                         " successor lists");
  }
  for (std::size_t n = 0; n < g.succ.size(); ++n) {
    for (const std::uint32_t m : g.succ[n]) {
      if (m >= g.succ.size()) {
        return fail(errc::invalid_input, "labelled graph: node " + std::to_string(n) +
                                             " has a successor " + std::to_string(m) +
                                             " out of range");
      }
    }
  }
  for (const std::uint32_t n : g.initial) {
    if (n >= g.succ.size()) {
      return fail(errc::invalid_input,
                  "labelled graph: initial node " + std::to_string(n) + " out of range");
    }
  }
  if (a.initial >= a.out.size()) return fail(errc::invalid_input, "automaton without states");
  return {};
}

}  // namespace

result<product> make_product(const tgba& a, const labelled_graph& g, const limits& bounds) {
  COTTL_RETURN_IF_ERROR(check_graph(a, g));
  lazy_product p(a, g, bounds);
  product r;
  r.acc_sets = a.acc_sets;
  for (const std::uint32_t n : g.initial) {
    COTTL_ASSIGN_OR_RETURN(const std::uint32_t s, p.id(product_state{n, a.initial}));
    r.initial.push_back(s);
  }
  for (std::uint32_t s = 0; s < p.states().size(); ++s) {
    COTTL_RETURN_IF_ERROR(p.check_time());
    COTTL_RETURN_IF_ERROR(p.successors(s));
  }
  r.states = p.states();
  for (const auto& out : p.out()) {
    auto& o = r.out.emplace_back();
    for (const lazy_edge& e : out) o.push_back(product_edge{e.dst, e.acc});
  }
  return r;
}

result<std::optional<graph_lasso>> find_accepting_path(const tgba& a, const labelled_graph& g,
                                                       const limits& bounds) {
  COTTL_RETURN_IF_ERROR(check_graph(a, g));
  lazy_product p(a, g, bounds);
  std::vector<std::uint32_t> init;
  for (const std::uint32_t n : g.initial) {
    COTTL_ASSIGN_OR_RETURN(const std::uint32_t s, p.id(product_state{n, a.initial}));
    init.push_back(s);
  }
  detail::couvreur_search<lazy_product> search(p, a.all_acc());
  COTTL_ASSIGN_OR_RETURN(auto found, search.run(init));
  if (!found) return std::optional<graph_lasso>{};
  graph_lasso l;
  for (const auto& st : found->prefix) l.prefix.push_back(p.states()[st.src].node);
  for (const auto& st : found->cycle) l.cycle.push_back(p.states()[st.src].node);
  return std::optional<graph_lasso>{std::move(l)};
}

labelled_graph graph_of(const ltl::lasso& w) {
  labelled_graph g;
  const std::size_t n = w.prefix.size() + w.loop.size();
  for (const auto& l : w.prefix) g.labels.push_back(l);
  for (const auto& l : w.loop) g.labels.push_back(l);
  for (std::size_t i = 0; i < n; ++i) {
    g.succ.push_back({static_cast<std::uint32_t>(i + 1 < n ? i + 1 : w.prefix.size())});
  }
  g.initial = {0};
  return g;
}

bool accepts(const tgba& a, const ltl::lasso& w) {
  COTTL_ASSERT(!w.loop.empty(), "accepts() needs a lasso with a non-empty loop");
  if (a.out.empty()) return false;
  const labelled_graph g = graph_of(w);
  const limits unbounded{.max_states = SIZE_MAX, .time = std::chrono::hours(24 * 365)};
  auto r = find_accepting_path(a, g, unbounded);
  COTTL_ASSERT(r.has_value(), "lasso membership cannot fail");
  return r->has_value();
}

}  // namespace cottl::automata
