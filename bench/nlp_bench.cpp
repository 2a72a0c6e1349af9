// Grounding throughput on the development instructions: items/s = instructions grounded
// per second, one thread and several threads sharing one grounder.

#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cottl/nlp/domain.hpp"
#include "cottl/nlp/ground.hpp"

namespace {

struct corpus {
  cottl::nlp::grounder grounder;
  std::vector<std::string> instructions;
};

corpus* load(const std::string& name) {
  auto d = cottl::nlp::load_domain(name);
  if (!d) return nullptr;
  auto* c = new corpus{cottl::nlp::grounder(*d), {}};
  std::ifstream in(std::filesystem::path(COTTL_DATASETS_DIR) / (name + ".txt"));
  std::string line;
  while (std::getline(in, line)) {
    const auto semi = line.rfind(';');
    c->instructions.push_back(semi == std::string::npos ? line : line.substr(0, semi));
  }
  return c;
}

const corpus* get(const std::string& name) {
  static corpus* drone = load("drone_plan");
  static corpus* clean = load("clean_up");
  static corpus* pick = load("pick_and_place");
  if (name == "drone_plan") return drone;
  if (name == "clean_up") return clean;
  return pick;
}

void ground_dataset(benchmark::State& state, const char* name) {
  const corpus* c = get(name);
  if (c == nullptr || c->instructions.empty()) {
    state.SkipWithError("domain or dataset not found");
    return;
  }
  std::size_t i = static_cast<std::size_t>(state.thread_index()) * 97;
  for (auto _ : state) {
    auto g = c->grounder.ground(c->instructions[i % c->instructions.size()]);
    benchmark::DoNotOptimize(g);
    ++i;
  }
  state.SetItemsProcessed(state.iterations());
}

void tokenize_dataset(benchmark::State& state) {
  const corpus* c = get("drone_plan");
  if (c == nullptr || c->instructions.empty()) {
    state.SkipWithError("dataset not found");
    return;
  }
  std::size_t i = 0;
  for (auto _ : state) {
    auto t = cottl::nlp::tokenize(c->instructions[i % c->instructions.size()]);
    benchmark::DoNotOptimize(t);
    ++i;
  }
  state.SetItemsProcessed(state.iterations());
}

void build_grounder(benchmark::State& state) {
  auto d = cottl::nlp::load_domain("drone_plan");
  if (!d) {
    state.SkipWithError("domain not found");
    return;
  }
  for (auto _ : state) {
    cottl::nlp::grounder g(*d);
    benchmark::DoNotOptimize(g);
  }
}

}  // namespace

BENCHMARK_CAPTURE(ground_dataset, drone_plan, "drone_plan");
BENCHMARK_CAPTURE(ground_dataset, clean_up, "clean_up");
BENCHMARK_CAPTURE(ground_dataset, pick_and_place, "pick_and_place");
BENCHMARK_CAPTURE(ground_dataset, drone_plan_2_threads, "drone_plan")->Threads(2)->UseRealTime();
BENCHMARK(tokenize_dataset);
BENCHMARK(build_grounder);

BENCHMARK_MAIN();
