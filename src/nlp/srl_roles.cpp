#include <algorithm>

#include "cottl/base/text.hpp"
#include "lexicon_internal.hpp"
#include "srl_internal.hpp"

namespace cottl::nlp::detail {

void label_roles(const reader& r, const std::vector<bool>& aside, labelling& out) {
  const std::size_t n = r.size();
  const auto& mentions = out.ground.mentions;
  auto clause_of = [&](std::size_t tok) { return detail::clause_of(out.clauses, tok); };
  const std::vector<bool> names_in = clauses_naming(out);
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
      // (a word of a name is no repetition: "the patrol hut"; nor is "Patrol to drone", the
      // ski patrol calling)
      if (r.mention(i) >= 0) continue;
      const std::string_view w = r.word(i);
      const std::string_view nx = r.word(i + 1);
      if ((detail::is_repeat_word(w) && !(w == "patrol" && nx == "to")) ||
          (w == "over" && r.is(i + 1, "and")) ||
          // "again and again", "time and again" (a lone "again" is once more)
          (w == "again" && (r.is(i + 1, "and") || r.is(i - 1, "and"))) ||
          // ("keep going", "keep moving on": carrying on, not a repetition)
          // ("keep watch over X" watches one place)
          (w == "keep" && !is_staying_word(nx) && nx != "being" && nx != "watch" &&
           !carrying_on(i + 1) &&
           (r.verb(i + 1).kind != verb_kind::none || (nx.size() > 4 && nx.ends_with("ing")))) ||
          // ("keep on visiting X")
          (w == "keep" && nx == "on" && r.word(i + 2).size() > 4 &&
           r.word(i + 2).ends_with("ing") && r.verb(i + 2).kind != verb_kind::none &&
           !carrying_on(i + 2)) ||
          (w == "back" && nx == "and" && (r.is(i + 2, "forth") || r.is(i + 2, "fourth"))) ||
          // "make rounds of X and Y", "do your rounds"
          ((w == "rounds" || w == "round") && (r.is(i - 1, "make") || r.is(i - 1, "do") ||
                                               r.is(i - 1, "your") || r.is(i - 1, "doing"))) ||
          // "never stop visiting X", "without stopping", "don't stop going to X"
          (is_stop_word(w) && i > 0 && detail::is_negator(r.word(i - 1))) ||
          (is_stop_word(w) && r.is(i - 1, "t")) ||
          // "cycle / loop / circle / alternate between (or through) X and Y"
          w == "repeat" || w == "repeating" ||
          // "every hour check X", "hourly": a round that comes back
          w == "hourly" || w == "nightly" ||
          // "every so often", "from time to time", "now and then"
          (w == "every" && nx == "so" && r.is(i + 2, "often")) ||
          (w == "time" && r.is(i - 1, "to") && r.is(i - 2, "time") && r.is(i - 3, "from")) ||
          (w == "now" && nx == "and" && (r.is(i + 2, "then") || r.is(i + 2, "again"))) ||
          ((w == "every" || w == "each") &&
           (nx == "hour" || nx == "minute" || nx == "minutes" || nx == "hours" || nx == "day" ||
            nx == "morning" || nx == "evening" || nx == "night" || nx == "shift" ||
            nx == "half")) ||
          ((w == "loop" || w == "looping" || w == "circuit" || w == "circle") &&
           r.mention(i + 1 + (r.is(i + 1, "the") ? 1 : 0)) >= 0) ||
          ((w == "cycle" || w == "cycling" || w == "loop" || w == "looping" || w == "circle" ||
            w == "circling" || w == "alternate" || w == "alternating" || w == "shuttle" ||
            w == "shuttling" || w == "rotate" || w == "rotating") &&
           (nx == "between" || nx == "through" || nx == "among" || nx == "around" ||
            nx == "from")) ||
          // "shuttle water between X and Y", "ferry the trays between X and Y"
          ((w == "shuttle" || w == "shuttling" || w == "ferry" || w == "ferrying") && [&] {
            for (std::size_t k = i + 1; k <= i + 4 && k < r.size(); ++k) {
              if (r.mention(k) >= 0 || r.tokens()[k].punct) return false;
              if (r.is(k, "between")) return true;
            }
            return false;
          }())) {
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
  // "Every so often, swing by X", "From time to time, check X": or the one after it, when it
  // opens the sentence.
  for (std::size_t c = 0; c + 1 < out.clauses.size(); ++c) {
    if (!names_in[c] && repeat_clause[c] && (c == 0 || out.clauses[c].sentence) &&
        !out.clauses[c + 1].sentence) {
      repeat_clause[c + 1] = true;
    }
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
        if (pw == "to" || pw == "at" || pw == "into" || pw == "in" || pw == "on" || pw == "via" ||
            pw == "through" || pw == "past" || pw == "onto" || pw == "towards" || pw == "toward" ||
            pw == "by") {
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
                   w == "both" || w == "then" || w == "also" || w == "as" || w == "well" ||
                   (coordinator && detail::generic_adjective(w)))) {  // "or the big wheel"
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
    // "head to the scaffolding the mixer is running": a subject, not one more of the list
    if (coordinated && !coordinator && !r.is(window, ",") &&
        (is_copula(r.word(m.last)) || is_modal(r.word(m.last)))) {
      coordinated = false;
    }
    // "the bathroom, and the garage last": the last one comes after the others.
    if (coordinated && (r.is(m.last, "last") || (r.is(m.last, "at") && r.is(m.last + 1, "the") &&
                                                  r.is(m.last + 2, "end")))) {
      coordinated = false;
    }
    if (coordinated) {
      lab.role = prev->role;
      lab.scope = prev->scope;
      lab.route = prev->route;  // ("without passing A or B on the way": both on the way)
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
          bool joined = false;  // ("berth 1 the galley is closed": two clauses, no list)
          while (r.is(k, "and") || r.is(k, "or") || r.is(k, ",") || r.is(k, "the") ||
                 r.is(k, "a") || r.is(k, "both") || r.is(k, "either")) {
            joined = joined || r.is(k, "and") || r.is(k, "or") || r.is(k, ",");
            ++k;
          }
          if (k == j || !joined || r.mention(k) < 0) return j;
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
      bool kept_at = false;
      if ((r.is(sl, "is") || r.is(sl, "are") || r.is(sl, "must") || r.is(sl, "should") ||
           r.is(sl, "shall") || r.is(sl, "may") || r.is(sl, "can") || r.is(sl, "cannot")) &&
          q.last_verb == verb_kind::none && !q.destination_prep) {
        const std::size_t a = sl + 1;
        if (r.is(sl, "cannot") || r.is(a, "never") || (r.is(a, "not") && !r.is(a + 1, "only")) ||
            r.is(a, "t")) {
          inner_neg = true;
        }
        // "X must be avoided", "X is to be avoided", "X has to be skipped"; "X must not be
        // left" keeps the robot there
        for (std::size_t k = sl + 1; k < sl + 5 && k < cl.last; ++k) {
          if (r.verb(k).kind == verb_kind::avoid && r.is(k - 1, "be")) inner_neg = true;
          if (inner_neg && r.is(k - 1, "be") &&
              (r.is(k, "left") || r.is(k, "abandoned") || r.is(k, "exited"))) {
            kept_at = true;
          }
        }
      }
      // "X is where you must remain", "X is where you should go": what is said of X follows.
      bool where_clause = false;
      if ((r.is(m.last, "is") || r.is(m.last, "are")) && r.is(m.last + 1, "where") &&
          q.last_verb == verb_kind::none) {
        where_clause = true;
      }
      if (r.is(sl, "is") || r.is(sl, "are") || r.is(sl, "will") || r.is(sl, "stays") ||
          r.is(sl, "remains")) {
        for (std::size_t i = sl + 1; i < sl + 5 && i < cl.last; ++i) {
          const std::string_view a = r.word(i);
          // ("X is a no-fly zone", "a no-go area", "no entry")
          const bool no_go = a == "no" && (r.is(i + 1, "fly") || r.is(i + 1, "go") ||
                                           r.is(i + 1, "entry") || r.is(i + 1, "access"));
          if (is_forbidding_word(a) || no_go || (a == "off" && r.is(i + 1, "limits")) ||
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
      if (kept_at) {
        lab.role = role::stay;
      } else if (inner_neg) {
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
      } else if (depart && !q.avoid &&
                 ((whole.last_verb == verb_kind::none && (whole.avoid || elided_avoid(c))) ||
                  (prev != nullptr && prev->role == role::avoid && q.last_verb == verb_kind::none &&
                   (r.is(window, "and") || r.is(window, "or") || r.is(window, ","))))) {
        // ("stay off A and out of B": the avoiding verb is understood)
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
              // "and at the end stay at X", "in the end, settle at X"
              (w == "end" && r.is(i - 1, "the") && (r.is(i - 2, "at") || r.is(i - 2, "in"))) ||
              (w == "end" && r.is(i + 1, "up")) || w == "settle" || w == "park" ||
              // "end the shift parked at X", "finish the day at X"
              ((w == "end" || w == "finish") && (r.is(i + 1, "the") || r.is(i + 1, "your")))) {
            lab.eventual = true;
          }
        }
        // "be parked at X at the end of the round"
        for (std::size_t i = m.last; i + 2 < cl.last; ++i) {
          if (r.is(i, "at") && r.is(i + 1, "the") && r.is(i + 2, "end")) lab.eventual = true;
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
  // ("Before you've been to aisle 1, do not go into aisle 2" bounds an avoidance the same way)
  for (std::size_t c = 0; c + 1 < out.clauses.size(); ++c) {
    // (a "before" clause only when it opens its sentence and the command follows in it)
    const bool before = out.clauses[c].link == link::before &&
                        (c == 0 || out.clauses[c].sentence) && !out.clauses[c + 1].sentence;
    // (and an "until" clause bounds no next sentence: "Do not enter A until you have been to B.
    // Never go to C.")
    if ((out.clauses[c].link != link::until || out.clauses[c + 1].sentence) && !before) continue;
    const nlp::link next = out.clauses[c + 1].link;
    if (next != link::then && next != link::none) continue;
    if (next == link::then && !out.clauses[c + 1].cue.empty()) continue;
    for (role_label& lab : out.roles) {
      if (lab.clause == c + 1 && (lab.role == role::avoid || (lab.role == role::stay && !before))) {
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
    if (w == "park" && r.is(j, "up")) ++j;  // "and park up"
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
          r.is(i, "notice") || r.is(i, "otherwise") || r.is(i, "closing") ||
          // ("till the session ends", "until the shift finishes", "till we call")
          r.is(i, "ends") || r.is(i, "finishes") || r.is(i, "closes") ||
          ((r.is(i, "we") || r.is(i, "i") || r.is(i, "someone")) && i + 1 < out.clauses[c].last &&
           (r.is(i + 1, "call") || r.is(i + 1, "say") || r.is(i + 1, "tell")))) {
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
}

}  // namespace cottl::nlp::detail
