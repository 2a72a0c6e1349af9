// Instructions translated per second by the offline rules translator (labelling, composition
// and the automata check), and instructions labelled per second by the role labeller.

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "cottl/nlp/domain.hpp"
#include "cottl/nlp/srl.hpp"
#include "cottl/rules/translator.hpp"

namespace {

const std::vector<std::string>& drone_instructions() {
  static const std::vector<std::string> v = {
      "fly to the blue room",
      "visit the red room and then land on the second floor",
      "keep away from landmark two until you reach the purple room",
      "go to landmark one and avoid the orange room",
      "remain on the second floor while you fly to landmark one",
      "enter the orange room via the red room",
      "head to the purple room after you have visited landmark three",
      "fly to the orange room avoiding landmark one . once you are in the orange room you may "
      "visit landmark one",
  };
  return v;
}

void run(benchmark::State& state, bool check) {
  auto d = cottl::nlp::load_domain("drone_plan");
  if (!d) {
    state.SkipWithError(d.error().what().c_str());
    return;
  }
  auto t = cottl::rules::rules_translator::make(*d, {.learn_from_examples = true, .check = check});
  if (!t) {
    state.SkipWithError(t.error().what().c_str());
    return;
  }
  const auto& v = drone_instructions();
  std::size_t i = 0;
  for (auto _ : state) {
    auto tr = (*t)->translate(v[i++ % v.size()]);
    benchmark::DoNotOptimize(tr);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

void bm_translate_checked(benchmark::State& state) { run(state, true); }
void bm_translate_unchecked(benchmark::State& state) { run(state, false); }

void bm_label(benchmark::State& state) {
  auto d = cottl::nlp::load_domain("drone_plan");
  if (!d) {
    state.SkipWithError(d.error().what().c_str());
    return;
  }
  const cottl::nlp::role_labeller lab(*d);
  const auto& v = drone_instructions();
  std::size_t i = 0;
  for (auto _ : state) {
    auto l = lab.label(v[i++ % v.size()]);
    benchmark::DoNotOptimize(l);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

}  // namespace

BENCHMARK(bm_translate_checked);
BENCHMARK(bm_translate_unchecked);
BENCHMARK(bm_label);
BENCHMARK_MAIN();
