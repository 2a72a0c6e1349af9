#include <algorithm>

#include "cottl/base/text.hpp"
#include "lexicon_internal.hpp"
#include "srl_internal.hpp"

namespace cottl::nlp::detail {

std::size_t clause_of(const std::vector<clause>& clauses, std::size_t tok) {
  // the last clause that starts at or before the token
  const auto it = std::upper_bound(clauses.begin(), clauses.end(), tok,
                                   [](std::size_t t, const clause& c) { return t < c.first; });
  if (it == clauses.begin()) return 0;
  const std::size_t c = static_cast<std::size_t>(it - clauses.begin()) - 1;
  return tok < clauses[c].last ? c : clauses.size() - 1;
}

std::vector<bool> clauses_naming(const labelling& out) {
  std::vector<bool> names(out.clauses.size(), false);
  for (const mention& m : out.ground.mentions) names[clause_of(out.clauses, m.first)] = true;
  return names;
}

std::vector<bool> find_asides(const reader& r) {
  const std::size_t n = r.size();
  // Asides: "A, or if you prefer, B", "A or, if it is easier, B": a choice, not a condition.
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
  return aside;
}

bool heading_at(const reader& r, std::size_t from, std::size_t colon) {
  if (!r.is(colon, ":") || colon <= from || colon > from + 3 || r.mention(colon - 1) >= 0) {
    return false;
  }
  const std::string_view h = r.word(colon - 1);
  const bool numbered =
      colon >= from + 2 && r.is(colon - 2, "step") && !h.empty() && h[0] >= '0' && h[0] <= '9';
  return numbered || h == "order" || h == "orders" || h == "plan" || h == "task" || h == "tasks" ||
         h == "job" || h == "note" || h == "reminder" || h == "mission" || h == "instruction" ||
         h == "instructions" || h == "request" || h == "update" || h == "message" || h == "memo" ||
         h == "rule" || h == "rules" || h == "policy" || h == "notice" || h == "briefing" ||
         h == "alert" || h == "warning";
}

void split_clauses(const reader& r, const std::vector<bool>& aside, labelling& out) {
  const std::size_t n = r.size();
  const auto& mentions = out.ground.mentions;
  // Clauses: sentence punctuation, connectives, "and"/"or" before a verb, and a bare verb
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
    // The token after the place that opens a subject at k (past an article), or n.
    auto subject_end = [&](std::size_t k) {
      while (r.is(k, "the") || r.is(k, "a") || r.is(k, "an")) ++k;
      return r.mention(k) < 0 ? n : mentions[static_cast<std::size_t>(r.mention(k))].last;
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
      // "Watch order: …", "Task:", "Step 2:", "Daily plan:": a heading says what kind of
      // text follows, and its words ("watch") are no verb of it. ("Sequence:" and "Over and
      // over:" say how it is done, and stay.)
      if (w == ":" && detail::heading_at(r, current.first, i)) {
        current.first = i + 1;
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
        // (also after "and" or "but": "…, and the medical bay must be avoided")
        auto subject_at = [&](std::size_t k) {
          const std::size_t end = subject_end(k);
          return end != n && (is_copula(r.word(end)) || is_modal(r.word(end)));
        };
        std::size_t after = i + 1;
        while (r.is(after, "the") || r.is(after, "a") || r.is(after, "an")) ++after;
        const bool subject =
            subject_at(i + 1) || ((r.is(i + 1, "and") || r.is(i + 1, "but")) && subject_at(i + 2));
        if ((r.mention(after) >= 0 && !subject) || aside[std::min(i + 1, n - 1)] ||
            (!subject && (r.is(i + 1, "and") || r.is(i + 1, "or")) &&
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
        // "the archive must be visited and the cafe must be avoided": a new subject and its
        // verb after "and" open a clause of their own
        if (const std::size_t end = subject_end(i + 1);
            w == "and" && end != n && i > current.first && r.mention(i - 1) < 0 &&
            (is_modal(r.word(end)) || (is_copula(r.word(end)) && r.is(end + 1, "to")))) {
          close(i, link::conj, "and");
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
        // "until you've been to the town hall dont go into X": so does a negated imperative.
        if (w == "do" && r.negator(i + 1) && r.mention(i - 1) >= 0) {
          const detail::verb_entry v2 = r.verb(i + 2);
          if (v2.kind != verb_kind::none && detail::base_form(r.word(i + 2)) == r.word(i + 2)) {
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
        // ("only after X has been visited may the robot enter Y": after a passive too)
        const bool event_before =
            r.mention(i - 1) >= 0 ||
            ((r.word(i - 1).ends_with("ed") || r.is(i - 1, "done") || r.is(i - 1, "seen")) &&
             r.is(i - 2, "been") && i >= current.first + 3 && r.mention(i - 3) < 0 &&
             std::any_of(mentions.begin(), mentions.end(),
                         [&](const mention& m) { return m.first >= current.first && m.last < i; }));
        if ((conditional_clause || current.link == link::after) && event_before &&
            (r.is(i + 1, "you") || r.is(i + 1, "it") || r.is(i + 1, "we") ||
             (r.is(i + 1, "the") && (r.is(i + 2, "robot") || r.is(i + 2, "drone"))) ||
             // ("… may the reading room be entered")
             r.mention(i + 1) >= 0 || (r.is(i + 1, "the") && r.mention(i + 2) >= 0)) &&
            (w == "are" || w == "can" || w == "may" || w == "will" || w == "do" || w == "should" ||
             w == "shall")) {
          close(i, link::then, "");
          continue;
        }
        if (conditional_clause && (w == "you" || w == "it" || w == "we") && r.mention(i - 1) >= 0 &&
            (r.is(i + 1, "must") || r.is(i + 1, "should") || r.is(i + 1, "need") ||
             r.is(i + 1, "shall") || r.is(i + 1, "have") || r.is(i + 1, "has") ||
             r.is(i + 1, "will") || r.is(i + 1, "then") || r.verb(i + 1).kind != verb_kind::none)) {
          close(i, link::then, "");
          continue;
        }
      }
    }
    close(n, link::none, "");
  }
  if (out.clauses.empty()) out.clauses.push_back(clause{.first = 0, .last = n, .link = link::none, .cue = {}});

  const std::vector<bool> names_in = clauses_naming(out);
  // Polite words anywhere ("I wonder if you could …", "I'd be grateful if you would …").
  bool polite = false;
  for (std::size_t k = 0; k < n; ++k) {
    polite = polite || r.is(k, "wonder") || r.is(k, "possibly") || r.is(k, "kindly") ||
             r.is(k, "please") || r.is(k, "grateful") || r.is(k, "obliged") ||
             r.is(k, "appreciate") || r.is(k, "mind");
  }

  // A choice left open before "is fine": "any order", "either", "or", "whichever", "any one of".
  auto free_choice = [&](std::size_t from, std::size_t to) {
    for (std::size_t k = from; k < to; ++k) {
      if (r.is(k, "either") || r.is(k, "or") || r.is(k, "whichever") || r.is(k, "order") ||
          (r.is(k, "any") && r.is(k + 1, "one"))) {
        return true;
      }
    }
    return false;
  };
  // Clause properties: permission and a trailing "first".
  for (std::size_t c = 0; c < out.clauses.size(); ++c) {
    clause& cl = out.clauses[c];
    bool neg = false;
    for (std::size_t i = cl.first; i < cl.last; ++i) {
      if (r.negator(i)) neg = true;
    }
    bool negator_seen = false;  // a negator in [cl.first, i)
    for (std::size_t i = cl.first; i < cl.last; ++i) {
      const std::string_view w = r.word(i);
      bool negated = negator_seen;
      negator_seen = negator_seen || r.negator(i);
      // ("can you take a look at X", "could you go to X": a request, not a permission)
      // ("could the rover make its way to X?": a modal that opens a question asks)
      const bool request = (w == "can" || w == "could" || w == "would") &&
                           (r.is(i + 1, "you") || (r.is(i - 1, "you") && polite) ||
                            ((i == 0 || detail::is_punctuation(r.word(i - 1)) ||
                              r.is(i - 1, "so") || r.is(i - 1, "please")) &&
                             (r.is(i + 1, "the") || r.is(i + 1, "it") || r.is(i + 1, "we"))));
      // ("ok", "fine" grant something only as "it's ok to …", "is fine if …"; "go there ok"
      // is a filler; so is "any order is fine", "either A or B is fine": the choice is free,
      // the goal is not)
      const bool grants = w == "ok" || w == "okay" || w == "fine";
      const bool filler =
          grants && (!(r.is(i + 1, "to") || r.is(i + 1, "if") || r.is(i - 1, "is") ||
                       r.is(i - 1, "s") || r.is(i - 1, "be")) ||
                     (!r.is(i + 1, "to") && !r.is(i + 1, "if") && free_choice(cl.first, i)));
      // ("at no point may the rover go near X": a negated permission forbids; "so the
      // visitors can watch" says what for)
      for (std::size_t k = i; k > cl.first && k + 4 > i; --k) {
        if (r.is(k - 1, "so") && !r.is(k, "you") && !r.is(k, "we")) negated = true;
      }
      if (detail::is_permission_word(w) && !request && !filler && !negated && !r.is(i + 1, "not") &&
          !r.is(i + 1, "t") && !(i > 0 && (r.negator(i - 1) || r.is(i - 1, "t"))) &&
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
  // "When X, go to Y, and this applies every time", "…, always": the condition holds each time.
  for (std::size_t c = 1; c < out.clauses.size(); ++c) {
    if (names_in[c]) continue;
    bool every_time = false;
    for (std::size_t i = out.clauses[c].first; i + 1 < out.clauses[c].last + 1; ++i) {
      if ((r.is(i, "every") || r.is(i, "each")) && r.is(i + 1, "time")) every_time = true;
    }
    // "When X, go to Y after, always": a lone "always" says the same.
    bool only_always = false;
    for (std::size_t i = out.clauses[c].first; i < out.clauses[c].last; ++i) {
      if (r.is(i, "always")) {
        only_always = true;
      } else if (!detail::is_punctuation(r.word(i)) && !r.is(i, "and")) {
        only_always = false;
        break;
      }
    }
    every_time = every_time || only_always;
    if (!every_time) continue;
    for (std::size_t k = 0; k < c; ++k) {
      const link lk = out.clauses[k].link;
      if (lk == link::once || lk == link::condition) {
        out.clauses[k].link = link::whenever;
        break;
      }
    }
  }
  // "On your way to the orchard, swing by the compost heap": the clause after the way to a
  // place is a stop before it.
  for (std::size_t c = 0; c + 1 < out.clauses.size(); ++c) {
    const std::size_t i = out.clauses[c].first;
    if (!out.clauses[c + 1].sentence && i + 3 < out.clauses[c].last && r.is(i, "on") &&
        (r.is(i + 1, "your") || r.is(i + 1, "the") || r.is(i + 1, "its")) && r.is(i + 2, "way") &&
        r.is(i + 3, "to")) {
      out.clauses[c + 1].first_marked = true;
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
  // "Crane, mixer, yard.", "Survey plan: office, scaffolding, crane": a bare list of three
  // places or more, commas only and no verb, is a route in the order given.
  for (clause& cl : out.clauses) {
    std::size_t places = 0;
    bool bare = true;
    for (std::size_t k = cl.first; k < cl.last && bare; ++k) {
      if (r.mention(k) >= 0) {
        if (k == cl.first || r.mention(k - 1) != r.mention(k)) ++places;
        continue;
      }
      const std::string_view w = r.word(k);
      bare = w == "," || w == "the" || w == "." || w == "!" || r.is(k, "robot") ||
             (k + 1 == cl.last && detail::is_punctuation(w));
    }
    if (bare && places >= 3) cl.ordered = true;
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
  // "you can go to the tasting room or the bottling line", and nothing else: with no goal
  // beside it, what is allowed is what is asked.
  bool all_permitted = false;
  for (std::size_t c = 0; c < out.clauses.size(); ++c) {
    if (!names_in[c]) continue;
    if (!out.clauses[c].permission) return;
    all_permitted = true;
  }
  if (!all_permitted) return;
  for (clause& cl : out.clauses) cl.permission = false;
}

}  // namespace cottl::nlp::detail
