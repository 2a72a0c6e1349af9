// Seeded random formulas and lassos. Formulas are drawn top-down: a node of size n picks an
// operator, then splits the remaining n-1 nodes among its operands (as Spot's randltl does).

#include "cottl/ltl/random.hpp"

#include <algorithm>

#include "cottl/base/assert.hpp"

namespace cottl::ltl {

namespace {

std::size_t uniform(std::mt19937_64& rng, std::size_t lo, std::size_t hi) {
  return std::uniform_int_distribution<std::size_t>(lo, hi)(rng);
}

formula draw(std::mt19937_64& rng, const random_options& o, std::size_t size) {
  if (size <= 1) {
    // Mostly propositions; a constant now and then exercises the folding rules.
    if (uniform(rng, 0, 19) == 0) return uniform(rng, 0, 1) ? formula::tt() : formula::ff();
    return formula::ap(o.propositions[uniform(rng, 0, o.propositions.size() - 1)]);
  }
  std::vector<op> choices = {op::neg, op::next, op::eventually, op::always};
  if (size >= 3) {
    choices.insert(choices.end(), {op::conj, op::disj, op::until, op::release});
    if (o.boolean_connectives) choices.insert(choices.end(), {op::implies, op::iff, op::exclusive_or});
    if (o.weak_strong) choices.insert(choices.end(), {op::weak_until, op::strong_release});
  }
  const op k = choices[uniform(rng, 0, choices.size() - 1)];
  if (size < 3 || k == op::neg || k == op::next || k == op::eventually || k == op::always) {
    return formula::unary(k, draw(rng, o, size - 1));
  }
  const std::size_t left = uniform(rng, 1, size - 2);
  const formula a = draw(rng, o, left);
  const formula b = draw(rng, o, size - 1 - left);
  return formula::binary(k, a, b);
}

}  // namespace

formula random_formula(std::mt19937_64& rng, const random_options& options) {
  COTTL_ASSERT(!options.propositions.empty(), "random_formula() needs propositions");
  return draw(rng, options, std::max<std::size_t>(options.size, 1));
}

lasso random_lasso(std::mt19937_64& rng, const std::vector<std::string>& propositions,
                   std::size_t max_prefix, std::size_t max_loop) {
  const auto letter_of = [&] {
    letter l;
    for (const std::string& p : propositions) {
      if (uniform(rng, 0, 1)) l.insert(p);
    }
    return l;
  };
  lasso w;
  const std::size_t prefix = uniform(rng, 0, max_prefix);
  const std::size_t loop = uniform(rng, 1, std::max<std::size_t>(max_loop, 1));
  for (std::size_t i = 0; i < prefix; ++i) w.prefix.push_back(letter_of());
  for (std::size_t i = 0; i < loop; ++i) w.loop.push_back(letter_of());
  return w;
}

}  // namespace cottl::ltl
