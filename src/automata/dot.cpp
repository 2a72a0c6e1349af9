#include "cottl/automata/dot.hpp"

#include <sstream>

namespace cottl::automata {

namespace {

std::string escaped(std::string_view s) {
  std::string r;
  for (const char c : s) {
    if (c == '"' || c == '\\') r += '\\';
    if (c == '\n') {
      r += "\\n";
      continue;
    }
    r += c;
  }
  return r;
}

}  // namespace

std::string cube_to_string(const tgba& a, const cube& c) {
  if (c.is_true()) return "1";
  std::string r;
  for (unsigned i = 0; i < 64 && i < a.aps.size(); ++i) {
    const bool p = (c.pos >> i) & 1u, n = (c.neg >> i) & 1u;
    if (!p && !n) continue;
    if (!r.empty()) r += " & ";
    if (n) r += '!';
    r += a.aps[i];
  }
  return r;
}

std::string to_dot(const tgba& a) {
  std::ostringstream o;
  o << "digraph tgba {\n  rankdir=LR;\n  node [shape=circle];\n";
  o << "  init [shape=point, label=\"\"];\n";
  for (std::size_t s = 0; s < a.num_states(); ++s) {
    o << "  " << s << " [label=\"" << s;
    if (s < a.names.size()) o << "\\n" << escaped(a.names[s]);
    o << "\"];\n";
  }
  if (a.num_states() > 0) o << "  init -> " << a.initial << ";\n";
  for (std::size_t s = 0; s < a.num_states(); ++s) {
    for (const edge& e : a.out[s]) {
      o << "  " << s << " -> " << e.dst << " [label=\"" << escaped(cube_to_string(a, e.label));
      if (e.acc != 0) {
        o << "\\n{";
        bool first = true;
        for (unsigned j = 0; j < a.acc_sets; ++j) {
          if ((e.acc >> j) & 1u) {
            o << (first ? "" : ",") << j;
            first = false;
          }
        }
        o << '}';
      }
      o << "\"];\n";
    }
  }
  o << "}\n";
  return o.str();
}

}  // namespace cottl::automata
