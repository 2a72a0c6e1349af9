#include <algorithm>
#include <array>

#include "english.hpp"
#include "lexicon_internal.hpp"
#include "srl_internal.hpp"

namespace cottl::nlp::detail {

bool is_stop_word(std::string_view w) {
  return w == "stop" || w == "stopping" || w == "cease" || w == "ceasing" || w == "quit" ||
         w == "quitting" || w == "end" || w == "ending" || w == "pause" || w == "pausing";
}

// Verbs of staying put, base or -ing form ("keep hovering at X", "park there").
bool is_staying_word(std::string_view w) {
  // ("wait there" is a pause before what comes next, so "wait" is not among them)
  for (std::string_view stem : {"hover", "park", "settle", "sit", "rest", "stay", "remain",
                                "linger", "idle", "perch", "stand", "hang", "hold", "standby"}) {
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
  return w == "must" || w == "should" || w == "may" || w == "can" || w == "cannot" || w == "will" ||
         w == "shall" || w == "has" || w == "have" || w == "needs";
}

bool addressee(std::string_view w) {
  return w == "robot" || w == "drone" || w == "rover" || w == "bot" || w == "unit" || w == "uav" ||
         w == "agv" || w == "copter" || w == "vehicle";
}

// Words after a place that say it must not be entered: "X is off limits", "X is closed".
bool is_forbidding_word(std::string_view w) {
  return w == "forbidden" || w == "prohibited" || w == "closed" || w == "blocked" ||
         w == "banned" || w == "dangerous" || w == "hazardous" || w == "unsafe" ||
         w == "inaccessible" || w == "restricted" || w == "barred" || w == "unavailable" ||
         w == "flooded" || w == "contaminated";
}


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

// "a pallet of bags waiting at X", "the parcels sitting at Y": a staying word in -ing right
// after a noun tells where the thing is, not where to stay.
bool describes_a_thing(const reader& r, std::size_t i) {
  if (i == 0 || !r.word(i).ends_with("ing")) return false;
  const token& prev = r.tokens()[i - 1];
  return !prev.punct && r.verb(i - 1).kind == verb_kind::none &&
         !detail::function_word(detail::match_key(prev.lemma)) && prev.norm.size() > 3 &&
         prev.norm.ends_with('s') && prev.norm != prev.lemma && detail::is_english_noun(prev.lemma);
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
    // (the particle past the one kept away: "keep the robot out of X", "keep it clear of X")
    std::size_t p = i + 1;
    if (std::string_view(v.lemma) == "keep") {
      if (r.is(p, "it") || r.is(p, "yourself") || r.is(p, "itself")) {
        p += 1;
      } else if (r.is(p, "the") && addressee(r.word(p + 1))) {
        p += 2;
      }
    }
    const std::string_view particle = r.word(p);
    // ("stay well clear of X", "keep far away from X"; "stay out of X", but "stay out there"
    // is staying)
    const bool intensified = (particle == "well" || particle == "far" || particle == "right") &&
                             (r.is(p + 1, "clear") || r.is(p + 1, "away"));
    const bool away = particle == "away" || particle == "clear" || particle == "off" ||
                      intensified ||
                      (particle == "out" && !r.is(p + 1, "there") && !r.is(p + 1, "here"));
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
               // ("keep on visiting X" is a repetition too)
               !(std::string_view(v.lemma) == "keep" && next == "on" &&
                 r.word(i + 2).ends_with("ing") && r.verb(i + 2).kind != verb_kind::none &&
                 !is_staying_word(r.word(i + 2))) &&
               !(i > 0 && (r.is(i - 1, "is") || r.is(i - 1, "are") || r.is(i - 1, "was"))) &&
               !describes_a_thing(r, i)) {
      // ("keep visiting X" is a repetition, not a place to stay; "the professor is waiting
      // at X" describes someone else)
      c.maintain = true;
    } else if (w == "be" && c.always) {
      c.maintain = true;  // "always be in X"
    } else if (is_staying_word(w) &&
               (next == "there" || next == "here" || next == "at" || next == "in" ||
                next == "tight" ||  // "sit tight at X"
                next == "on" || next == "over" || next == "above" || next == "by" ||
                next == "inside" || next == "around" || next == "about" ||
                (w == "park" && next == "up")) &&  // "park up at X"
               !describes_a_thing(r, i)) {
      c.maintain = true;  // "hover there", "park here", "keep hovering at X"
    } else if (w == "stop" && (next == "there" || next == "here") && r.mention(i + 1) >= 0) {
      c.maintain = true;  // "stop there" at the end of a plan (the pronoun names the place)
    } else if ((w == "hold" || w == "holding") &&
               (next == "position" || next == "station" || next == "steady" ||
                ((next == "your" || next == "its") && r.is(i + 2, "position")))) {
      c.maintain = true;  // "hold position over X"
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
    // ("Rule from campus safety: drones must never enter X": a heading's "from" is no source)
    if (w == ":") c.source = false;
    // "going by X", "coming by X": a motion by a place passes it.
    if (w == "by" && i > from && r.verb(i - 1).kind == verb_kind::motion &&
        r.word(i - 1).ends_with("ing") && detail::base_form(r.word(i - 1)) != r.word(i - 1)) {
      c.path = true;
    }
    // "by (first) visiting X": the means of a motion is a waypoint.
    if (w == "by") {
      std::size_t j = i + 1;
      if (r.is(j, "first")) ++j;
      const verb_kind k = r.verb(j).kind;
      if (k == verb_kind::motion || k == verb_kind::traverse) c.path = true;
    }
    // "without touching X" forbids contact, not a route: an avoid like "avoiding X".
    // ("without flying over X", "without passing over X": over it on the way)
    const bool over_on_the_way =
        w == "over" && i > from && r.word(i - 1).ends_with("ing") &&
        (r.verb(i - 1).kind == verb_kind::motion || r.verb(i - 1).kind == verb_kind::traverse);
    if ((r.path_preposition(i) && w != "touching") || over_on_the_way ||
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

}  // namespace cottl::nlp::detail
