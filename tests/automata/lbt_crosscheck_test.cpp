// Independent cross-check against Debian's `lbt` (GPVW'95 translator, LBTT output): on random
// formulas, our automaton, lbt's automaton and the reference semantics agree on random lassos.

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <unistd.h>

#include "cottl/automata/product.hpp"
#include "cottl/automata/translate.hpp"
#include "cottl/ltl/lasso.hpp"
#include "cottl/ltl/print.hpp"
#include "cottl/ltl/random.hpp"

namespace cottl::automata {
namespace {

using ltl::formula;
using ltl::op;

// lbt's input: prefix notation with ! & | i e ^ U V X F G, t, f, propositions p<N>.
std::string to_lbt(formula f) {
  auto bin = [](const char* o, const std::string& a, const std::string& b) {
    return std::string(o) + " " + a + " " + b;
  };
  switch (f.kind()) {
    case op::tt: return "t";
    case op::ff: return "f";
    case op::ap: return f.name();
    case op::neg: return "! " + to_lbt(f[0]);
    case op::next: return "X " + to_lbt(f[0]);
    case op::eventually: return "F " + to_lbt(f[0]);
    case op::always: return "G " + to_lbt(f[0]);
    case op::conj:
    case op::disj: {
      std::string r = to_lbt(f[f.arity() - 1]);
      for (std::size_t i = f.arity() - 1; i-- > 0;) {
        r = bin(f.is(op::conj) ? "&" : "|", to_lbt(f[i]), r);
      }
      return r;
    }
    case op::implies: return bin("i", to_lbt(f[0]), to_lbt(f[1]));
    case op::iff: return bin("e", to_lbt(f[0]), to_lbt(f[1]));
    case op::exclusive_or: return bin("^", to_lbt(f[0]), to_lbt(f[1]));
    case op::until: return bin("U", to_lbt(f[0]), to_lbt(f[1]));
    case op::release: return bin("V", to_lbt(f[0]), to_lbt(f[1]));
    case op::weak_until:  // a W b = (a U b) | G a
      return bin("|", bin("U", to_lbt(f[0]), to_lbt(f[1])), "G " + to_lbt(f[0]));
    case op::strong_release:  // a M b = b U (a & b)
      return bin("U", to_lbt(f[1]), bin("&", to_lbt(f[0]), to_lbt(f[1])));
  }
  return "t";
}

// A guard of an LBTT transition, evaluated on a valuation (bit i = p<i>).
bool eval_guard(std::istringstream& in, std::uint64_t v, bool& ok) {
  std::string t;
  if (!(in >> t)) {
    ok = false;
    return false;
  }
  if (t == "t") return true;
  if (t == "f") return false;
  if (t == "!") return !eval_guard(in, v, ok);
  if (t == "&" || t == "|") {
    const bool a = eval_guard(in, v, ok);
    const bool b = eval_guard(in, v, ok);
    return t == "&" ? a && b : a || b;
  }
  if (t.size() > 1 && t[0] == 'p') return (v >> std::stoul(t.substr(1))) & 1u;
  ok = false;
  return false;
}

// Reads lbt's automaton (state-based generalized Büchi) as a TGBA over p0..p(n-1): each
// transition becomes one edge per satisfying minterm, with the source state's sets.
tgba read_lbtt(const std::string& text, unsigned num_aps, bool& ok) {
  std::istringstream in(text);
  std::size_t states = 0;
  unsigned sets = 0;
  in >> states >> sets;
  tgba a;
  for (unsigned i = 0; i < num_aps; ++i) a.aps.push_back("p" + std::to_string(i));
  a.acc_sets = sets;
  a.out.resize(states);
  ok = static_cast<bool>(in);
  int initial_states = 0;
  for (std::size_t k = 0; k < states && ok; ++k) {
    long id = 0, init = 0;
    in >> id >> init;
    if (init) {
      a.initial = static_cast<std::uint32_t>(id);
      ++initial_states;
    }
    std::uint32_t acc = 0;
    for (long s; in >> s && s != -1;) acc |= 1u << s;
    std::string line;
    std::getline(in, line);
    for (long dst; in >> dst && dst != -1;) {
      std::getline(in, line);
      for (std::uint64_t v = 0; v < (1u << num_aps); ++v) {
        std::istringstream g(line);
        if (eval_guard(g, v, ok)) {
          a.out[id].push_back(edge{static_cast<std::uint32_t>(dst),
                                   cube{v, ~v & ((1u << num_aps) - 1)}, acc});
        }
      }
    }
  }
  if (states > 0 && initial_states != 1) ok = false;  // lbt marks one initial state
  return a;
}

bool have_lbt() { return std::system("command -v lbt >/dev/null 2>&1") == 0; }

TEST(LbtCrossCheck, SameLanguageOnRandomLassos) {
  if (!have_lbt()) GTEST_SKIP() << "lbt is not installed (Debian package lbt); cross-check skipped";
  const std::vector<std::string> aps = {"p0", "p1", "p2"};
  std::mt19937_64 rng(4242);
  ltl::random_options opts;
  opts.propositions = aps;
  const std::string tmp = (std::filesystem::temp_directory_path() /
                           ("cottl_lbt_" + std::to_string(::getpid()) + ".ltl")).string();
  int compared = 0;
  for (int i = 0; i < 300; ++i) {
    opts.size = 3 + static_cast<std::size_t>(i % 8);
    const formula f = ltl::random_formula(rng, opts);
    {
      std::ofstream out(tmp);
      out << to_lbt(f) << "\n";
    }
    std::string text;
    if (FILE* p = ::popen(("lbt < " + tmp).c_str(), "r")) {
      char buf[4096];
      for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) text.append(buf, n);
      ASSERT_EQ(::pclose(p), 0) << to_lbt(f);
    }
    bool ok = true;
    const tgba theirs = read_lbtt(text, 3, ok);
    ASSERT_TRUE(ok) << "could not read lbt's output for " << to_lbt(f) << ":\n" << text;
    auto ours = translate(f);
    ASSERT_TRUE(ours.has_value());
    for (int k = 0; k < 10; ++k) {
      const ltl::lasso w = ltl::random_lasso(rng, aps, 3, 3);
      const bool a = accepts(*ours, w);
      ASSERT_EQ(a, accepts(theirs, w)) << ltl::to_string(f) << " on " << ltl::to_string(w);
      ASSERT_EQ(a, ltl::holds(f, w)) << ltl::to_string(f) << " on " << ltl::to_string(w);
    }
    ++compared;
  }
  std::filesystem::remove(tmp);
  EXPECT_EQ(compared, 300);
}

}  // namespace
}  // namespace cottl::automata
