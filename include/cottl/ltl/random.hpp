#pragma once
// A seeded random generator of formulas and lassos, for property and differential tests.

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "cottl/ltl/formula.hpp"
#include "cottl/ltl/lasso.hpp"

namespace cottl::ltl {

struct random_options {
  std::vector<std::string> propositions = {"a", "b", "c"};
  std::size_t size = 10;  ///< target number of nodes
  bool boolean_connectives = true;  ///< allow -> <-> xor
  bool weak_strong = true;          ///< allow W and M
};

/// A random formula of about `options.size` nodes, drawn with `rng`.
[[nodiscard]] formula random_formula(std::mt19937_64& rng, const random_options& options = {});

/// A random lasso over `propositions` with prefix length <= max_prefix and
/// 1 <= loop length <= max_loop.
[[nodiscard]] lasso random_lasso(std::mt19937_64& rng, const std::vector<std::string>& propositions,
                                 std::size_t max_prefix = 3, std::size_t max_loop = 3);

}  // namespace cottl::ltl
