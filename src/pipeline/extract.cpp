// Final-formula extraction.

#include "cottl/pipeline/extract.hpp"

#include <algorithm>
#include <array>
#include <cctype>

#include "cottl/base/text.hpp"

namespace cottl::pipeline {

namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

/// Removes wrapping that is not part of a formula.
std::string clean(std::string_view s) {
  std::string t(trim(s));
  bool changed = true;
  while (changed && !t.empty()) {
    changed = false;
    for (std::string_view wrap : {"**", "```", "`", "$", "\"", "'"}) {
      const bool quote = wrap == "\"" || wrap == "'";
      // A quote pair wraps the whole answer only when no other quote is inside (`"a" U "b"`).
      if (quote && std::count(t.begin(), t.end(), wrap[0]) != 2) continue;
      if (t.size() >= 2 * wrap.size() && t.starts_with(wrap) && t.ends_with(wrap)) {
        t = std::string(trim(std::string_view(t).substr(wrap.size(), t.size() - 2 * wrap.size())));
        changed = true;
      }
    }
    for (std::string_view lead : {"**", ":", "`", "$"}) {
      if (t.starts_with(lead)) {
        t = std::string(trim(std::string_view(t).substr(lead.size())));
        changed = true;
      }
    }
    for (std::string_view tail : {"**", "`", "$", "."}) {
      if (t.ends_with(tail)) {
        t = std::string(trim(std::string_view(t).substr(0, t.size() - tail.size())));
        changed = true;
      }
    }
  }
  return t;
}

std::string_view before_finish(std::string_view text) {
  const auto at = text.find("FINISH");
  return at == std::string_view::npos ? text : text.substr(0, at);
}

}  // namespace

std::optional<std::string> extract_formula(std::string_view completion) {
  const std::string_view text = before_finish(completion);
  const std::string low = lower(text);
  // Markers, most specific first; the last occurrence of the first marker found wins.
  static constexpr std::array<std::string_view, 8> markers = {
      "final formula", "final ltl formula", "final answer", "so the answer is",
      "the answer is", "answer",            "ltl formula",  "formula"};
  for (std::string_view marker : markers) {
    std::size_t at = low.rfind(marker);
    while (at != std::string::npos) {
      std::size_t rest = at + marker.size();
      // "Final formula**:" and "answer is:" forms.
      while (rest < low.size() && (low[rest] == '*' || low[rest] == ' ')) ++rest;
      bool ok = false;
      if (rest < low.size() && low[rest] == ':') {
        ++rest;
        ok = true;
      } else if (marker.ends_with(" is")) {
        ok = true;
      } else if (low.compare(rest, 3, "is ") == 0 || low.compare(rest, 3, "is:") == 0) {
        rest += 3;
        ok = true;
      }
      if (ok) {
        std::string_view tail = text.substr(rest);
        // The formula is on the marker's line, or on the next non-empty one.
        std::string_view line = tail.substr(0, tail.find('\n'));
        if (clean(line).empty()) {
          std::size_t pos = tail.find('\n');
          while (pos != std::string_view::npos) {
            const std::string_view rest_text = tail.substr(pos + 1);
            const std::string_view next = rest_text.substr(0, rest_text.find('\n'));
            if (!clean(next).empty()) {
              line = next;
              break;
            }
            pos = rest_text.find('\n') == std::string_view::npos
                      ? std::string_view::npos
                      : pos + 1 + rest_text.find('\n');
          }
        }
        std::string f = clean(line);
        if (!f.empty()) return f;
      }
      if (at == 0) break;
      at = low.rfind(marker, at - 1);
    }
  }
  // A code span.
  const auto close = text.rfind('`');
  if (close != std::string_view::npos && close > 0) {
    const auto open = text.rfind('`', close - 1);
    if (open != std::string_view::npos) {
      std::string f = clean(text.substr(open + 1, close - open - 1));
      if (!f.empty()) return f;
    }
  }
  // The last non-empty line.
  std::string_view rest = text;
  std::string last;
  while (!rest.empty()) {
    const auto nl = rest.find('\n');
    std::string c = clean(rest.substr(0, nl));
    if (!c.empty()) last = std::move(c);
    if (nl == std::string_view::npos) break;
    rest = rest.substr(nl + 1);
  }
  if (last.empty()) return std::nullopt;
  return last;
}

}  // namespace cottl::pipeline
