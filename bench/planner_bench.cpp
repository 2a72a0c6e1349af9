// Planning time against map size: N x N grids (4-connected, cost 1) with a few labelled cells and
// a band of forbidden cells, for an ordered-visits-with-avoidance formula and a patrol formula.
// Counters: product states built, loop entries searched, (state, mask) pairs settled.

#include <benchmark/benchmark.h>

#include <random>
#include <string>

#include "cottl/ltl/parse.hpp"
#include "cottl/planner/map.hpp"
#include "cottl/planner/plan.hpp"

namespace {

using namespace cottl;

planner::map labelled_grid(std::uint32_t n) {
  planner::map g = planner::grid_map(n, n);
  std::mt19937_64 rng(20261213);
  auto cell = [&] { return static_cast<std::uint32_t>(rng() % n); };
  for (const char* p : {"a", "b", "c", "f"}) {
    for (int k = 0; k < 3; ++k) planner::label(g, cell(), cell(), p);
  }
  // A wall of d across the middle with a gap; e scattered.
  for (std::uint32_t x = 0; x + 2 < n; ++x) planner::label(g, x, n / 2, "d");
  for (std::uint32_t k = 0; k < n; ++k) planner::label(g, cell(), cell(), "e");
  return g;
}

// Sizes 20 and 19 (nodes of the syntax tree).
constexpr const char* sequence = "F (a & F (b & F c)) & G !d & (!e U b) & G (f -> X !f)";
constexpr const char* patrol = "G F a & G F b & G F c & G !d & (!e U a)";

void run(benchmark::State& state, const char* text) {
  const auto n = static_cast<std::uint32_t>(state.range(0));
  const planner::map g = labelled_grid(n);
  const ltl::formula f = *ltl::parse_formula(text);
  planner::plan_options o;
  o.search.bounds.max_states = 5'000'000;
  planner::lasso_plan last;
  for (auto _ : state) {
    auto p = planner::plan(g, f, o);
    if (!p) {
      state.SkipWithError(p.error().what().c_str());
      return;
    }
    last = std::move(*p);
    benchmark::DoNotOptimize(last.moves);
  }
  state.counters["regions"] = double(g.regions.size());
  state.counters["formula_size"] = double(f.length());
  state.counters["automaton_states"] = double(last.stats.automaton_states);
  state.counters["product_states"] = double(last.stats.product_states);
  state.counters["cycle_searches"] = double(last.stats.cycle_searches);
  state.counters["cycle_states"] = double(last.stats.cycle_states);
  state.SetLabel(last.exists ? "plan cost " + std::to_string(static_cast<long long>(last.cost))
                             : std::string("no plan"));
}

void bm_sequence(benchmark::State& state) { run(state, sequence); }
void bm_patrol(benchmark::State& state) { run(state, patrol); }

BENCHMARK(bm_sequence)->Arg(10)->Arg(30)->Arg(50)->Arg(100)->Unit(benchmark::kMillisecond);
BENCHMARK(bm_patrol)->Arg(10)->Arg(30)->Arg(50)->Arg(100)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
