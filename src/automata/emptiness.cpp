#include "cottl/automata/emptiness.hpp"

#include <chrono>

#include "emptiness_internal.hpp"

namespace cottl::automata {

namespace {

// The explicit automaton seen through the interface of detail::couvreur_search.
class explicit_graph {
 public:
  explicit_graph(const tgba& a, const limits& bounds)
      : a_(a), deadline_(std::chrono::steady_clock::now() + bounds.time) {}

  result<const std::vector<edge>*> successors(std::uint32_t s) const { return &a_.out[s]; }

  result<void> check_time() {
    if ((++tick_ & 1023u) == 0 && std::chrono::steady_clock::now() > deadline_) {
      return fail(errc::timeout, "time limit reached in the emptiness check");
    }
    return {};
  }

 private:
  const tgba& a_;
  std::chrono::steady_clock::time_point deadline_;
  unsigned tick_ = 0;
};

}  // namespace

result<std::optional<run>> find_accepting_run(const tgba& a, const limits& bounds) {
  if (a.out.empty()) return std::optional<run>{};
  explicit_graph g(a, bounds);
  detail::couvreur_search<explicit_graph> search(g, a.all_acc());
  COTTL_ASSIGN_OR_RETURN(auto found, search.run({a.initial}));
  if (!found) return std::optional<run>{};
  run r;
  for (const auto& st : found->prefix) r.prefix.push_back({st.src, st.edge});
  for (const auto& st : found->cycle) r.cycle.push_back({st.src, st.edge});
  return std::optional<run>{std::move(r)};
}

ltl::lasso word_of(const tgba& a, const run& r) {
  ltl::lasso w;
  for (const auto& st : r.prefix) w.prefix.push_back(letter_of(a, a.out[st.src][st.edge].label.pos));
  for (const auto& st : r.cycle) w.loop.push_back(letter_of(a, a.out[st.src][st.edge].label.pos));
  return w;
}

result<bool> is_empty(const tgba& a, const limits& bounds) {
  COTTL_ASSIGN_OR_RETURN(auto found, find_accepting_run(a, bounds));
  return !found.has_value();
}

}  // namespace cottl::automata
