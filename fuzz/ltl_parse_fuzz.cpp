// libFuzzer target for both parsers: no input may crash, hang or trip a sanitizer, every
// failure carries a diagnostic with a column inside the input, and every formula read prints
// in each round-tripping style and reads back as itself.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "cottl/ltl/parse.hpp"
#include "cottl/ltl/print.hpp"

using namespace cottl::ltl;

namespace {

[[noreturn]] void broken(const char* what, std::string_view text) {
  std::fprintf(stderr, "fuzz: %s on input of %zu bytes: %.*s\n", what, text.size(),
               static_cast<int>(text.size() > 200 ? 200 : text.size()), text.data());
  std::abort();
}

void check(std::string_view text, const parse_options& options) {
  const parse_result r = parse(text, options);
  if (!r) {
    if (r.diagnostics.empty()) broken("failure without a diagnostic", text);
    for (const diagnostic& d : r.diagnostics) {
      if (d.column < 1 || d.column > text.size() + 1) broken("diagnostic column out of range", text);
      if (d.message.empty()) broken("empty diagnostic message", text);
    }
    return;
  }
  for (const notation n : {notation::spot, notation::prefix, notation::spaced, notation::utf8}) {
    parse_options back;
    back.notation = n == notation::prefix ? syntax::prefix : syntax::infix;
    const std::string printed = print(r.value, n);
    // An n-ary & prints in prefix as n - 1 nested binary operators, so the nesting of the
    // printed text is bounded by its length, not by the formula's depth.
    back.max_depth = printed.size() + 8;
    const parse_result again = parse(printed, back);
    if (!again || again.value != r.value) broken("print/parse round trip", text);
  }
  (void)print(r.value, notation::latex);
  (void)print(r.value, notation::spot, options.propositions);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  parse_options plain;
  parse_options names;
  names.propositions = {"R", "X", "Fox Theatre", "Joe's Diner", "Elm St", "a"};
  names.max_depth = 64;  // a small limit exercises the depth diagnostics
  for (const syntax s : {syntax::infix, syntax::prefix, syntax::automatic}) {
    plain.notation = s;
    names.notation = s;
    check(text, plain);
    check(text, names);
  }
  return 0;
}
