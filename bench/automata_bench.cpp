// Automata engine figures: equivalence checks per second on dataset-sized pairs, and automaton
// size and translation time as formula size grows.
//
//   build/bin/bench_automata                      all benchmarks
//   build/bin/bench_automata --benchmark_filter=Translate

#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "cottl/automata/check.hpp"
#include "cottl/automata/translate.hpp"
#include "cottl/ltl/parse.hpp"
#include "cottl/ltl/random.hpp"

namespace {

using cottl::ltl::formula;

// Distinct gold formulas of a dataset file (empty when the datasets are absent).
std::vector<formula> gold(const char* file, cottl::ltl::syntax s, std::vector<std::string> aps) {
  const std::filesystem::path path = std::filesystem::path(COTTL_DATASETS_DIR) / file;
  std::ifstream in(path);
  cottl::ltl::parse_options po;
  po.notation = s;
  po.propositions = std::move(aps);
  std::vector<formula> out;
  for (std::string line; std::getline(in, line);) {
    const auto semi = line.rfind(';');
    if (semi == std::string::npos) continue;
    auto f = cottl::ltl::parse_formula(line.substr(semi + 1), po);
    if (f && std::find(out.begin(), out.end(), *f) == out.end()) out.push_back(*f);
  }
  return out;
}

void run_pairs(benchmark::State& state, const std::vector<formula>& fs) {
  if (fs.size() < 2) {
    state.SkipWithError("datasets not found");
    return;
  }
  std::size_t i = 0, j = 1, equivalent = 0, checks = 0;
  for (auto _ : state) {
    auto e = cottl::automata::equivalent(fs[i], fs[j]);
    if (!e) {
      state.SkipWithError(e.error().what().c_str());
      return;
    }
    equivalent += e->equivalent;
    ++checks;
    if (++j == fs.size()) j = ++i + 1;
    if (j >= fs.size()) i = 0, j = 1;
  }
  state.counters["checks/s"] = benchmark::Counter(static_cast<double>(checks), benchmark::Counter::kIsRate);
  state.counters["distinct"] = static_cast<double>(fs.size());
}

void BM_EquivalentDrone(benchmark::State& state) {
  static const auto fs = gold("drone_plan.txt", cottl::ltl::syntax::infix, {});
  run_pairs(state, fs);
}
BENCHMARK(BM_EquivalentDrone);

void BM_EquivalentCleanUp(benchmark::State& state) {
  static const auto fs =
      gold("clean_up.txt", cottl::ltl::syntax::prefix, {"B", "C", "R", "Y", "X", "Z"});
  run_pairs(state, fs);
}
BENCHMARK(BM_EquivalentCleanUp);

void BM_EquivalentPickAndPlace(benchmark::State& state) {
  static const auto fs =
      gold("pick_and_place.txt", cottl::ltl::syntax::prefix, {"S", "A", "R", "Y", "C", "B"});
  run_pairs(state, fs);
}
BENCHMARK(BM_EquivalentPickAndPlace);

// Random formulas of size ~N over 6 propositions (seeded): average states and edges per
// automaton, and the time per translation.
void BM_Translate(benchmark::State& state) {
  const auto size = static_cast<std::size_t>(state.range(0));
  std::mt19937_64 rng(1234);
  cottl::ltl::random_options opts;
  opts.propositions = {"a", "b", "c", "d", "e", "f"};
  opts.size = size;
  std::vector<formula> fs;
  for (int i = 0; i < 50; ++i) fs.push_back(cottl::ltl::random_formula(rng, opts));
  double states = 0, edges = 0, n = 0;
  std::size_t k = 0;
  for (auto _ : state) {
    auto a = cottl::automata::translate(fs[k++ % fs.size()]);
    if (!a) {
      state.SkipWithError(a.error().what().c_str());
      return;
    }
    states += static_cast<double>(a->num_states());
    edges += static_cast<double>(a->num_edges());
    ++n;
  }
  state.counters["states"] = states / n;
  state.counters["edges"] = edges / n;
}
BENCHMARK(BM_Translate)->Arg(5)->Arg(10)->Arg(15)->Arg(20)->Arg(30)->Arg(40)->Unit(benchmark::kMicrosecond);

// Instruction-shaped formulas: a sequence of N visits avoiding one room, F(a1 & F(a2 & ...)) &
// G !z, over N+1 propositions.
void BM_TranslateSequence(benchmark::State& state) {
  const auto n = static_cast<int>(state.range(0));
  formula f = formula::ap("r" + std::to_string(n));
  for (int i = n - 1; i >= 1; --i) f = formula::conj(formula::ap("r" + std::to_string(i)), formula::eventually(f));
  f = formula::conj(formula::eventually(f), formula::always(formula::neg(formula::ap("z"))));
  double states = 0, edges = 0, runs = 0;
  for (auto _ : state) {
    auto a = cottl::automata::translate(f);
    states += static_cast<double>(a->num_states());
    edges += static_cast<double>(a->num_edges());
    ++runs;
  }
  state.counters["states"] = states / runs;
  state.counters["edges"] = edges / runs;
  state.counters["length"] = static_cast<double>(f.length());
}
BENCHMARK(BM_TranslateSequence)->DenseRange(2, 14, 4)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
