#include "cottl/automata/hoa.hpp"

#include <sstream>

namespace cottl::automata {

namespace {

std::string quoted(std::string_view s) {
  std::string r = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') r += '\\';
    r += c;
  }
  return r + '"';
}

}  // namespace

std::string hoa_label(const cube& c) {
  if (c.is_true()) return "t";
  std::string r;
  for (unsigned i = 0; i < 64; ++i) {
    const bool p = (c.pos >> i) & 1u, n = (c.neg >> i) & 1u;
    if (!p && !n) continue;
    if (!r.empty()) r += '&';
    if (n) r += '!';
    r += std::to_string(i);
  }
  return r;
}

std::string to_hoa(const tgba& a, std::string_view name) {
  std::ostringstream o;
  o << "HOA: v1\n";
  if (!name.empty()) o << "name: " << quoted(name) << "\n";
  o << "States: " << a.num_states() << "\n";
  o << "Start: " << a.initial << "\n";
  o << "AP: " << a.aps.size();
  for (const std::string& p : a.aps) o << ' ' << quoted(p);
  o << "\n";
  if (a.acc_sets == 0) {
    o << "acc-name: all\nAcceptance: 0 t\n";
  } else {
    if (a.acc_sets == 1) {
      o << "acc-name: Buchi\n";
    } else {
      o << "acc-name: generalized-Buchi " << a.acc_sets << "\n";
    }
    o << "Acceptance: " << a.acc_sets;
    for (unsigned j = 0; j < a.acc_sets; ++j) o << (j == 0 ? " " : "&") << "Inf(" << j << ")";
    o << "\n";
  }
  o << "properties: trans-labels explicit-labels trans-acc\n";
  o << "--BODY--\n";
  for (std::size_t s = 0; s < a.num_states(); ++s) {
    o << "State: " << s;
    if (s < a.names.size()) o << ' ' << quoted(a.names[s]);
    o << "\n";
    for (const edge& e : a.out[s]) {
      o << '[' << hoa_label(e.label) << "] " << e.dst;
      if (e.acc != 0) {
        o << " {";
        bool first = true;
        for (unsigned j = 0; j < a.acc_sets; ++j) {
          if ((e.acc >> j) & 1u) {
            o << (first ? "" : " ") << j;
            first = false;
          }
        }
        o << '}';
      }
      o << "\n";
    }
  }
  o << "--END--\n";
  return o.str();
}

}  // namespace cottl::automata
