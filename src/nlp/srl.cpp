#include "cottl/nlp/srl.hpp"

#include <algorithm>

#include "cottl/base/text.hpp"
#include "english.hpp"
#include "lexicon_internal.hpp"
#include "srl_internal.hpp"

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

// Takes out the roles whose mention starts at one of `firsts`.
void drop_roles_at(labelling& out, const std::vector<std::size_t>& firsts) {
  std::erase_if(out.roles, [&](const role_label& l) {
    return std::find(firsts.begin(), firsts.end(), l.first) != firsts.end();
  });
}

// Whether a verb stands in [from, to), other than `except` ("I need you at X").
bool verb_in(const detail::reader& r, std::size_t from, std::size_t to,
             std::string_view except = {}) {
  for (std::size_t k = from; k < to; ++k) {
    if (r.verb(k).kind != detail::verb_kind::none && (except.empty() || !r.is(k, except))) {
      return true;
    }
  }
  return false;
}

// A correction takes back what was said: "Go to A. Belay that, go to B", "go to A, no wait,
// B", "scratch that"; "cancel the A run" takes back A alone.
void drop_cancelled(const detail::reader& r, labelling& out) {
  const std::size_t n = r.size();
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const std::string_view w = r.word(i);
    const bool retracting = w == "belay" || w == "scratch" || w == "cancel" || w == "disregard" ||
                            w == "scrap" || w == "forget";
    const bool all_of_it = (retracting && (r.is(i + 1, "that") || r.is(i + 1, "this"))) ||
                           (w == "never" && r.is(i + 1, "mind")) ||
                           (w == "no" && r.is(i + 1, "wait"));
    if (all_of_it) {
      // Back to the start of the sentence, or of the one before when the correction opens
      // its own ("… the cargo hold. No wait, belay that, …").
      std::size_t from = i;
      while (from > 0 && !detail::sentence_mark(r.word(from - 1))) --from;
      bool opens = true;
      for (std::size_t k = from; k < i; ++k) {
        opens = opens && (r.is(k, "no") || r.is(k, "wait") || r.is(k, ",") || r.is(k, "oh") ||
                          r.is(k, "actually"));
      }
      if (opens && from > 0) {
        --from;
        while (from > 0 && !detail::sentence_mark(r.word(from - 1))) --from;
      }
      std::erase_if(out.roles, [&](const role_label& l) { return l.first >= from && l.last <= i; });
      continue;
    }
    if (retracting) {
      std::size_t k = i + 1;
      while (r.is(k, "the") || r.is(k, "a") || r.is(k, "that") || r.is(k, "this")) ++k;
      const std::size_t at = k;
      std::erase_if(out.roles, [&](const role_label& l) {
        return l.first == at && (l.role == role::destination || l.role == role::path);
      });
    }
  }
}

// "The mixer is running, so never go near it", "There's a crowd at the stadium, so never fly
// over it": a place only spoken of, then avoided, is no goal.
void drop_described(const detail::reader& r, labelling& out) {
  std::vector<std::size_t> dropped;
  for (const role_label& l : out.roles) {
    if (l.role != role::avoid) continue;
    // (by a pronoun, or by name in a later clause: "The dungeon floor is being restored, so
    // keep out of the dungeon")
    // the antecedent: the last role before it for the same place
    const role_label* before = nullptr;
    for (const role_label& o : out.roles) {
      if (o.last <= l.first && o.proposition == l.proposition) before = &o;
    }
    if (before == nullptr || before->clause == l.clause ||
        (before->role != role::destination && before->role != role::theme)) {
      continue;
    }
    // (spoken of: no verb before it, and a verb of being or a teller in its clause — "is
    // running", "the chapel's glass", "there's a crowd", "we just sprayed"; "and then the camp"
    // is a goal)
    const clause& cl = out.clauses[before->clause];
    // (a bound is a goal: "don't enter A until you've been to B, and don't enter B until …")
    if (cl.link == link::until || cl.link == link::before || cl.link == link::after ||
        cl.link == link::once) {
      continue;
    }
    bool spoken_of = false;
    for (std::size_t k = cl.first; k < cl.last; ++k) {
      const std::string_view w = r.word(k);
      spoken_of = spoken_of || detail::is_copula(w) || w == "be" || w == "being" || w == "been" ||
                  w == "has" || w == "have" || w == "needs" || w.ends_with("'s") ||
                  w.ends_with("'re") || w == "s" || w == "re" ||
                  // ("We just sprayed block 2, keep clear of it": told, not asked)
                  (k < before->first && (w == "we" || w == "they" || w == "i"));
    }
    // (or where something is, with no verb: "Diesel spill by the pump.", "Wet floor in the
    // food court, so keep out of it", "fuel spill at pump 2")
    std::size_t at = before->first;
    if (r.is(at - 1, "the")) --at;
    spoken_of = spoken_of || (at > cl.first && (r.is(at - 1, "at") || r.is(at - 1, "in") ||
                                                r.is(at - 1, "on") || r.is(at - 1, "by") ||
                                                r.is(at - 1, "near") || r.is(at - 1, "around")));
    if (spoken_of && !verb_in(r, cl.first, before->first)) dropped.push_back(before->first);
  }
  drop_roles_at(out, dropped);
}

// "You're at the post office now. Remain there.", "I need you at the front desk. Please don't
// leave it.": where the robot is said to be already is no goal when it is to stay there.
void drop_present_place(const detail::reader& r, labelling& out) {
  std::vector<std::size_t> dropped;
  for (const role_label& l : out.roles) {
    if (l.role != role::destination) continue;
    const bool kept_there =
        std::any_of(out.roles.begin(), out.roles.end(), [&](const role_label& o) {
          return o.role == role::stay && !o.eventual && o.proposition == l.proposition &&
                 o.first > l.first;
        });
    if (!kept_there) continue;
    const clause& cl = out.clauses[l.clause];
    // ("The greenhouse needs watching all day, so remain inside it": the subject of what is
    // said, the place where the robot is to remain)
    std::size_t start = cl.first;
    while (r.is(start, "the") || r.is(start, "a")) ++start;
    const std::size_t after = l.last;
    // (but "the bathroom is where you should end up" names the goal)
    const bool subject = start == l.first && !r.is(after + 1, "where") &&
                         (detail::is_copula(r.word(after)) || detail::is_modal(r.word(after)) ||
                          r.is(after, "needs"));
    bool you = subject;
    for (std::size_t k = cl.first; k < l.first; ++k) {
      // (or the speaker with it: "We're at the waiting lounge …, please don't leave the lounge")
      you = you || r.is(k, "you") || r.is(k, "you're") || r.is(k, "youre") || r.is(k, "we're") ||
            r.is(k, "i'm") ||
            // ("The robot is stationed at the skate hire tonight. Do not leave it.")
            (detail::addressee(r.word(k)) && detail::is_copula(r.word(k + 1)));
    }
    if (you && !verb_in(r, cl.first, l.first, "need")) dropped.push_back(l.first);
  }
  drop_roles_at(out, dropped);
}

// "Drone, CCR. Head to the helideck.", "Drone, the CCR here.", "Control to robot: ...",
// "Robot, this is Dave at gate 2.": where a call comes from is no goal.
void drop_callers(const detail::reader& r, labelling& out) {
  std::vector<std::size_t> dropped;
  struct move {
    std::size_t first, to, clause;  // the call sign's first token, where it is asked for
  };
  std::vector<move> moved;
  for (const role_label& l : out.roles) {
    std::size_t start = l.first;
    if (r.is(start - 1, "the")) --start;
    const std::string_view after = r.word(l.last);
    const bool ends =
        after.empty() || detail::sentence_mark(after) || after == "," || after == ":" ||
        (after == "here" && l.last + 1 >= r.size()) ||
        (after == "here" && (detail::sentence_mark(r.word(l.last + 1)) || r.is(l.last + 1, ",")));
    // (a call sign after the one called, with more said after it: "Drone, the helideck." alone
    // is an order)
    const bool called = start >= 2 && r.is(start - 1, ",") &&
                        detail::addressee(r.word(start - 2)) &&
                        (start == 2 || detail::sentence_mark(r.word(start - 3))) && ends &&
                        std::any_of(out.roles.begin(), out.roles.end(),
                                    [&](const role_label& o) { return o.first > l.last; });
    const bool here = after == "here" && ends;
    const bool to_whom = after == "to" && detail::addressee(r.word(l.last + 1)) &&
                         (start == 0 || detail::sentence_mark(r.word(start - 1)));
    // ("this is Dave at gate 2", "it's Tom in the nursery": a name, then where it is)
    // (or a person by what they do: "this is the fitter on road 1")
    const auto named = [&](std::size_t k) {
      const std::string& text = out.ground.tokens[k].text;
      return r.mention(k) < 0 &&
             ((!text.empty() && text[0] >= 'A' && text[0] <= 'Z') ||
              (k > 0 && r.is(k - 1, "the") && detail::names_a_being(out.ground.tokens[k].lemma)));
    };
    // (or right after the call: "Robot, Marek in the pits.")
    const std::size_t said = start >= 3 && r.is(start - 3, "the") ? start - 4 : start - 3;
    const bool from_whom =
        start >= 3 && said < start &&
        (r.is(start - 1, "at") || r.is(start - 1, "in") || r.is(start - 1, "on") ||
         r.is(start - 1, "from")) &&
        named(start - 2) &&
        (r.is(said, "it's") ||
         (said >= 1 && r.is(said, "is") && (r.is(said - 1, "this") || r.is(said - 1, "it"))) ||
         (said >= 1 && r.is(said, ",") && detail::addressee(r.word(said - 1)) && ends));
    // ("bar manager here", "Robot, goods in staff here": a place and who speaks from it)
    const bool whose_here = r.is(l.last + 1, "here") && r.mention(l.last) < 0 &&
                            r.verb(l.last).kind == detail::verb_kind::none &&
                            !out.ground.tokens[l.last].punct &&
                            (l.last + 2 >= r.size() || detail::sentence_mark(r.word(l.last + 2)) ||
                             r.is(l.last + 2, ","));
    // ("Drone, this is control.", "this is the drawing office.": the caller is the place)
    const bool this_is =
        start >= 2 && r.is(start - 1, "is") && r.is(start - 2, "this") && ends &&
        (start == 2 || r.is(start - 3, ",") || detail::sentence_mark(r.word(start - 3)) ||
         (start >= 3 && detail::addressee(r.word(start - 3))));
    if (!(called || here || to_whom || from_whom || whose_here || this_is)) continue;
    // (but a call that asks the robot over, "I need a hand in here", "come to us", names
    // its goal)
    bool asked_over = false;
    std::size_t at = 0;
    for (std::size_t k = l.last + 2; k < r.size() && !asked_over; ++k) {
      // ("come straight over please": over to the caller)
      const std::size_t verb =
          k >= 1 && (r.is(k - 1, "straight") || r.is(k - 1, "right")) ? k - 2 : k - 1;
      const bool come_over = r.is(k, "over") && r.is(verb, "come") &&
                             (k + 1 >= r.size() || out.ground.tokens[k + 1].punct ||
                              r.is(k + 1, "please") || r.is(k + 1, "now") || r.is(k + 1, "asap"));
      asked_over =
          r.is(k, "us") || come_over ||
          (r.is(k, "here") && (r.is(k - 1, "in") || r.is(k - 1, "over") || r.is(k - 1, "back") ||
                               r.is(k - 1, "you") || r.is(k - 1, "up") || r.is(k - 1, "down") ||
                               r.verb(k - 1).kind == detail::verb_kind::motion ||
                               // ("then bring it here")
                               ((r.is(k - 1, "it") || r.is(k - 1, "them")) && k >= 2 &&
                                r.verb(k - 2).kind == detail::verb_kind::carry)));
      at = k;
    }
    if (!asked_over) {
      dropped.push_back(l.first);
      continue;
    }
    // (the robot goes there when the call says so: "Fetch the cloths from the tack room, then
    // come back to us" is the tack room first)
    // ("bring us the tyre from the stores": to us after the stores)
    const std::size_t clause = detail::clause_of(out.clauses, at);
    for (const role_label& o : out.roles) {
      if (o.role == role::source && o.clause == clause && o.first > at && r.is(at, "us")) {
        at = o.last;
        break;
      }
    }
    const bool after_others =
        std::any_of(out.roles.begin(), out.roles.end(),
                    [&](const role_label& o) { return o.first > l.last && o.last <= at; });
    if (after_others) moved.push_back({l.first, at, clause});
  }
  drop_roles_at(out, dropped);
  for (const auto& [first, at, clause] : moved) {
    const auto it = std::find_if(out.roles.begin(), out.roles.end(),
                                 [&](const role_label& o) { return o.first == first; });
    if (it == out.roles.end()) continue;
    role_label l = *it;
    out.roles.erase(it);
    l.first = at;
    l.last = at + 1;
    l.role = role::destination;
    l.clause = clause;
    l.coordinated = l.disjoined = false;
    l.predicate = -1;
    for (std::size_t p = 0; p < out.predicates.size(); ++p) {
      if (out.predicates[p].clause == l.clause && out.predicates[p].token < at) {
        l.predicate = static_cast<int>(p);
      }
    }
    const auto to = std::find_if(out.roles.begin(), out.roles.end(),
                                 [&](const role_label& o) { return o.first > at; });
    out.roles.insert(to, std::move(l));
  }
}

// "Security rule: …", "Kitchen notice: …": a place named in a heading is no goal.
void drop_headings(const detail::reader& r, labelling& out) {
  std::size_t sentence = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (detail::sentence_mark(r.word(i))) sentence = i + 1;
    if (detail::heading_at(r, sentence, i)) {
      std::erase_if(out.roles,
                    [&](const role_label& l) { return l.first >= sentence && l.last <= i; });
    }
  }
}

}  // namespace

role_labeller::role_labeller(const domain& d) : grounder_(d) {}

labelling role_labeller::label(std::string_view instruction) const {
  using detail::verb_kind;
  labelling out;
  out.ground = grounder_.ground(instruction);
  detail::resolve_pronouns(out.ground);
  const detail::reader r(out.ground);
  const std::size_t n = r.size();
  const std::vector<bool> aside = detail::find_asides(r);
  detail::split_clauses(r, aside, out);
  // Predicates: the verbs of the frame lexicon.
  for (std::size_t i = 0; i < n; ++i) {
    const detail::verb_entry v = r.verb(i);
    if (v.kind == verb_kind::none) continue;
    predicate p{.lemma = v.lemma, .frame = v.frame, .token = i, .clause = detail::clause_of(out.clauses, i)};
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

  detail::label_roles(r, aside, out);
  drop_cancelled(r, out);
  drop_described(r, out);
  drop_present_place(r, out);
  drop_headings(r, out);
  drop_callers(r, out);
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
