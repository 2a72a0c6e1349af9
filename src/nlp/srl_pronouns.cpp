#include <algorithm>

#include "srl_internal.hpp"

namespace cottl::nlp::detail {

// Pronouns for the place named last: "through it", "past it" (a waypoint), "stay there",
// "remain here", "stay put", "never leave it" (where one already is).
void resolve_pronouns(grounding& g) {
  auto& ms = g.mentions;
  // a negator among the three words before the verb at i - 1 ("do not go there")
  auto negated_before = [&g](std::size_t i) {
    for (std::size_t k = i - 1; k-- > 0 && k + 4 > i;) {
      if (detail::is_negator(g.tokens[k].norm) || g.tokens[k].norm == "t") return true;
    }
    return false;
  };
  // A place named after token i that is not avoided ("wait there, without ever passing X"
  // names none).
  auto goal_after = [&g, &ms](std::size_t i) {
    return std::any_of(ms.begin(), ms.end(), [&](const mention& m) {
      if (m.first <= i) return false;
      for (std::size_t k = m.first; k-- > i + 1 && k + 6 > m.first;) {
        const std::string_view w = g.tokens[k].norm;
        if (detail::is_negator(w) || w == "t" || w == "away" || w == "clear" || w == "off" ||
            (w == "out" && g.tokens[k + 1].norm == "of") ||
            detail::lookup_verb(g.tokens[k]).kind == detail::verb_kind::avoid) {
          return false;
        }
      }
      return true;
    });
  };
  auto refers = [&g, &ms, &negated_before, &goal_after](std::size_t i) {
    const std::string_view w = g.tokens[i].norm;
    const std::string_view prev = g.tokens[i - 1].norm;
    if (w == "it" && detail::is_path_preposition(prev)) return true;
    // "X is due for an inspection, make your way there", "... go there": with one place named
    // before, "there" is that place (not "to get there", the goal of a purpose clause).
    if (w == "there" && i >= 2 && g.tokens[i - 2].norm != "to" &&
        !(prev == "way" && i >= 3 && g.tokens[i - 3].norm == "on") &&  // "on your way there"
        (prev == "way" || detail::lookup_verb(g.tokens[i - 1]).kind == detail::verb_kind::motion)) {
      std::string only;
      bool one = true;
      for (const mention& m : ms) {
        if (m.last > i) break;
        if (only.empty()) only = m.proposition;
        one = one && m.proposition == only;
      }
      if (one && !only.empty()) return true;
    }
    // "don't move from there", "never go away from there"
    if (w == "there" && prev == "from") return true;
    // "don't go in X until then": the time a place named before was reached
    if (w == "then" && (prev == "until" || prev == "till" || prev == "before")) return true;
    // "keep off it", "stay away from it", "avoid it": the place just named.
    if ((w == "it" || w == "them") &&
        (prev == "off" || (prev == "from" && i >= 2 && g.tokens[i - 2].norm == "away") ||
         (prev == "of" && i >= 2 &&
          (g.tokens[i - 2].norm == "out" || g.tokens[i - 2].norm == "clear")) ||
         detail::lookup_verb(g.tokens[i - 1]).kind == detail::verb_kind::avoid)) {
      return true;
    }
    // "going back to it", "return to it": the place just named.
    if (w == "it" && prev == "to" && i >= 2 &&
        (g.tokens[i - 2].norm == "back" ||
         detail::lookup_verb(g.tokens[i - 2]).kind == detail::verb_kind::motion)) {
      return true;
    }
    // "never go near it", "do not go there": the place just named.
    if ((w == "it" || w == "there") && (prev == "near" || prev == "into")) return true;
    // "don't enter it", "never visit it", "do not go in there": the place just named.
    if (w == "it" && detail::lookup_verb(g.tokens[i - 1]).kind == detail::verb_kind::motion &&
        negated_before(i)) {
      return true;
    }
    if (w == "there" && prev == "in" && i >= 2 &&
        detail::lookup_verb(g.tokens[i - 2]).kind == detail::verb_kind::motion &&
        negated_before(i - 1)) {
      return true;
    }
    // "do not go there", "never go there" (but "to get there", "before you get there" mean
    // the goal, which need not be the place named last).
    if (w == "there" && detail::lookup_verb(g.tokens[i - 1]).kind == detail::verb_kind::motion &&
        i >= 2) {
      if (negated_before(i)) return true;
    }
    const detail::verb_entry v = detail::lookup_verb(g.tokens[i - 1]);
    // ("wait there" is a pause before what comes next, not staying for good, unless it says
    // so: "wait there for good", "wait there forever".)
    const bool for_good =
        i + 1 < g.tokens.size() &&
        (g.tokens[i + 1].norm == "forever" ||
         (g.tokens[i + 1].norm == "for" && i + 2 < g.tokens.size() &&
          (g.tokens[i + 2].norm == "good" || g.tokens[i + 2].norm == "ever")) ||
         g.tokens[i + 1].norm == "permanently" || g.tokens[i + 1].norm == "indefinitely" ||
         (g.tokens[i + 1].norm == "until" && i + 2 < g.tokens.size() &&
          g.tokens[i + 2].norm == "further"));
    // (…and "wait there" with no place to go named after it: the plan ends there.)
    if (v.kind == detail::verb_kind::maintain &&
        (std::string_view(v.lemma) != "wait" || for_good || !goal_after(i))) {
      return w == "there" || w == "here" || w == "put";
    }
    // "stay docked there", "remain parked here"
    if ((w == "there" || w == "here") && i >= 2 && prev.size() > 3 && prev.ends_with("ed") &&
        detail::lookup_verb(g.tokens[i - 2]).kind == detail::verb_kind::maintain) {
      return true;
    }
    // (but "a bunch of returns sitting there" describes what is there)
    const bool describing = prev.ends_with("ing") && i >= 2 &&
                            detail::lookup_verb(g.tokens[i - 2]).kind == detail::verb_kind::none &&
                            g.tokens[i - 2].norm != "keep" && g.tokens[i - 2].norm != "be" &&
                            g.tokens[i - 2].norm != "remain";
    if (is_staying_word(prev) && (w == "there" || w == "here") && !describing) return true;
    // "… then home to the hut and stop there": at the end of the plan, staying
    if (prev == "stop" && (w == "there" || w == "here") && !goal_after(i)) return true;
    // "park yourself there", "settle itself here"
    if ((w == "there" || w == "here") && i >= 2 && (prev == "yourself" || prev == "itself") &&
        is_staying_word(g.tokens[i - 2].norm)) {
      return true;
    }
    // "Whenever you visit it", "each time it is visited": the place named before, in a
    // condition
    if (w == "it") {
      bool condition = false;
      for (std::size_t k = i; k-- > 0 && k + 5 > i && !condition;) {
        const std::string_view c = g.tokens[k].norm;
        condition = c == "whenever" || c == "when" || c == "once" || c == "if" ||
                    (c == "time" && k > 0 &&
                     (g.tokens[k - 1].norm == "each" || g.tokens[k - 1].norm == "every"));
      }
      const std::string_view next =
          i + 1 < g.tokens.size() ? std::string_view(g.tokens[i + 1].norm) : "";
      const bool passive = (next == "is" || next == "has" || next == "gets") &&
                           i + 2 < g.tokens.size() &&
                           detail::lookup_verb(g.tokens[i + 2]).kind == detail::verb_kind::motion;
      if (condition &&
          (passive || (detail::lookup_verb(g.tokens[i - 1]).kind == detail::verb_kind::motion &&
                       !negated_before(i)))) {
        return true;
      }
    }
    // "hold position there", "hold your position here"
    if ((w == "there" || w == "here") && i >= 2 && (prev == "position" || prev == "station")) {
      const std::string_view before = g.tokens[i - 2].norm;
      const bool own = before == "your" || before == "its" || before == "the";
      if (before == "hold" || (own && i >= 3 && g.tokens[i - 3].norm == "hold")) return true;
    }
    // "hover over it", "stay in it", "wait at it"
    if ((w == "it" || w == "there") && i >= 2 && is_staying_word(g.tokens[i - 2].norm) &&
        (prev == "over" || prev == "at" || prev == "in" || prev == "on" || prev == "above" ||
         prev == "inside" || prev == "by" || prev == "around" || prev == "about")) {
      return true;
    }
    // "stay out there", "remain up there", "wait down here"
    if ((w == "there" || w == "here") && i >= 2 &&
        (prev == "out" || prev == "up" || prev == "down" || prev == "back") &&
        (is_staying_word(g.tokens[i - 2].norm) ||
         detail::lookup_verb(g.tokens[i - 2]).kind == detail::verb_kind::maintain)) {
      return true;
    }
    if (v.kind == detail::verb_kind::depart && (w == "it" || w == "there" || w == "here")) {
      if (negated_before(i)) return true;
    }
    return false;
  };
  for (std::size_t i = 1; i < g.tokens.size(); ++i) {
    if (!refers(i)) continue;
    bool inside = false;
    for (const mention& m : ms) inside = inside || (m.first <= i && i < m.last);
    if (inside) continue;
    // ("until then" looks back past its own clause: "visit A first. don't enter X until then")
    std::size_t bound = i;
    if (g.tokens[i].norm == "then") {
      while (bound > 0 && !sentence_mark(g.tokens[bound - 1].norm) &&
             g.tokens[bound - 1].norm != "," && g.tokens[bound - 1].norm != "but") {
        --bound;
      }
    }
    const mention* last = nullptr;
    std::size_t at = 0;
    for (std::size_t k = 0; k < ms.size(); ++k) {
      if (ms[k].last <= bound) last = &ms[k];
      if (ms[k].last <= i) at = k + 1;
    }
    if (last == nullptr) continue;
    // "go to A via B and stay there": the place gone to, not the one passed on the way.
    const auto word_before = [&g](const mention& x, std::size_t back) {
      std::size_t k = x.first;
      while (k > 0 && (g.tokens[k - 1].norm == "the" || g.tokens[k - 1].norm == "a")) --k;
      return k >= back ? std::string_view(g.tokens[k - back].norm) : std::string_view();
    };
    // (or kept clear of on the way: "go to B without passing over X, then stay there", "but
    // don't pass X on the way and then stay there")
    const auto kept_clear = [&](const mention& x) {
      for (std::size_t k = x.first; k-- > 0 && k + 5 > x.first;) {
        const std::string_view w = g.tokens[k].norm;
        if (sentence_mark(w) || w == ",") return false;
        if (w == "without") return true;
        if (k > 0 && detail::lookup_verb(g.tokens[k]).kind == detail::verb_kind::traverse &&
            (detail::is_negator(g.tokens[k - 1].norm) || g.tokens[k - 1].norm == "t")) {
          return true;
        }
      }
      return false;
    };
    const auto passed = [&](const mention& x) {
      return detail::is_path_preposition(word_before(x, 1)) ||
             (word_before(x, 1) == "of" && word_before(x, 2) == "way") || kept_clear(x);
    };
    const std::string_view pronoun = g.tokens[i].norm;
    if ((pronoun == "there" || pronoun == "put" || pronoun == "here") && passed(*last)) {
      for (std::size_t k = at - 1; k-- > 0;) {
        const mention& x = ms[k];
        bool same_sentence = true;
        for (std::size_t t = x.last; t < last->first; ++t) {
          same_sentence = same_sentence && !sentence_mark(g.tokens[t].norm);
        }
        if (!same_sentence) break;
        const std::string_view b = word_before(x, 1);
        if (b == "to" || b == "into" || b == "reach" || b == "at" ||
            (b == "for" && word_before(x, 2) == "make")) {  // ("make for the gate via B")
          last = &x;  // (the new mention still goes in at token i)
          break;
        }
      }
    }
    mention m = *last;
    m.first = i;
    m.last = i + 1;
    m.text = g.tokens[i].text + " (" + last->text + ")";
    m.phrase = "it";
    ms.insert(ms.begin() + static_cast<std::ptrdiff_t>(at), std::move(m));
  }
}

}  // namespace cottl::nlp::detail
