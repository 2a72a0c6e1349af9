// Grounding recall on the development data: for each instruction, the set of grounded
// propositions must equal the set of propositions of its gold formula. The floors below are
// regression guards set a little under the measured rates (see data/domains/README.md).
// Set COTTL_GROUND_MISSES=FILE to write every miss to FILE for inspection.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "cottl/ltl/parse.hpp"
#include "cottl/nlp/domain.hpp"
#include "cottl/nlp/ground.hpp"

namespace {

using cottl::nlp::grounder;

void collect(cottl::ltl::formula f, std::set<std::string>& out) {
  if (f.is(cottl::ltl::op::ap)) {
    out.insert(f.name());
    return;
  }
  for (const auto& g : f.operands()) collect(g, out);
}

struct rate {
  std::size_t total = 0;
  std::size_t equal = 0;
  std::size_t unparsed = 0;
  [[nodiscard]] double value() const { return total == 0 ? 0.0 : double(equal) / double(total); }
};

rate measure(const std::string& name) {
  rate r;
  const std::filesystem::path file =
      std::filesystem::path(COTTL_DATASETS_DIR) / (name + ".txt");
  auto d = cottl::nlp::load_domain(name);
  EXPECT_TRUE(d.has_value()) << (d ? "" : d.error().what());
  if (!d) return r;
  const grounder g(*d);
  const auto options = d->parse_options();
  std::ifstream in(file);
  std::ofstream misses;
  if (const char* out = std::getenv("COTTL_GROUND_MISSES"); out != nullptr) {
    misses.open(std::string(out) + "." + name, std::ios::trunc);
  }
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto semi = line.rfind(';');
    if (semi == std::string::npos) continue;
    const std::string instruction = line.substr(0, semi);
    auto gold = cottl::ltl::parse_formula(line.substr(semi + 1), options);
    if (!gold) {
      ++r.unparsed;  // reported apart, as the evaluator does
      continue;
    }
    std::set<std::string> want;
    collect(*gold, want);
    const auto got_list = g.ground(instruction).propositions();
    const std::set<std::string> got(got_list.begin(), got_list.end());
    ++r.total;
    if (got == want) {
      ++r.equal;
    } else if (misses.is_open()) {
      std::string w, h;
      for (const auto& p : want) w += p + " ";
      for (const auto& p : got) h += p + " ";
      misses << "gold{" << w << "} got{" << h << "} " << instruction << "\n";
    }
  }
  return r;
}

class ground_recall : public ::testing::TestWithParam<std::pair<const char*, double>> {};

TEST_P(ground_recall, above_floor) {
  const auto [name, floor] = GetParam();
  if (!std::filesystem::exists(std::filesystem::path(COTTL_DATASETS_DIR) / (std::string(name) + ".txt"))) {
    GTEST_SKIP() << "datasets not found at " << COTTL_DATASETS_DIR;
  }
  const rate r = measure(name);
  ASSERT_GT(r.total, 100U);
  std::printf("[ recall ] %s: %zu/%zu = %.4f (%zu gold formulas do not parse)\n", name, r.equal,
              r.total, r.value(), r.unparsed);
  EXPECT_GE(r.value(), floor) << name;
}

INSTANTIATE_TEST_SUITE_P(dev, ground_recall,
                         ::testing::Values(std::pair{"drone_plan", 0.935},
                                           std::pair{"clean_up", 0.975},
                                           std::pair{"pick_and_place", 0.94}),
                         [](const auto& info) { return std::string(info.param.first); });

}  // namespace
