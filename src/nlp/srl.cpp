#include "cottl/nlp/srl.hpp"

#include <algorithm>
#include <array>
#include <unordered_map>

#include "cottl/base/text.hpp"
#include "english.hpp"
#include "lexicon_internal.hpp"
#include "srl_lexicon.hpp"

namespace cottl::nlp {

const char* to_string(role r) noexcept {
  switch (r) {
    case role::destination: return "destination";
    case role::path: return "path";
    case role::source: return "source";
    case role::avoid: return "avoid";
    case role::stay: return "stay";
    case role::theme: return "theme";
  }
  return "?";
}

const char* to_string(link l) noexcept {
  switch (l) {
    case link::none: return "none";
    case link::then: return "then";
    case link::conj: return "and";
    case link::disj: return "or";
    case link::before: return "before";
    case link::after: return "after";
    case link::until: return "until";
    case link::once: return "once";
    case link::while_: return "while";
    case link::condition: return "if";
    case link::whenever: return "whenever";
    case link::but: return "but";
  }
  return "?";
}

namespace {

using detail::verb_kind;

bool is_stop_word(std::string_view w) {
  return w == "stop" || w == "stopping" || w == "cease" || w == "ceasing" || w == "quit" ||
         w == "quitting" || w == "end" || w == "ending" || w == "pause" || w == "pausing";
}

// Verbs of staying put, base or -ing form ("keep hovering at X", "park there").
bool is_staying_word(std::string_view w) {
  // ("wait there" is a pause before what comes next, so "wait" is not among them)
  for (std::string_view stem : {"hover", "park", "settle", "sit", "rest", "stay", "remain",
                                "linger", "idle", "perch", "stand", "hang"}) {
    if (w == stem) return true;
    if (w.size() > stem.size() && w.starts_with(stem)) {
      const std::string_view tail = w.substr(stem.size());
      if (tail == "ing" || tail == "ting" || tail == "s" || tail == "ed") return true;
    }
  }
  return false;
}

// What follows a subject: "X is / was / got / seems …" and "X must / should / has …".
bool is_copula(std::string_view w) {
  return w == "is" || w == "are" || w == "was" || w == "were" || w == "got" || w == "seem" ||
         w == "seems" || w == "look" || w == "looks";
}
bool is_modal(std::string_view w) {
  return w == "must" || w == "should" || w == "may" || w == "can" || w == "cannot" ||
         w == "will" || w == "shall" || w == "has" || w == "have" || w == "needs";
}

// Words after a place that say it must not be entered: "X is off limits", "X is closed".
bool is_forbidding_word(std::string_view w) {
  return w == "forbidden" || w == "prohibited" || w == "closed" || w == "blocked" ||
         w == "banned" || w == "dangerous" || w == "hazardous" || w == "unsafe" ||
         w == "inaccessible" || w == "restricted" || w == "barred" || w == "unavailable" ||
         w == "flooded" || w == "contaminated";
}

// Reads one tokenised instruction; all helpers are bounds-checked so that any input is safe.
class reader {
 public:
  reader(const grounding& g) : g_(g), mention_at_(g.tokens.size(), -1) {
    for (std::size_t k = 0; k < g.mentions.size(); ++k) {
      for (std::size_t t = g.mentions[k].first; t < g.mentions[k].last && t < size(); ++t) {
        mention_at_[t] = static_cast<int>(k);
      }
    }
  }

  [[nodiscard]] std::size_t size() const { return g_.tokens.size(); }
  [[nodiscard]] std::string_view word(std::size_t i) const {
    return i < size() ? std::string_view(g_.tokens[i].norm) : std::string_view();
  }
  [[nodiscard]] int mention(std::size_t i) const { return i < size() ? mention_at_[i] : -1; }
  [[nodiscard]] detail::verb_entry verb(std::size_t i) const {
    if (i >= size() || mention_at_[i] >= 0) return {};
    // "left to right", "to the left": a direction, not the verb "leave".
    if (g_.tokens[i].norm == "left") {
      const std::string_view p = i > 0 ? std::string_view(g_.tokens[i - 1].norm) : "";
      if (p != "you" && p != "have" && p != "has" && p != "had" && p != "i" && p != "we") {
        return {};
      }
    }
    // "stop by X", "swing past X", "pop into X": a visit (but "never stop visiting" is not).
    const std::string_view w = g_.tokens[i].norm;
    if (w == "stop" || w == "swing" || w == "pop" || w == "stopping" || w == "swinging") {
      const std::string_view nx = i + 1 < size() ? std::string_view(g_.tokens[i + 1].norm) : "";
      if (nx == "by" || nx == "at" || nx == "in" || nx == "into" || nx == "over" ||
          nx == "past" || nx == "off") {
        static const detail::verb_entry visit{verb_kind::motion, "stop", "reach-51.8"};
        return visit;
      }
    }
    return detail::lookup_verb(g_.tokens[i]);
  }
  // A negator, including the split contraction "don t" / "isn t".
  [[nodiscard]] bool negator(std::size_t i) const {
    const std::string_view w = word(i);
    // "in no particular order", "no matter which": no negation of a place.
    if (w == "no" && (word(i + 1) == "particular" || word(i + 1) == "specific" ||
                      word(i + 1) == "special" || word(i + 1) == "matter" ||
                      word(i + 1) == "need" || word(i + 1) == "rush" || word(i + 1) == "problem")) {
      return false;
    }
    // "never stop visiting X", "without ceasing": the negation cancels the stopping.
    if (is_stop_word(word(i + 1)) || (w == "t" && is_stop_word(word(i + 1)))) return false;
    if (detail::is_negator(w)) return true;
    if (w == "t" && i > 0) {
      static const std::array<std::string_view, 12> stems = {
          "don", "doesn", "didn", "isn", "aren", "won", "can", "wasn", "weren", "shouldn",
          "mustn", "haven"};
      return std::find(stems.begin(), stems.end(), word(i - 1)) != stems.end();
    }
    // "all but the green ones", "anything but blue"
    if (w == "but" && i > 0) {
      const std::string_view p = word(i - 1);
      return p == "all" || p == "everything" || p == "anything" || p == "any" || p == "every" ||
             p == "blocks" || p == "cubes" || p == "objects";
    }
    if (w == "other" && word(i + 1) == "than") return true;
    return false;
  }
  [[nodiscard]] bool is(std::size_t i, std::string_view w) const { return word(i) == w; }
  // "through", "via", …, and "though" right after a verb of motion ("going though the green
  // room"): a conjunction never follows its verb directly, so that is a misspelt "through".
  [[nodiscard]] bool path_preposition(std::size_t i) const {
    const std::string_view w = word(i);
    if (detail::is_path_preposition(w)) return true;
    if (w != "though" || i == 0) return false;
    const verb_kind k = verb(i - 1).kind;
    return k == verb_kind::motion || k == verb_kind::traverse;
  }

 private:
  const grounding& g_;
  std::vector<int> mention_at_;
};

// A slip in a long connective that leaves no English word ("befor", "unitl", "whenver").
// (The word list is consulted only for a near miss, not for every word.)
std::string_view connective_spelling(std::string_view w) {
  if (w.size() < 5) return w;
  for (std::string_view c : {"before", "until", "whenever"}) {
    if (w != c && detail::edit_distance(w, c, 1) <= 1 && !detail::is_english_word(w)) return c;
  }
  return w;
}

bool is_connective(std::string_view w, link& l) {
  w = connective_spelling(w);
  if (w == "whenever" || w == "whensoever") {
    l = link::whenever;
    return true;
  }
  if (w == "then" || w == "next" || w == "afterwards" || w == "afterward" || w == "finally" ||
      w == "later" || w == "subsequently" || w == "thereafter") {
    l = link::then;
  } else if (w == "before") {
    l = link::before;
  } else if (w == "after") {
    l = link::after;
  } else if (w == "until" || w == "till" || w == "untill" || w == "til") {
    l = link::until;
  } else if (w == "once" || w == "when") {
    l = link::once;
  } else if (w == "while" || w == "whilst" || w == "meanwhile") {
    l = link::while_;
  } else if (w == "if" || w == "unless") {
    l = link::condition;
  } else if (w == "whenever") {
    l = link::whenever;
  } else if (w == "but" || w == "however" || w == "though" || w == "although") {
    l = link::but;
  } else {
    return false;
  }
  return true;
}

// Words skipped when looking for the verb that starts a coordinated clause ("and always avoid").
bool is_clause_prefix(std::string_view w) {
  static const std::array<std::string_view, 27> words = {
      "always", "never", "then", "also", "do", "not", "don", "t", "please", "first", "finally",
      "you", "must", "should", "will", "can", "may", "could", "now", "just", "next", "still",
      "ever", "it", "we", "robot", "drone"};
  return std::find(words.begin(), words.end(), w) != words.end();
}

struct cues {
  bool neg = false, avoid = false, maintain = false, depart = false, within = false;
  bool path = false, source = false, only_path = false, always = false, destination_prep = false;
  bool only = false, route = false, away = false, emphatic_always = false, sometime = false;
  /// "from <words> to X": the source phrase ended before X, which the "to" introduces.
  bool source_closed = false;
  verb_kind last_verb = verb_kind::none;
  bool prep_after_verb = false;
};

// "drop off at X", "drop this off at X", "hand it off": a delivery, not a departure.
bool dropping_off(const reader& r, std::size_t i) {
  for (std::size_t k = i; k-- > 0 && k + 3 > i;) {
    const std::string_view w = r.word(k);
    if (w == "drop" || w == "dropping" || w == "dropped" || w == "hand" || w == "handing") {
      return true;
    }
  }
  return false;
}

cues read_cues(const reader& r, std::size_t from, std::size_t to) {
  cues c;
  for (std::size_t i = from; i < to; ++i) {
    const std::string_view w = r.word(i);
    if (r.negator(i)) c.neg = true;
    if (w == "eventually" || w == "sometime" || w == "someday" ||
        ((w == "some" || w == "one") && (r.word(i + 1) == "point" || r.word(i + 1) == "stage" || r.word(i + 1) == "time"))) {
      c.sometime = true;
    }
    if (detail::is_always_adverb(w)) {
      // "always avoid going through X": the "always" of a plain imperative is emphasis; for an
      // avoided route it does not widen the route to the whole run.
      if (w == "always" && r.verb(i + 1).kind == verb_kind::avoid) {
        c.emphatic_always = true;
      } else {
        c.always = true;
      }
    }
    if (w == "never" && !is_stop_word(r.word(i + 1))) c.neg = true;
    const detail::verb_entry v = r.verb(i);
    const std::string_view next = r.word(i + 1);
    const bool away = next == "away" || next == "clear" || next == "out" || next == "off";
    if (v.kind == verb_kind::avoid || ((v.kind == verb_kind::maintain || w == "steer") && away)) {
      c.avoid = true;
    } else if (v.kind == verb_kind::maintain && std::string_view(v.lemma) == "keep" &&
               (next == "an" || next == "a" || next == "watch" || next == "tabs" ||
                next == "track")) {
      // "keep an eye on X", "keep watch over X": watching, not staying
    } else if (v.kind == verb_kind::maintain &&
               !(std::string_view(v.lemma) == "keep" && !is_staying_word(next) && next != "being" &&
                 (r.verb(i + 1).kind != verb_kind::none ||
                  (next.size() > 4 && next.ends_with("ing")))) &&
               !(i > 0 && (r.is(i - 1, "is") || r.is(i - 1, "are") || r.is(i - 1, "was")))) {
      // ("keep visiting X" is a repetition, not a place to stay; "the professor is waiting
      // at X" describes someone else)
      c.maintain = true;
    } else if (w == "be" && c.always) {
      c.maintain = true;  // "always be in X"
    } else if (is_staying_word(w) &&
               (next == "there" || next == "here" || next == "at" || next == "in" ||
                next == "on" || next == "over" || next == "above" || next == "by" ||
                next == "inside" || next == "around" || next == "about")) {
      c.maintain = true;  // "hover there", "park here", "keep hovering at X"
    } else if (v.kind == verb_kind::depart || w == "outside" ||
               (w == "off" && !r.is(i - 1, "hold") && !dropping_off(r, i) &&
                r.verb(i - 1).kind != verb_kind::maintain) ||
               (w == "out" && next == "of" && !c.avoid)) {
      c.depart = true;
    }
    if (w == "away" && next == "from") c.avoid = true;
    if (w == "hold" && next == "off") c.avoid = true;  // "hold off on X"
    // "on the way, stop at X", "on your way visit X": a waypoint ("on the way to X" names
    // the goal instead).
    if (w == "way" && (r.is(i - 1, "the") || r.is(i - 1, "your")) && r.is(i - 2, "on") &&
        next != "to" && next != "there" && next != "back") {
      c.path = true;
    }
    // "under no circumstances", "at no point", "at no time": never.
    if ((w == "circumstances" || w == "circumstance") && i > from && r.is(i - 1, "no")) {
      c.neg = true;
      c.always = true;
    }
    if (w == "no" && (next == "point" || next == "time") && i > from && r.is(i - 1, "at")) {
      c.neg = true;
      c.always = true;
    }
    // "the opposite of X", "the reverse of X": anything but X.
    if ((w == "opposite" || w == "reverse") && next == "of") c.avoid = true;
    if (detail::is_within_preposition(w)) c.within = true;
    if (w == "only") c.only = true;
    if (c.only && (w == "in" || w == "on" || w == "inside")) c.within = true;
    if (r.path_preposition(i) || v.kind == verb_kind::traverse ||
        (w == "by" && next == "way")) {
      c.path = true;
      if (i > from && r.is(i - 1, "only")) c.only_path = true;
    }
    if (w == "from") {
      c.source = true;
      c.source_closed = false;
    }
    // "by (first) visiting X": the means of a motion is a waypoint.
    if (w == "by") {
      std::size_t j = i + 1;
      if (r.is(j, "first")) ++j;
      const verb_kind k = r.verb(j).kind;
      if (k == verb_kind::motion || k == verb_kind::traverse) c.path = true;
    }
    // "without touching X" forbids contact, not a route: an avoid like "avoiding X".
    if ((r.path_preposition(i) && w != "touching") ||
        (v.kind == verb_kind::traverse && std::string_view(v.lemma) != "touch")) {
      c.route = true;
    }
    if (w == "way" && i > from && (r.is(i - 1, "your") || r.is(i - 1, "the"))) c.route = true;
    if (w == "away" && c.last_verb != verb_kind::maintain) c.away = true;
    if (v.kind != verb_kind::none) {
      c.last_verb = v.kind;
      c.prep_after_verb = false;
    } else if (w == "to" || w == "into" || w == "in" || w == "onto" || w == "inside" ||
               w == "towards" || w == "toward" || w == "at") {
      c.prep_after_verb = true;
      c.destination_prep = true;
      if (c.source) c.source_closed = true;
    }
  }
  return c;
}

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
  auto refers = [&g, &ms, &negated_before](std::size_t i) {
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
    // "keep off it", "stay away from it", "avoid it": the place just named.
    if ((w == "it" || w == "them") &&
        (prev == "off" || (prev == "from" && i >= 2 && g.tokens[i - 2].norm == "away") ||
         (prev == "of" && i >= 2 && g.tokens[i - 2].norm == "out") ||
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
    // "do not go there", "never go there" (but "to get there", "before you get there" mean
    // the goal, which need not be the place named last).
    if (w == "there" && detail::lookup_verb(g.tokens[i - 1]).kind == detail::verb_kind::motion &&
        i >= 2) {
      if (negated_before(i)) return true;
    }
    const detail::verb_entry v = detail::lookup_verb(g.tokens[i - 1]);
    // ("wait there" is a pause before what comes next, not staying for good, unless it says
    // so: "wait there for good", "wait there forever".)
    const bool for_good = i + 1 < g.tokens.size() &&
                          (g.tokens[i + 1].norm == "forever" || g.tokens[i + 1].norm == "for" ||
                           g.tokens[i + 1].norm == "permanently" ||
                           g.tokens[i + 1].norm == "indefinitely");
    if (v.kind == detail::verb_kind::maintain && (std::string_view(v.lemma) != "wait" || for_good)) {
      return w == "there" || w == "here" || w == "put";
    }
    if (is_staying_word(prev) && (w == "there" || w == "here")) return true;
    // "park yourself there", "settle itself here"
    if ((w == "there" || w == "here") && i >= 2 && (prev == "yourself" || prev == "itself") &&
        is_staying_word(g.tokens[i - 2].norm)) {
      return true;
    }
    // "hover over it", "stay in it", "wait at it"
    if ((w == "it" || w == "there") && i >= 2 && is_staying_word(g.tokens[i - 2].norm) &&
        (prev == "over" || prev == "at" || prev == "in" || prev == "on" || prev == "above" ||
         prev == "inside" || prev == "by" || prev == "around" || prev == "about")) {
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
    const mention* last = nullptr;
    std::size_t at = 0;
    for (std::size_t k = 0; k < ms.size(); ++k) {
      if (ms[k].last <= i) {
        last = &ms[k];
        at = k + 1;
      }
    }
    if (last == nullptr) continue;
    mention m = *last;
    m.first = i;
    m.last = i + 1;
    m.text = g.tokens[i].text + " (" + last->text + ")";
    m.phrase = "it";
    ms.insert(ms.begin() + static_cast<std::ptrdiff_t>(at), std::move(m));
  }
}

}  // namespace

role_labeller::role_labeller(const domain& d) : grounder_(d) {}

labelling role_labeller::label(std::string_view instruction) const {
  labelling out;
  out.ground = grounder_.ground(instruction);
  resolve_pronouns(out.ground);
  const reader r(out.ground);
  const std::size_t n = r.size();
  const auto& mentions = out.ground.mentions;

  // 0. Asides: "A, or if you prefer, B", "A or, if it is easier, B": a choice, not a condition.
  std::vector<bool> aside(n, false);
  for (std::size_t i = 1; i < n; ++i) {
    if (!r.is(i, "if") || !(r.is(i - 1, "or") || (r.is(i - 1, ",") && i >= 2 && r.is(i - 2, "or")))) {
      continue;
    }
    bool preference = false;
    std::size_t j = i + 1;
    for (; j < n && j < i + 7 && r.mention(j) < 0 && !r.is(j, ","); ++j) {
      const std::string_view a = r.word(j);
      if (a == "prefer" || a == "rather" || a == "easier" || a == "like" || a == "want" ||
          a == "wish" || a == "faster" || a == "closer" || a == "quicker" || a == "shorter" ||
          a == "possible" || a == "necessary" || a == "needed" || a == "convenient") {
        preference = true;
      }
    }
    if (preference && r.is(j, ",")) {
      for (std::size_t k = i; k <= j; ++k) aside[k] = true;
    }
  }
  // "A or, failing that, B", "A or, otherwise, B", "A or alternatively B"
  for (std::size_t i = 1; i < n; ++i) {
    const bool after_or = r.is(i - 1, "or") || (r.is(i - 1, ",") && i >= 2 && r.is(i - 2, "or"));
    if (!after_or) continue;
    if (r.is(i, "failing") && r.is(i + 1, "that")) {
      std::size_t j = i + 2;
      if (r.is(j, ",")) aside[j] = true;
      aside[i] = aside[i + 1] = true;
    } else if (r.is(i, "otherwise") || r.is(i, "alternatively") || r.is(i, "else")) {
      aside[i] = true;
      if (r.is(i + 1, ",")) aside[i + 1] = true;
    }
  }

  // 1. Clauses: sentence punctuation, connectives, "and"/"or" before a verb, and a bare verb
  // right after a mention ("go to the red room go into the blue room").
  {
    clause current{.first = 0, .last = 0, .link = link::none, .cue = {}};
    // "through A and then B to C": after a list of waypoints, "then" goes on with the list.
    auto continues_path_list = [&](std::size_t i) {
      if (i <= current.first + 1) return false;
      std::size_t j = i + 1;
      while (r.is(j, "the") || r.is(j, "a")) ++j;
      if (r.mention(j) < 0 || r.mention(i - 2) < 0 || !(r.is(i - 1, "and") || r.is(i - 1, ","))) {
        return false;
      }
      for (std::size_t k = i; k-- > current.first;) {
        if (r.path_preposition(k) || (r.is(k, "way") && r.is(k - 1, "by"))) return true;
        if (r.verb(k).kind != verb_kind::none || r.is(k, "to") || r.is(k, "into")) return false;
      }
      return false;
    };
    auto close = [&](std::size_t at, link next_link, std::string cue) {
      current.last = at;
      // The clause's own connective ("after that", "then") is no content: "After that, stay".
      std::vector<std::string_view> cue_words;
      for (std::string_view cw : split(current.cue, ' ')) cue_words.push_back(cw);
      bool has_content = false;
      for (std::size_t i = current.first; i < at; ++i) {
        const bool is_cue = i < current.first + cue_words.size() &&
                            std::find(cue_words.begin(), cue_words.end(), r.word(i)) != cue_words.end();
        if (!detail::is_punctuation(r.word(i)) && !is_cue) has_content = true;
      }
      if (has_content) {
        out.clauses.push_back(current);
        current = clause{.first = at, .link = next_link, .cue = std::move(cue)};
        return;
      }
      // Nothing but punctuation since the last break: keep the pending connective.
      const link kept = current.link;
      std::string kept_cue = current.cue;
      current = clause{.first = at, .link = next_link, .cue = std::move(cue)};
      if (kept != link::none && (next_link == link::then || next_link == link::none)) {
        current.link = kept;
        current.cue = kept_cue + (current.cue.empty() ? "" : " " + current.cue);
      }
    };
    for (std::size_t i = 0; i < n; ++i) {
      if (r.mention(i) >= 0 || aside[i]) continue;
      const std::string_view w = r.word(i);
      if (w == "." || w == ";" || w == "!" || w == "?") {
        close(i, link::then, "");
        current.first = i + 1;
        current.sentence = true;
        continue;
      }
      if (w == ",") {
        // "under no circumstances, go …", "whatever you do, never …": the adverbial belongs to
        // the command after the comma.
        bool adverbial = false;
        for (std::size_t k = current.first; k < i; ++k) {
          if ((r.is(k, "circumstances") && (r.is(k - 1, "no") || r.is(k - 1, "any"))) ||
              (r.is(k, "whatever") && r.is(k + 1, "you") && r.is(k + 2, "do"))) {
            adverbial = true;
          }
          if (r.mention(k) >= 0 || r.verb(k).kind != verb_kind::none) {
            adverbial = false;
            break;
          }
        }
        if (adverbial) continue;
        // "the robot is not, under any circumstances, to enter X": the negation goes on.
        if (i > current.first && r.negator(i - 1) && r.mention(i - 1) < 0) continue;
        // A list comma ("X, Y and Z", "X, the Y or the Z") keeps the clause; a comma before
        // the subject of a new clause ("…, radiology must not be entered") does not.
        std::size_t after = i + 1;
        while (r.is(after, "the") || r.is(after, "a") || r.is(after, "an")) ++after;
        bool subject = false;
        if (r.mention(after) >= 0) {
          const std::size_t end = mentions[static_cast<std::size_t>(r.mention(after))].last;
          subject = is_copula(r.word(end)) || is_modal(r.word(end));
        }
        if ((r.mention(after) >= 0 && !subject) || aside[std::min(i + 1, n - 1)] ||
            ((r.is(i + 1, "and") || r.is(i + 1, "or")) &&
             (r.mention(i + 2) >= 0 || aside[std::min(i + 2, n - 1)] ||
              ((r.is(i + 2, "the") || r.is(i + 2, "a")) && r.mention(i + 3) >= 0 &&
               r.mention(i - 1) >= 0)))) {
          continue;
        }
        close(i, link::then, "");
        current.first = i + 1;
        continue;
      }
      // "Always, after being at X, go to Y": after each X.
      if (w == "after") {
        auto only_always = [&](std::size_t from, std::size_t to) {
          if (from >= to || !r.is(from, "always")) return false;
          for (std::size_t k = from; k < to; ++k) {
            if (!(r.is(k, "always") || r.is(k, ",") || r.is(k, "and"))) return false;
          }
          return true;
        };
        const bool said_before = current.first == i && !out.clauses.empty() &&
                                 only_always(out.clauses.back().first, out.clauses.back().last);
        if (only_always(current.first, i) || said_before) {
          current.first = i;
          current.link = link::whenever;
          current.cue = "always after";
          continue;
        }
      }
      // "Go to A, after go to B": "after" before a bare verb is "afterwards".
      if (w == "after" && r.verb(i + 1).kind != verb_kind::none &&
          detail::base_form(r.word(i + 1)) == r.word(i + 1) && r.mention(i + 1) < 0) {
        close(i, link::then, "after");
        continue;
      }
      // "after that", "after this", "after which", "after doing so": then.
      if (w == "after" && (r.is(i + 1, "that") || r.is(i + 1, "this") || r.is(i + 1, "which") ||
                           r.is(i + 1, "it") || (r.is(i + 1, "doing") && r.is(i + 2, "so")))) {
        close(i, link::then, "after " + std::string(r.word(i + 1)));
        ++i;
        continue;
      }
      if (w == "then" && continues_path_list(i)) continue;
      // "after every visit to X", "after each X": whenever X.
      if (w == "after" && (r.is(i + 1, "every") || r.is(i + 1, "each") || r.is(i + 1, "any"))) {
        close(i, link::whenever, "after " + std::string(r.word(i + 1)));
        ++i;
        continue;
      }
      // "every visit to X (must be followed by) ...", "each visit to X": whenever X.
      if ((w == "every" || w == "each" || w == "any") &&
          (r.is(i + 1, "visit") || r.is(i + 1, "trip") || r.is(i + 1, "stop") ||
           r.is(i + 1, "pass")) &&
          (r.is(i + 2, "to") || r.is(i + 2, "at") || r.is(i + 2, "through") ||
           r.is(i + 2, "by") || r.is(i + 2, "in"))) {
        close(i, link::whenever, std::string(w) + " " + std::string(r.word(i + 1)));
        ++i;
        continue;
      }
      // "... must be followed by a visit to Y": then Y; "a visit to X always has to be followed
      // by a visit to Y": each visit to X is (a response).
      if (w == "followed" && (r.is(i + 1, "by") || r.is(i + 2, "by"))) {
        bool always = false;
        for (std::size_t k = current.first; k < i; ++k) always = always || r.is(k, "always");
        if (always && current.link != link::whenever && current.link != link::condition) {
          current.link = link::whenever;
          current.cue = "always followed";
        }
      }
      if (w == "followed" && current.link == link::whenever) {
        close(i, link::then, "followed");
        continue;
      }
      // "every time", "each time", "any time": whenever.
      if ((w == "every" || w == "each") && r.is(i + 1, "single") && r.is(i + 2, "time")) {
        close(i, link::whenever, std::string(w) + " single time");
        i += 2;
        continue;
      }
      if ((w == "every" || w == "each" || w == "any") && r.is(i + 1, "time") && i + 2 < n &&
          !detail::is_punctuation(r.word(i + 2))) {
        close(i, link::whenever, std::string(w) + " time");
        ++i;
        continue;
      }
      link l = link::none;
      // "when ever" is "whenever"; "if you are ever in X", "if at any time": whenever too.
      if (w == "when" && r.is(i + 1, "ever")) {
        close(i, link::whenever, "when ever");
        ++i;
        continue;
      }
      if (w == "if") {
        for (std::size_t k = i + 1; k < n && k < i + 5 && r.mention(k) < 0; ++k) {
          if (r.is(k, "ever") || (r.is(k, "any") && r.is(k + 1, "time"))) {
            close(i, link::whenever, "if ever");
            l = link::whenever;
            break;
          }
        }
        if (l == link::whenever) continue;
        // "I wonder if you could …": a polite request, not a condition.
        if (i > 0 && (r.is(i - 1, "wonder") || r.is(i - 1, "wondering") || r.is(i - 1, "see"))) {
          continue;
        }
      }
      if (is_connective(w, l) && !r.path_preposition(i)) {
        // "do not enter X unless you have been to Y": not X until Y.
        if (w == "unless") {
          for (std::size_t k = current.first; k < i; ++k) {
            if (r.negator(k)) l = link::until;
          }
        }
        if (w == "but" && r.negator(i)) continue;
        if (w == "next" && r.is(i + 1, "to")) continue;
        if (w == "then" && i > 0 && (detail::is_permission_word(r.word(i - 1)) ||
                                     r.is(i - 1, "you"))) {
          continue;
        }
        if (w == "when" && i > 0 && r.is(i - 1, "then")) continue;
        if (w == "then" && i > 0 && r.is(i - 1, "from")) continue;  // "from then on"
        // "until after", "and then", "then after": one connective.
        if (i > current.first && current.cue.size() > 0 && i == current.first + 1) {
          link cur = current.link;
          if (cur == link::then || cur == link::conj || cur == link::but) current.link = l;
          current.cue += " " + std::string(w);
          continue;
        }
        close(i, l, std::string(w));
        continue;
      }
      if (w == "and" || w == "or" || w == "&") {
        std::size_t j = i + 1;
        while (j < n && is_clause_prefix(r.word(j)) && r.mention(j) < 0) ++j;
        const bool then_follows = r.is(i + 1, "then");
        const verb_kind vk = r.verb(j).kind;
        if (then_follows && continues_path_list(i + 1)) {
          ++i;
          continue;
        }
        if (then_follows) {
          close(i, link::then, std::string(w) + " then");
          ++i;
          continue;
        }
        if (vk != verb_kind::none && r.mention(j) < 0) {
          close(i, w == "or" ? link::disj : link::conj, std::string(w));
          continue;
        }
        continue;
      }
      // A bare imperative right after a mention or a moved object starts a new command.
      if (i > current.first) {
        const detail::verb_entry v = r.verb(i);
        const bool base = v.kind != verb_kind::none && detail::base_form(w) == w;
        const bool conditional_clause = current.link == link::whenever ||
                                        current.link == link::condition ||
                                        current.link == link::once ||
                                        (current.link == link::before && current.first == 0);
        // "once you are there head to Y", "when that is done go to Y"
        const bool after_np =
            r.mention(i - 1) >= 0 || detail::is_object_noun(r.word(i - 1)) ||
            (conditional_clause && (r.is(i - 1, "there") || r.is(i - 1, "done") ||
                                    r.is(i - 1, "finished") || r.is(i - 1, "complete")));
        if (base && after_np && v.kind != verb_kind::traverse) {
          close(i, link::then, "");
          continue;
        }
        // "whenever you are at X also check Y", "if you reach X please go to Y"
        if (conditional_clause && r.mention(i - 1) >= 0 &&
            (w == "also" || w == "please" || w == "just" || w == "immediately" || w == "then") &&
            r.verb(i + 1).kind != verb_kind::none &&
            detail::base_form(r.word(i + 1)) == r.word(i + 1)) {
          close(i, link::then, "");
          continue;
        }
        // "... the red room always avoid X", "... X never enter Y": an adverb of frequency
        // and a bare imperative after a mention also start a new command.
        if ((w == "always" || w == "never") && r.mention(i - 1) >= 0) {
          const detail::verb_entry v2 = r.verb(i + 1);
          if (v2.kind != verb_kind::none && detail::base_form(r.word(i + 1)) == r.word(i + 1)) {
            close(i, link::then, "");
            continue;
          }
        }
        // "if you reached X you may go to Y": the modal clause starts at "you".
        if (w == "you" && detail::is_permission_word(r.word(i + 1)) && r.mention(i - 1) >= 0) {
          close(i, link::then, "");
          continue;
        }
        // "whenever you are at X you must (later) go to Y": so does the main clause of a
        // condition.
        // "only once you have been to X are you allowed into Y": an inverted main clause.
        if ((conditional_clause || current.link == link::after) && r.mention(i - 1) >= 0 &&
            (r.is(i + 1, "you") || r.is(i + 1, "it") || r.is(i + 1, "we") ||
             (r.is(i + 1, "the") && (r.is(i + 2, "robot") || r.is(i + 2, "drone")))) &&
            (w == "are" || w == "can" || w == "may" || w == "will" || w == "do" || w == "should")) {
          close(i, link::then, "");
          continue;
        }
        if (conditional_clause && (w == "you" || w == "it" || w == "we") && r.mention(i - 1) >= 0 &&
            (r.is(i + 1, "must") || r.is(i + 1, "should") || r.is(i + 1, "need") ||
             r.is(i + 1, "have") || r.is(i + 1, "will") || r.is(i + 1, "then") ||
             r.verb(i + 1).kind != verb_kind::none)) {
          close(i, link::then, "");
          continue;
        }
      }
    }
    close(n, link::none, "");
  }
  if (out.clauses.empty()) out.clauses.push_back(clause{.first = 0, .last = n, .link = link::none, .cue = {}});

  auto clause_of = [&](std::size_t tok) {
    // clauses are in token order: the last one that starts at or before the token
    const auto it = std::upper_bound(out.clauses.begin(), out.clauses.end(), tok,
                                     [](std::size_t t, const clause& c) { return t < c.first; });
    if (it == out.clauses.begin()) return std::size_t{0};
    const std::size_t c = static_cast<std::size_t>(it - out.clauses.begin()) - 1;
    return tok < out.clauses[c].last ? c : out.clauses.size() - 1;
  };
  // Which clauses name something.
  std::vector<bool> names_in(out.clauses.size(), false);
  for (const mention& m : mentions) names_in[clause_of(m.first)] = true;
  // Polite words anywhere ("I wonder if you could …", "I'd be grateful if you would …").
  bool polite = false;
  for (std::size_t k = 0; k < n; ++k) {
    polite = polite || r.is(k, "wonder") || r.is(k, "possibly") || r.is(k, "kindly") ||
             r.is(k, "please") || r.is(k, "grateful") || r.is(k, "obliged") ||
             r.is(k, "appreciate") || r.is(k, "mind");
  }

  // Clause properties: permission and a trailing "first".
  for (std::size_t c = 0; c < out.clauses.size(); ++c) {
    clause& cl = out.clauses[c];
    bool neg = false;
    for (std::size_t i = cl.first; i < cl.last; ++i) {
      if (r.negator(i)) neg = true;
    }
    for (std::size_t i = cl.first; i < cl.last; ++i) {
      const std::string_view w = r.word(i);
      // ("can you take a look at X", "could you go to X": a request, not a permission)
      const bool request = (w == "can" || w == "could" || w == "would") &&
                           (r.is(i + 1, "you") || (r.is(i - 1, "you") && polite));
      // ("ok", "fine" grant something only as "it's ok to …", "is fine if …"; "go there ok"
      // is a filler)
      const bool filler = (w == "ok" || w == "okay" || w == "fine") &&
                          !(r.is(i + 1, "to") || r.is(i + 1, "if") || r.is(i - 1, "is") ||
                            r.is(i - 1, "s") || r.is(i - 1, "be"));
      if (detail::is_permission_word(w) && !request && !filler && !r.is(i + 1, "not") &&
          !r.is(i + 1, "t") &&
          !(i > 0 && (r.negator(i - 1) || r.is(i - 1, "t"))) &&
          r.mention(i) < 0) {
        cl.permission = true;
      }
      // "..., but first go to X", "... X first": this clause comes before the others. (In the
      // opening clause "first" only restates the order; "by first visiting X" is a waypoint.)
      if (w == "first" && r.mention(i) < 0 && !neg && c > 0 && !r.is(i - 1, "by") &&
          !r.is(i - 1, "at")) {
        cl.first_marked = true;
      }
      // "and before all that, go to X", "before anything else": this clause comes first.
      if (w == "before" && ((r.is(i + 1, "all") && (r.is(i + 2, "that") || r.is(i + 2, "this"))) ||
                            (r.is(i + 1, "anything") && r.is(i + 2, "else")) ||
                            r.is(i + 1, "everything") ||
                            ((r.is(i + 1, "that") || r.is(i + 1, "this")) &&
                             r.mention(i + 2) < 0))) {
        cl.first_marked = true;
      }
      // "in any order", "whichever order", "the order does not matter", "in no particular
      // order", "regardless of order", "you can pick the order": no order among the goals.
      if ((w == "order" || w == "sequence") &&
          (r.is(i - 1, "any") || r.is(i - 1, "whichever") || r.is(i - 1, "whatever") ||
           r.is(i - 1, "either") ||
           r.is(i - 1, "random") || r.is(i - 2, "no") || r.is(i - 2, "regardless") ||
           r.is(i - 1, "own") || r.is(i + 1, "does") || r.is(i + 1, "doesnt") ||
           r.is(i + 1, "doesn") || r.is(i + 1, "is") || r.is(i + 1, "matters") ||
           r.is(i + 1, "not") || r.is(i - 2, "pick") || r.is(i - 2, "choose"))) {
        cl.unordered = true;
      }
      if (w == "matter" && (r.is(i + 1, "which") || r.is(i + 2, "which"))) cl.unordered = true;
      // "Sequence: A, B, C", "Route: A, B", "Order: …"
      if ((w == "sequence" || w == "route" || w == "order" || w == "itinerary") &&
          r.is(i + 1, ":")) {
        cl.ordered = true;
      }
      // "in that order", "in this order", "in order", "one after the other", "sequentially".
      // ("in that order", "in exactly this order", "in the order given", "in order")
      if (((w == "order" || w == "sequence") &&
           (r.is(i - 1, "in") || r.is(i - 1, "that") || r.is(i - 1, "this") ||
            r.is(i - 1, "same") || r.is(i - 1, "given") ||
            (r.is(i - 1, "the") && r.is(i - 2, "in"))) &&
           !cl.unordered) ||
          w == "sequentially" || w == "consecutively" || w == "respectively" ||
          (w == "after" && (r.is(i - 1, "one") && (r.is(i + 1, "another") ||
                                                   (r.is(i + 1, "the") && r.is(i + 2, "other")))))) {
        cl.ordered = true;
      }
    }
  }
  // "or stay there" / "or stay put" inside a clause also makes it optional, and so does
  // "or stay at X" when X was named before: staying where one already is.
  auto named_before = [&](std::size_t at, std::size_t clause_first) {
    const int k = r.mention(at);
    if (k < 0) return false;
    const std::string& prop = mentions[static_cast<std::size_t>(k)].proposition;
    return std::any_of(mentions.begin(), mentions.end(), [&](const mention& m) {
      return m.last <= clause_first && m.proposition == prop;
    });
  };
  std::vector<bool> stays_put(out.clauses.size(), false);
  for (std::size_t c = 0; c < out.clauses.size(); ++c) {
    clause& cl = out.clauses[c];
    for (std::size_t i = cl.first; i + 2 < cl.last + 1 && i + 1 < n; ++i) {
      if (!r.is(i, "or") || r.verb(i + 1).kind != verb_kind::maintain) continue;
      std::size_t j = i + 2;
      if (r.is(j, "there") || r.is(j, "put") || r.is(j, "here")) stays_put[c] = true;
      if (r.is(j, "on") || r.is(j, "at") || r.is(j, "in")) ++j;
      while (r.is(j, "the") || r.is(j, "a")) ++j;
      if (named_before(j, cl.first)) stays_put[c] = true;
      if (stays_put[c]) cl.permission = true;
    }
  }
  // "and before all that, go to X": the mark goes to the command after the comma.
  for (std::size_t c = 0; c + 1 < out.clauses.size(); ++c) {
    const bool names = names_in[c];
    if (!names && out.clauses[c].first_marked) {
      out.clauses[c].first_marked = false;
      out.clauses[c + 1].first_marked = true;
    }
  }
  // "When X, go to Y, and this applies every time": the condition holds each time.
  for (std::size_t c = 1; c < out.clauses.size(); ++c) {
    if (names_in[c]) continue;
    bool every_time = false;
    for (std::size_t i = out.clauses[c].first; i + 1 < out.clauses[c].last + 1; ++i) {
      if ((r.is(i, "every") || r.is(i, "each")) && r.is(i + 1, "time")) every_time = true;
    }
    if (!every_time) continue;
    for (std::size_t k = 0; k < c; ++k) {
      const link lk = out.clauses[k].link;
      if (lk == link::once || lk == link::condition) {
        out.clauses[k].link = link::whenever;
        break;
      }
    }
  }
  // "Inspect X, but only after Y", "Only after Y may you enter X": X must wait for Y.
  for (std::size_t c = 0; c < out.clauses.size(); ++c) {
    const clause& cl = out.clauses[c];
    if (cl.link != link::after && cl.link != link::once) continue;
    const bool only_before = (cl.first > 0 && r.is(cl.first - 1, "only")) ||
                             (c > 0 && !names_in[c - 1] && out.clauses[c - 1].last > 0 &&
                              r.is(out.clauses[c - 1].last - 1, "only"));
    if (only_before) out.clauses[c].only = true;
  }
  // ", in exactly that order" after the list it orders.
  for (std::size_t c = 1; c < out.clauses.size(); ++c) {
    const bool names = names_in[c];
    if (names || !out.clauses[c].ordered) continue;
    // back to the start of the sentence: "A, B and finally C, in that order"
    for (std::size_t k = c; k-- > 0;) {
      out.clauses[k].ordered = true;
      if (out.clauses[k].sentence || k == 0) break;
    }
  }
  // "stay there or continue to X" and "... or stay in X" after a permission: options only.
  for (std::size_t c = 1; c < out.clauses.size(); ++c) {
    if (out.clauses[c].link != link::disj) continue;
    clause& prev = out.clauses[c - 1];
    // A choice between staying and going on is an option, not an obligation.
    bool prev_stays_put = false;
    for (std::size_t i = prev.first; i < prev.last; ++i) {
      if (r.verb(i).kind == verb_kind::maintain && !r.is(i + 1, "away") && !r.is(i + 1, "clear")) {
        prev_stays_put = true;
      }
    }
    if (prev.permission || prev_stays_put || stays_put[c]) {
      prev.permission = true;
      out.clauses[c].permission = true;
    }
  }
  // 2. Predicates.
  for (std::size_t i = 0; i < n; ++i) {
    const detail::verb_entry v = r.verb(i);
    if (v.kind == verb_kind::none) continue;
    predicate p{.lemma = v.lemma, .frame = v.frame, .token = i, .clause = clause_of(i)};
    const std::string_view next = r.word(i + 1);
    if ((v.kind == verb_kind::take || v.kind == verb_kind::motion) && next == "up") {
      p.lemma += " up";
    } else if (v.kind == verb_kind::maintain && (next == "away" || next == "clear")) {
      p.lemma += " " + std::string(next);
      p.frame = "avoid-52";
    }
    for (std::size_t j = i; j > 0 && j + 3 > i; --j) {
      if (r.mention(j - 1) >= 0) break;
      if (r.negator(j - 1)) p.negated = true;
    }
    out.predicates.push_back(std::move(p));
  }

  // 3. Roles.
  // "keep going and stop when…", "keep moving until…": carrying on, not a repetition.
  auto carrying_on = [&](std::size_t i) {
    const std::string_view w = r.word(i);
    if (w != "going" && w != "moving" && w != "on" && w != "flying" && w != "walking" &&
        w != "driving" && w != "heading" && w != "travelling" && w != "traveling" &&
        w != "rolling" && w != "running") {
      return false;
    }
    const std::string_view a = r.word(i + 1);
    return a.empty() || a == "and" || a == "until" || a == "till" || a == "," || a == "." ||
           a == "straight" || a == "forward" || a == "ahead" || a == "on";
  };
  std::vector<bool> repeat_clause(out.clauses.size(), false);
  for (std::size_t c = 0; c < out.clauses.size(); ++c) {
    const clause& cl = out.clauses[c];
    for (std::size_t i = cl.first; i < cl.last; ++i) {
      const std::string_view w = r.word(i);
      const std::string_view nx = r.word(i + 1);
      if (detail::is_repeat_word(w) || (w == "over" && r.is(i + 1, "and")) ||
          // "again and again", "time and again" (a lone "again" is once more)
          (w == "again" && (r.is(i + 1, "and") || r.is(i - 1, "and"))) ||
          // ("keep going", "keep moving on": carrying on, not a repetition)
          (w == "keep" && !is_staying_word(nx) && nx != "being" && !carrying_on(i + 1) &&
           (r.verb(i + 1).kind != verb_kind::none || (nx.size() > 4 && nx.ends_with("ing")))) ||
          (w == "back" && nx == "and" && r.is(i + 2, "forth")) ||
          // "make rounds of X and Y", "do your rounds"
          ((w == "rounds" || w == "round") && (r.is(i - 1, "make") || r.is(i - 1, "do") ||
                                               r.is(i - 1, "your") || r.is(i - 1, "doing"))) ||
          // "never stop visiting X", "without stopping", "don't stop going to X"
          (is_stop_word(w) && i > 0 && detail::is_negator(r.word(i - 1))) ||
          (is_stop_word(w) && r.is(i - 1, "t")) ||
          // "cycle / loop / circle / alternate between (or through) X and Y"
          w == "repeat" || w == "repeating" ||
          ((w == "loop" || w == "looping" || w == "circuit" || w == "circle") &&
           r.mention(i + 1 + (r.is(i + 1, "the") ? 1 : 0)) >= 0) ||
          ((w == "cycle" || w == "cycling" || w == "loop" || w == "looping" ||
            w == "circle" || w == "circling" || w == "alternate" || w == "alternating" ||
            w == "shuttle" || w == "shuttling" || w == "rotate" || w == "rotating") &&
           (nx == "between" || nx == "through" || nx == "among" || nx == "around" ||
            nx == "from"))) {
        repeat_clause[c] = true;
      }
    }
  }
  // ", repeat forever", "and keep doing that forever": a clause that names nothing repeats the
  // one before it.
  for (std::size_t c = 1; c < out.clauses.size(); ++c) {
    const bool names = names_in[c];
    if (!names && repeat_clause[c]) repeat_clause[c - 1] = true;
  }
  // A clause without a verb after one that avoids ("stay out of A, and out of B"): the verb
  // is understood.
  auto elided_avoid = [&](std::size_t c) {
    if (c == 0) return false;
    for (const predicate& pr : out.predicates) {
      if (pr.clause == c) return false;
    }
    return read_cues(r, out.clauses[c - 1].first, out.clauses[c - 1].last).avoid;
  };
  for (std::size_t k = 0; k < mentions.size(); ++k) {
    const mention& m = mentions[k];
    const std::size_t c = clause_of(m.first);
    const clause& cl = out.clauses[c];
    role_label lab{.text = m.text, .proposition = m.proposition, .first = m.first, .last = m.last,
                   .clause = c, .score = m.score};
    std::size_t window = cl.first;
    const role_label* prev = nullptr;
    if (!out.roles.empty() && out.roles.back().clause == c) {
      prev = &out.roles.back();
      window = std::max(window, prev->last);
    }
    // Coordination: only "and", "or", commas, articles between this mention and the previous.
    bool coordinated = prev != nullptr;
    bool disjoined = false, coordinator = false;
    std::string_view prep_before_prev;
    if (prev != nullptr) {
      std::size_t j = prev->first;
      while (j > cl.first && (r.is(j - 1, "the") || r.is(j - 1, "a") || r.is(j - 1, "an"))) --j;
      if (j > cl.first) {
        const std::string_view pw = r.word(j - 1);
        if (pw == "to" || pw == "at" || pw == "into" || pw == "in" || pw == "on" ||
            pw == "onto" || pw == "towards" || pw == "toward" || pw == "by") {
          prep_before_prev = pw;
        }
      }
    }
    for (std::size_t i = window; i < m.first && coordinated; ++i) {
      const std::string_view w = r.word(i);
      if (aside[i]) continue;
      if (w == "or" || w == "/" || w == "nor") {
        disjoined = disjoined || w != "nor";
        coordinator = true;
      } else if (w == "and" || w == "&") {
        coordinator = true;
      } else if (coordinator && !prep_before_prev.empty() && w == prep_before_prev) {
        // "get to A or to B", "end up at A or at B": the preposition is repeated.
      } else if (!(w == "," || w == "the" || w == "a" || w == "an" || w == "either" ||
                   w == "both" || w == "then" || w == "also" || w == "as" || w == "well")) {
        coordinated = false;
      }
    }
    // "at least one of A and B", "either of A and B", "any one of A, B and C": a choice.
    if (coordinated && !disjoined) {
      for (std::size_t i = cl.first; i + 1 < prev->first + 1 && i < n; ++i) {
        if ((r.is(i, "one") || r.is(i, "1")) && r.is(i + 1, "of") && !r.is(i - 1, "each") &&
            !r.is(i - 1, "every")) {
          disjoined = true;
        }
        if ((r.is(i, "either") || r.is(i, "any")) && r.is(i + 1, "of")) disjoined = true;
      }
    }
    if (coordinated && r.is(window, "then")) coordinated = false;
    // "the bathroom, and the garage last": the last one comes after the others.
    if (coordinated && (r.is(m.last, "last") || (r.is(m.last, "at") && r.is(m.last + 1, "the") &&
                                                  r.is(m.last + 2, "end")))) {
      coordinated = false;
    }
    if (coordinated) {
      lab.role = prev->role;
      lab.scope = prev->scope;
      lab.predicate = prev->predicate;
      lab.coordinated = true;
      lab.disjoined = disjoined;
    } else {
      const cues q = read_cues(r, window, m.first);
      const cues whole = read_cues(r, cl.first, m.first);
      // "leave X alone / behind / on the table": X is not taken.
      bool left_alone = false;
      for (std::size_t i = m.last; i < m.last + 2 && i < cl.last; ++i) {
        const std::string_view a = r.word(i);
        if (a == "alone" || a == "behind" || a == "untouched" || a == "on" || a == "where" ||
            a == "out" || a == "there") {
          left_alone = true;
        }
      }
      // A negation inside the mention itself (a domain phrase such as "except ... red").
      bool inner_neg = false;
      for (std::size_t i = m.first; i + 1 < m.last; ++i) {
        if (r.negator(i) || r.verb(i).kind == verb_kind::avoid ||
            detail::is_negator(out.ground.tokens[i].norm)) {
          inner_neg = true;
        }
      }
      // "(any) other (colour) than X", "all but X": everything except X.
      {
        std::size_t j = m.first;
        while (j > cl.first && (r.is(j - 1, "the") || r.is(j - 1, "a"))) --j;
        if (j > cl.first && r.is(j - 1, "than")) {
          for (std::size_t k = j - 1; k > cl.first && k + 4 > j; --k) {
            if (r.is(k - 1, "other") || r.is(k - 1, "rather")) inner_neg = true;
          }
        }
        if (j >= cl.first + 2 && r.is(j - 1, "but") &&
            (r.is(j - 2, "all") || r.is(j - 2, "anything") || r.is(j - 2, "everything"))) {
          inner_neg = true;
        }
      }
      // A subject described, not a place to go: "the bees are agitated today", "the hives
      // got angry" (unless what is said forbids it, below).
      // What is said of a subject follows the whole list it ends: "X and Y are off limits".
      const std::size_t said_at = [&] {
        std::size_t j = m.last;
        for (;;) {
          std::size_t k = j;
          while (r.is(k, "and") || r.is(k, "or") || r.is(k, ",") || r.is(k, "the") ||
                 r.is(k, "a") || r.is(k, "both") || r.is(k, "either")) {
            ++k;
          }
          if (k == j || r.mention(k) < 0) return j;
          j = mentions[static_cast<std::size_t>(r.mention(k))].last;
        }
      }();
      bool described = false;
      if (is_copula(r.word(m.last)) &&
          q.last_verb == verb_kind::none && !q.destination_prep && !q.path && !q.neg &&
          // ("until the breakwater is inspected", "once X is reached": the event names X)
          cl.link != link::until && cl.link != link::once && cl.link != link::after &&
          cl.link != link::before && cl.link != link::condition && cl.link != link::whenever) {
        const std::string_view a = r.word(m.last + 1);
        described = !(a == "where" || a == "never" || a == "not" || a == "t" || a == "your" ||
                      a == "the" || a == "my" || a == "our" ||
                      a == "a" || a == "an" || a == "to" || a == "visited" || a == "reached" ||
                      a == "next" || a == "first" || a == "last" || a == "also");
      }
      // "X is off limits", "X is closed today", "X are forbidden": X is avoided.
      // "X is never to be used", "X must not be entered", "X should never be visited".
      const std::size_t sl = said_at;
      if ((r.is(sl, "is") || r.is(sl, "are") || r.is(sl, "must") || r.is(sl, "should") ||
           r.is(sl, "may") || r.is(sl, "can") || r.is(sl, "cannot")) &&
          q.last_verb == verb_kind::none && !q.destination_prep) {
        const std::size_t a = sl + 1;
        if (r.is(sl, "cannot") || r.is(a, "never") || (r.is(a, "not") && !r.is(a + 1, "only")) ||
            r.is(a, "t")) {
          inner_neg = true;
        }
        // "X must be avoided", "X is to be avoided", "X has to be skipped"
        for (std::size_t k = sl + 1; k < sl + 5 && k < cl.last; ++k) {
          if (r.verb(k).kind == verb_kind::avoid && r.is(k - 1, "be")) inner_neg = true;
        }
      }
      // "X is where you must remain", "X is where you should go": what is said of X follows.
      bool where_clause = false;
      if ((r.is(m.last, "is") || r.is(m.last, "are")) && r.is(m.last + 1, "where") &&
          q.last_verb == verb_kind::none) {
        where_clause = true;
      }
      if (r.is(sl, "is") || r.is(sl, "are") || r.is(sl, "will")) {
        for (std::size_t i = sl + 1; i < sl + 5 && i < cl.last; ++i) {
          const std::string_view a = r.word(i);
          if (is_forbidding_word(a) || (a == "off" && r.is(i + 1, "limits")) ||
              (a == "out" && r.is(i + 1, "of") && r.is(i + 2, "bounds")) ||
              (a == "not" && (r.is(i + 1, "allowed") || r.is(i + 1, "permitted") ||
                              r.is(i + 1, "accessible") || r.is(i + 1, "safe")))) {
            inner_neg = true;
          }
        }
      }
      if (described && !inner_neg) {
        // the subject takes no role
        continue;
      }
      // "exit into X", "leave the hall to X": a preposition of destination after the verb of
      // departure names where the motion ends, not where it starts.
      const bool depart =
          q.depart && !(q.last_verb == verb_kind::depart && q.prep_after_verb);
      const cues after = where_clause ? read_cues(r, m.last, cl.last) : cues{};
      if (inner_neg) {
        lab.role = role::avoid;
      } else if (where_clause && (after.maintain || after.within)) {
        lab.role = role::stay;
        if (after.always) lab.scope = scope::always;
      } else if (where_clause && (after.avoid || after.neg)) {
        lab.role = role::avoid;
      } else if (q.neg && (depart || q.away ||
                           (q.source && !q.source_closed && q.last_verb == verb_kind::motion))) {
        // ("don't move from there", "never go away from X": stay)
        lab.role = role::stay;
      } else if (depart && !q.avoid && whole.last_verb == verb_kind::none &&
                 (whole.avoid || elided_avoid(c))) {
        lab.role = role::avoid;  // "stay out of A at all times, and out of B until …"
      } else if (depart) {
        lab.role = left_alone ? role::avoid : role::source;
      } else if (q.avoid) {
        lab.role = role::avoid;
      } else if (q.neg) {
        lab.role = role::avoid;
      } else if (q.maintain || q.within) {
        lab.role = role::stay;
      } else if (q.path) {
        lab.role = role::path;
      } else if (q.source && !q.source_closed) {
        lab.role = role::source;
      } else if ((q.last_verb == verb_kind::take || q.last_verb == verb_kind::put ||
                  q.last_verb == verb_kind::carry || q.last_verb == verb_kind::perceive) &&
                 !q.prep_after_verb) {
        lab.role = role::theme;
      } else if (q.last_verb == verb_kind::none && !q.destination_prep &&
                 (whole.last_verb == verb_kind::take || whole.last_verb == verb_kind::perceive) &&
                 !whole.prep_after_verb) {
        lab.role = role::theme;
      } else {
        lab.role = role::destination;
      }
      if (lab.role == role::avoid) lab.route = q.route || whole.route;
      lab.only = q.only_path;
      lab.sometime = q.sometime;
      // "go by the loadout on the way", "stop at X along the way": a waypoint.
      if (lab.role == role::destination) {
        for (std::size_t i = m.last; i + 2 < cl.last + 1 && i < m.last + 4; ++i) {
          if ((r.is(i, "on") || r.is(i, "along")) && (r.is(i + 1, "the") || r.is(i + 1, "your")) &&
              r.is(i + 2, "way") && !r.is(i + 3, "to")) {
            lab.role = role::path;
          }
          if (r.is(i, "en") && r.is(i + 1, "route")) lab.role = role::path;
        }
      }
      // "and make sure you also visit X", "visit X too", "X as well": one more goal, in no
      // order with the others.
      if (c > 0 && (cl.link == link::conj || cl.sentence ||
                    (cl.link == link::then && cl.cue.empty()))) {
        for (std::size_t i = cl.first; i < cl.last; ++i) {
          if (r.is(i, "also") || r.is(i, "too") || (r.is(i, "as") && r.is(i + 1, "well"))) {
            lab.additional = true;
          }
        }
      }
      if (lab.role == role::stay) {
        for (std::size_t i = cl.first; i < m.first; ++i) {
          const std::string_view w = r.word(i);
          if (w == "eventually" || w == "ultimately" || w == "finally" ||
              (w == "end" && r.is(i + 1, "up")) || w == "settle" || w == "park") {
            lab.eventual = true;
          }
        }
        // "..., then stay at X": a stay that follows goals begins when they are done.
        const bool has_goal_before = std::any_of(
            out.roles.begin(), out.roles.end(), [&](const role_label& o) {
              return o.clause < c && (o.role == role::destination || o.role == role::path ||
                                      o.role == role::theme);
            });
        if (has_goal_before && c > 0 && !cl.cue.empty() &&
            (cl.link == link::then || cl.link == link::after)) {
          lab.eventual = true;
        }
      }
      if (lab.role == role::avoid || lab.role == role::stay) {
        if (whole.always || (whole.emphatic_always && !lab.route)) lab.scope = scope::always;
        // "do not enter X first", "do not first go through X": only until the goal.
        bool first_word = false, way = false;
        for (std::size_t i = cl.first; i < cl.last; ++i) {
          if (r.is(i, "first") && r.mention(i) < 0) first_word = true;
          if ((r.is(i, "way") && (r.is(i - 1, "your") || r.is(i - 1, "the"))) ||
              (r.is(i, "en") && r.is(i + 1, "route"))) {
            way = true;
          }
        }
        // "... at any point", "... at any time", "... ever", "... at all times" after it.
        for (std::size_t i = m.last; i < cl.last; ++i) {
          if ((r.is(i, "any") || r.is(i, "all") || r.is(i, "no")) &&
              (r.is(i + 1, "point") || r.is(i + 1, "time") || r.is(i + 1, "times") ||
               r.is(i + 1, "cost"))) {
            lab.scope = scope::always;
          }
          if (r.is(i, "ever") || r.is(i, "never")) lab.scope = scope::always;
        }
        if (first_word) lab.scope = scope::until;
        if (way && lab.role == role::avoid) lab.route = true;
      }
      // the last predicate of the clause before the mention (predicates are in token order)
      const auto after_it = std::lower_bound(
          out.predicates.begin(), out.predicates.end(), m.first,
          [](const predicate& pr, std::size_t t) { return pr.token < t; });
      if (after_it != out.predicates.begin() && std::prev(after_it)->token >= cl.first) {
        lab.predicate = static_cast<int>(std::prev(after_it) - out.predicates.begin());
      }
    }
    lab.repeated = repeat_clause[c];
    out.roles.push_back(std::move(lab));
  }

  // "A, B or C", "A, B, or C, any one of them": the last coordinator makes the whole list a
  // choice.
  for (std::size_t k = 1; k < out.roles.size(); ++k) {
    if (!out.roles[k].disjoined) continue;
    std::size_t j = k;
    while (j > 0 && out.roles[j].coordinated && out.roles[j - 1].clause == out.roles[k].clause) {
      --j;
      if (!out.roles[j + 1].disjoined) {
        bool comma_only = true;
        for (std::size_t t = out.roles[j].last; t < out.roles[j + 1].first; ++t) {
          if (r.is(t, "and") || r.is(t, "&")) comma_only = false;
        }
        if (!comma_only) break;
        out.roles[j + 1].disjoined = true;
      }
    }
  }

  // "avoid going to Y through X": Y is still the goal, the route through X is what is avoided.
  for (std::size_t k = 0; k + 1 < out.roles.size(); ++k) {
    role_label& a = out.roles[k];
    role_label& b = out.roles[k + 1];
    if (a.role == role::avoid && !a.coordinated && !a.route && b.role == role::path &&
        b.clause == a.clause && !b.coordinated) {
      bool verb_between = false;
      for (std::size_t i = a.last; i < b.first; ++i) {
        if (r.verb(i).kind != verb_kind::none) verb_between = true;
      }
      if (!verb_between) {
        a.role = role::destination;
        b.role = role::avoid;
        b.route = true;
        b.scope = scope::until;
        a.scope = scope::unmarked;
      }
    }
  }

  // "until you have visited Y, do not enter X", "... but until you reach Y keep away from X",
  // "Until you've done that, stay away from X": an "until" clause bounds the one after it.
  for (std::size_t c = 0; c + 1 < out.clauses.size(); ++c) {
    if (out.clauses[c].link != link::until) continue;
    const nlp::link next = out.clauses[c + 1].link;
    if (next != link::then && next != link::none) continue;
    if (next == link::then && !out.clauses[c + 1].cue.empty()) continue;
    for (role_label& lab : out.roles) {
      if (lab.clause == c + 1 && (lab.role == role::avoid || lab.role == role::stay)) {
        lab.scope = scope::until;
      }
    }
  }
  // A bare "never leave", "don't ever come out", "and stay for good" keeps one in the place
  // named last.
  for (std::size_t i = 1; i < n; ++i) {
    const detail::verb_entry v = r.verb(i);
    const std::string_view w = r.word(i);
    const bool come_out = (w == "come" || w == "get" || w == "go") && r.is(i + 1, "out");
    bool negated = false;
    for (std::size_t k = i; k-- > 0 && k + 4 > i;) negated = negated || r.negator(k);
    const bool leaving = (v.kind == verb_kind::depart || come_out) && negated;
    const bool staying = v.kind == verb_kind::maintain && std::string_view(v.lemma) != "wait" &&
                         std::string_view(v.lemma) != "keep" && !negated;
    if (!leaving && !staying) continue;
    std::size_t j = i + 1 + (come_out ? 1 : 0);
    // nothing named after it in the clause: "never leave", "stay for good", "remain forever"
    const std::size_t c = clause_of(i);
    bool object = false;
    for (std::size_t k = j; k < out.clauses[c].last; ++k) object = object || r.mention(k) >= 0;
    const bool ends = j >= out.clauses[c].last || detail::is_punctuation(r.word(j)) ||
                      r.is(j, "for") || r.is(j, "forever") || r.is(j, "permanently") ||
                      r.is(j, "again") || r.is(j, "ever") || r.is(j, "and");
    if (object || !ends) continue;
    const role_label* last = nullptr;
    for (const role_label& lab : out.roles) {
      if (lab.last <= i && lab.role != role::avoid) last = &lab;
    }
    if (last == nullptr || last->clause == c) continue;
    role_label stay = *last;
    stay.role = role::stay;
    stay.clause = c;
    stay.first = i;
    stay.last = i;
    stay.text = last->text;
    stay.coordinated = stay.disjoined = false;
    stay.scope = scope::unmarked;
    const auto at = std::find_if(out.roles.begin(), out.roles.end(),
                                 [i](const role_label& lab) { return lab.first > i; });
    out.roles.insert(at, std::move(stay));
  }

  // Scope from the clauses that follow: "avoid X until Y", "avoid X before reaching Y", and a
  // later permission to go to X ("if you reached Y you may go to X").
  // "until the end of the mission", "until the rest of the day": no bound at all.
  auto open_ended = [&](std::size_t c) {
    if (names_in[c]) return false;
    for (std::size_t i = out.clauses[c].first; i < out.clauses[c].last; ++i) {
      if (r.is(i, "end") || r.is(i, "rest") || r.is(i, "finish") || r.is(i, "forever") ||
          r.is(i, "notice")) {
        return true;
      }
    }
    return false;
  };
  // the last clause that permits going to each place
  std::unordered_map<std::string, std::size_t> last_permitted;
  for (const role_label& other : out.roles) {
    if (out.clauses[other.clause].permission && other.role != role::avoid) {
      std::size_t& at = last_permitted[other.proposition];
      at = std::max(at, other.clause);
    }
  }
  for (role_label& lab : out.roles) {
    if (lab.role != role::avoid && lab.role != role::stay) continue;
    const std::size_t c = lab.clause;
    if (c + 1 < out.clauses.size() && !open_ended(c + 1) &&
        (out.clauses[c + 1].link == link::until ||
         (out.clauses[c + 1].link == link::before && lab.role == role::avoid))) {
      lab.scope = scope::until;
    }
    if (lab.role != role::avoid) continue;
    if (const auto it = last_permitted.find(lab.proposition);
        it != last_permitted.end() && it->second > c) {
      lab.scope = scope::until;
    }
  }

  // Objects of carry and take verbs that are not propositions ("push the chair").
  for (const predicate& p : out.predicates) {
    const verb_kind k = detail::lookup_verb(out.ground.tokens[p.token]).kind;
    if (k != verb_kind::carry && k != verb_kind::take && k != verb_kind::motion &&
        k != verb_kind::put) {
      continue;
    }
    for (std::size_t i = p.token + 1; i < n && i < p.token + 5; ++i) {
      if (r.mention(i) >= 0) {
        // "the yellow (colour) object": a mention describing the object, then its noun.
        std::size_t j = out.ground.mentions[static_cast<std::size_t>(r.mention(i))].last;
        if (r.is(j, "color") || r.is(j, "colour") || r.is(j, "colored") || r.is(j, "coloured")) ++j;
        if (j < n && detail::is_object_noun(r.word(j)) && r.word(j) != "it" && r.word(j) != "them") {
          out.objects.emplace_back(j, std::string(r.word(j)));
        }
        break;
      }
      if (r.word(i) == "to" || r.word(i) == "into") break;
      if (detail::is_object_noun(r.word(i)) && r.word(i) != "it" && r.word(i) != "them") {
        out.objects.emplace_back(i, std::string(r.word(i)));
        break;
      }
    }
  }
  return out;
}

std::string labelling::bracketed() const {
  std::string s;
  const auto& toks = ground.tokens;
  std::vector<int> role_at(toks.size(), -1);
  for (std::size_t k = 0; k < roles.size(); ++k) {
    for (std::size_t t = roles[k].first; t < roles[k].last && t < toks.size(); ++t) {
      role_at[t] = static_cast<int>(k);
    }
  }
  std::vector<bool> agent_after(toks.size(), false);
  std::vector<bool> clause_has_agent(clauses.size(), false);
  for (const predicate& p : predicates) {
    if (p.clause < clauses.size() && !clause_has_agent[p.clause] && p.token < toks.size()) {
      clause_has_agent[p.clause] = true;
      std::size_t at = p.token;
      if (p.lemma.find(' ') != std::string::npos && at + 1 < toks.size()) ++at;
      agent_after[at] = true;
    }
  }
  for (std::size_t i = 0; i < toks.size(); ++i) {
    if (!s.empty()) s += ' ';
    if (role_at[i] >= 0) {
      const role_label& lab = roles[static_cast<std::size_t>(role_at[i])];
      s += lab.text;
      s += " [";
      s += to_string(lab.role);
      s += ']';
      i = lab.last - 1;
      continue;
    }
    s += toks[i].text;
    if (agent_after[i]) s += " [arg0]";
  }
  return s;
}

nlohmann::json labelling::to_json() const {
  nlohmann::json j;
  j["propositions"] = ground.propositions();
  j["roles"] = nlohmann::json::array();
  for (const role_label& lab : roles) {
    nlohmann::json o{{"text", lab.text},       {"proposition", lab.proposition},
                     {"role", to_string(lab.role)}, {"clause", lab.clause}};
    if (lab.scope == scope::always) o["scope"] = "always";
    if (lab.scope == scope::until) o["scope"] = "until";
    if (lab.disjoined) o["or"] = true;
    if (lab.repeated) o["repeated"] = true;
    if (lab.route) o["route"] = true;
    if (lab.only) o["only"] = true;
    if (lab.eventual) o["eventual"] = true;
    if (lab.sometime) o["sometime"] = true;
    j["roles"].push_back(std::move(o));
  }
  j["predicates"] = nlohmann::json::array();
  for (const predicate& p : predicates) {
    j["predicates"].push_back(
        {{"lemma", p.lemma}, {"frame", p.frame}, {"clause", p.clause}, {"negated", p.negated}});
  }
  j["clauses"] = nlohmann::json::array();
  for (const clause& c : clauses) {
    std::string text;
    for (std::size_t i = c.first; i < c.last && i < ground.tokens.size(); ++i) {
      if (!text.empty()) text += ' ';
      text += ground.tokens[i].text;
    }
    nlohmann::json o{{"text", text}, {"link", to_string(c.link)}};
    if (!c.cue.empty()) o["cue"] = c.cue;
    if (c.permission) o["permission"] = true;
    if (c.first_marked) o["first"] = true;
    if (c.ordered) o["ordered"] = true;
    if (c.unordered) o["unordered"] = true;
    j["clauses"].push_back(std::move(o));
  }
  j["bracketed"] = bracketed();
  auto amb = [](const std::vector<ambiguity>& v) {
    nlohmann::json a = nlohmann::json::array();
    for (const ambiguity& x : v) a.push_back({{"text", x.text}, {"candidates", x.candidates}});
    return a;
  };
  j["ambiguous"] = amb(ground.ambiguous);
  j["unknown"] = amb(ground.unknown);
  return j;
}

}  // namespace cottl::nlp
