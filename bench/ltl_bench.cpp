// Parse and print throughput on the gold formulas of the datasets (items/s = formulas/s).
// Without the datasets every benchmark reports an error and skips.

#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cottl/ltl/parse.hpp"
#include "cottl/ltl/print.hpp"

namespace {

using namespace cottl::ltl;

struct corpus {
  std::vector<std::string> gold;
  parse_options options;
  std::vector<formula> parsed;
};

corpus load(const char* file, syntax notation, std::vector<std::string> names) {
  corpus c;
  c.options.notation = notation;
  c.options.propositions = std::move(names);
  std::ifstream in(std::filesystem::path(COTTL_DATASETS_DIR) / file);
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t semi = line.rfind(';');
    if (semi == std::string::npos) continue;
    c.gold.push_back(line.substr(semi + 1));
    if (const parse_result r = parse(c.gold.back(), c.options)) c.parsed.push_back(r.value);
  }
  return c;
}

const corpus& dataset(int which) {
  static const corpus drone =
      load("drone_plan.txt", syntax::infix,
           {"landmark_1", "landmark_2", "landmark_3", "red_room", "yellow_room", "green_room",
            "blue_room", "purple_room", "orange_room", "first_floor", "second_floor",
            "third_floor"});
  static const corpus clean_up = load("clean_up.txt", syntax::prefix, {"B", "C", "R", "Y", "X", "Z"});
  static const corpus pick = load("pick_and_place.txt", syntax::prefix, {"S", "A", "R", "Y", "C", "B"});
  return which == 0 ? drone : which == 1 ? clean_up : pick;
}

const char* names[] = {"drone_plan", "clean_up", "pick_and_place"};

void BM_parse(benchmark::State& state) {
  const corpus& c = dataset(static_cast<int>(state.range(0)));
  state.SetLabel(names[state.range(0)]);
  if (c.gold.empty()) {
    state.SkipWithError("datasets not found at " COTTL_DATASETS_DIR);
    return;
  }
  for (auto _ : state) {
    for (const std::string& g : c.gold) benchmark::DoNotOptimize(parse(g, c.options));
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * c.gold.size()));
}

void BM_parse_no_names(benchmark::State& state) {
  const corpus& c = dataset(0);
  state.SetLabel("drone_plan, no --aps");
  if (c.gold.empty()) {
    state.SkipWithError("datasets not found at " COTTL_DATASETS_DIR);
    return;
  }
  for (auto _ : state) {
    for (const std::string& g : c.gold) benchmark::DoNotOptimize(parse(g));
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * c.gold.size()));
}

void BM_print(benchmark::State& state) {
  const corpus& c = dataset(static_cast<int>(state.range(0) / 10));
  const auto style = static_cast<notation>(state.range(0) % 10);
  state.SetLabel(std::string(names[state.range(0) / 10]) + " " +
                 (style == notation::spot ? "spot" : style == notation::prefix ? "prefix" : "spaced"));
  if (c.parsed.empty()) {
    state.SkipWithError("datasets not found at " COTTL_DATASETS_DIR);
    return;
  }
  for (auto _ : state) {
    for (const formula f : c.parsed) benchmark::DoNotOptimize(print(f, style));
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * c.parsed.size()));
}

}  // namespace

BENCHMARK(BM_parse)->Arg(0)->Arg(1)->Arg(2);
BENCHMARK(BM_parse_no_names);
BENCHMARK(BM_print)
    ->Arg(0 + static_cast<int>(notation::spot))
    ->Arg(0 + static_cast<int>(notation::spaced))
    ->Arg(10 + static_cast<int>(notation::prefix))
    ->Arg(20 + static_cast<int>(notation::prefix));

BENCHMARK_MAIN();
