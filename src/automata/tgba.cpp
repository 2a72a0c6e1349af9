#include "cottl/automata/tgba.hpp"

namespace cottl::automata {

std::size_t tgba::num_edges() const noexcept {
  std::size_t n = 0;
  for (const auto& o : out) n += o.size();
  return n;
}

std::uint64_t valuation_of(const tgba& a, const ltl::letter& l) {
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < a.aps.size() && i < 64; ++i) {
    if (l.contains(a.aps[i])) v |= std::uint64_t{1} << i;
  }
  return v;
}

ltl::letter letter_of(const tgba& a, std::uint64_t valuation) {
  ltl::letter l;
  for (std::size_t i = 0; i < a.aps.size() && i < 64; ++i) {
    if ((valuation >> i) & 1u) l.insert(a.aps[i]);
  }
  return l;
}

}  // namespace cottl::automata
