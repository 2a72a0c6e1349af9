// Composition rules. The chain of thought follows CoT-TL: key propositions and their roles,
// one subgoal per clause, the relations between subgoals, then the composed formula:
//   reach                 F a
//   ordered visits        F ( a & F ( b & F c ) )     ("then", "after", "before", "via", "first")
//   either / or           F ( a | b )
//   both / and            F a & F b                   (no order stated)
//   avoid until           ! a U b                     ("until", "first", "on your way", a later
//                                                      permission to go there)
//   avoid                 G ! a & ...                 (or the domain's convention)
//   stay / maintain       G a
//   repeatedly            G F a
//   a domain's recurring task shape: its template with the exception in the slot.

#include <algorithm>
#include <map>
#include <set>
#include <string>

#include "cottl/ltl/print.hpp"
#include "cottl/ltl/rewrite.hpp"
#include "rules/compose_internal.hpp"

namespace cottl::rules::detail {

namespace {

using ltl::formula;
using nlp::role;

struct goal {
  formula f;
  std::string text;
  std::size_t clause = 0;
  std::size_t token = 0;  ///< where it is named
  role kind = role::destination;
  bool repeated = false;
  bool with_previous = false;  ///< visited in any order with the previous goal ("A and B")
  bool persist = false;        ///< stayed in once reached ("go to A and stay there"): F G a
  bool sometime = false;       ///< "eventually", "at some point": in no order with another such
  bool bound = false;          ///< named only as the end of an avoidance ("until you've been to B")
};

struct constraint {
  std::string name;
  std::string text;
  nlp::scope scope = nlp::scope::unmarked;
  bool route = false;
  bool eventual = false;  ///< a stay that starts once the place is reached
  std::size_t token = 0;  ///< where it is named
  int target = -1;  ///< for until: the goal index it lasts until
  std::size_t clause = 0;
};

bool has_frame(const nlp::labelling& l, std::initializer_list<std::string_view> frames) {
  return std::any_of(l.predicates.begin(), l.predicates.end(), [&](const nlp::predicate& p) {
    return std::find(frames.begin(), frames.end(), p.frame) != frames.end();
  });
}

std::string spot(formula f) { return ltl::to_string(f); }

// Whether clause c gives some place a role.
bool names_something(const nlp::labelling& l, std::size_t c) {
  return std::any_of(l.roles.begin(), l.roles.end(),
                     [c](const nlp::role_label& r) { return r.clause == c; });
}

// The clause order: text order, then "after" clauses moved before the clause they follow,
// an opening "before" clause moved after the next one, and a "... first" clause to the front.
std::vector<std::size_t> clause_order(const nlp::labelling& l) {
  std::vector<std::size_t> order;
  for (std::size_t c = 0; c < l.clauses.size(); ++c) order.push_back(c);
  auto pos = [&order](std::size_t c) {
    return static_cast<std::size_t>(std::find(order.begin(), order.end(), c) - order.begin());
  };
  for (std::size_t c = 0; c < l.clauses.size(); ++c) {
    const nlp::clause& cl = l.clauses[c];
    // "do A after B", and "do A once B" at the end: B comes first.
    const bool trailing_once = cl.link == nlp::link::once && c + 1 == l.clauses.size();
    if ((cl.link == nlp::link::after || trailing_once) && c > 0) {
      // (the clause it follows is the last one before it that names something: "go to A, but
      // only after B" has an empty "but only" between them)
      std::size_t before = c - 1;
      while (before > 0 && !names_something(l, before) && l.clauses[before].link == nlp::link::but) {
        --before;
      }
      const std::size_t pc = pos(c), pp = pos(before);
      if (pc > pp) {
        order.erase(order.begin() + static_cast<long>(pc));
        order.insert(order.begin() + static_cast<long>(pp), c);
      }
    } else if (cl.link == nlp::link::before && c + 1 < l.clauses.size() &&
               std::none_of(order.begin(), order.begin() + static_cast<long>(pos(c)),
                            [&](std::size_t o) { return names_something(l, o); })) {
      // (the opening clause, after a call that names nothing: "Robot, before the Stube, …")
      const std::size_t pc = pos(c);
      order.erase(order.begin() + static_cast<long>(pc));
      order.insert(order.begin() + static_cast<long>(pc) + 1, c);
    }
  }
  // ", travelling through X" after a motion: a waypoint of that motion, so it comes first.
  for (std::size_t c = 1; c < l.clauses.size(); ++c) {
    const nlp::link k = l.clauses[c].link;
    // "..., but only if it takes you through X": a condition on the route is a waypoint too.
    const bool loose = (k == nlp::link::then && l.clauses[c].cue.empty()) ||
                       k == nlp::link::while_ || k == nlp::link::conj || k == nlp::link::but ||
                       k == nlp::link::condition;
    if (!loose) continue;
    bool only_paths = false, prev_goal = false;
    for (const nlp::role_label& r : l.roles) {
      if (r.clause == c) {
        if (r.role != role::path) {
          only_paths = false;
          break;
        }
        only_paths = true;
      }
    }
    // The motion it belongs to: the clause before, or the last one with a destination when
    // only stays and avoids come between ("go to A and stay there, but on the way pass B").
    std::size_t motion = c - 1;
    for (std::size_t k = c; k-- > 0;) {
      bool goal_here = false, other = false;
      for (const nlp::role_label& r : l.roles) {
        if (r.clause != k) continue;
        if (r.role == role::destination) goal_here = true;
        if (r.role == role::path || r.role == role::theme || r.role == role::source) other = true;
      }
      if (goal_here) {
        prev_goal = true;
        motion = k;
        break;
      }
      if (other) break;
    }
    if (only_paths && prev_goal) {
      const std::size_t pc = pos(c), pp = pos(motion);
      if (pc > pp) {
        order.erase(order.begin() + static_cast<long>(pc));
        order.insert(order.begin() + static_cast<long>(pp), c);
      }
    }
  }
  for (std::size_t c = 0; c < l.clauses.size(); ++c) {
    if (l.clauses[c].first_marked) {
      order.erase(order.begin() + static_cast<long>(pos(c)));
      order.insert(order.begin(), c);
    }
  }
  return order;
}

// A clause whose roles only restate the goal of the permission that follows it
// ("if you reached the yellow room, you may ...").
bool restates_condition(const nlp::labelling& l, std::size_t c) {
  const nlp::link k = l.clauses[c].link;
  if (!((k == nlp::link::condition || k == nlp::link::once) && c + 1 < l.clauses.size() &&
        l.clauses[c + 1].permission)) {
    return false;
  }
  // "only once you have been to X are you allowed into Y" with no other goal: the condition
  // is the goal.
  return std::any_of(l.roles.begin(), l.roles.end(), [&](const nlp::role_label& o) {
    return o.clause != c && !l.clauses[o.clause].permission &&
           (o.role == role::destination || o.role == role::path);
  });
}

// The first clause that states a response condition ("whenever X", "every time X", "after
// each X") and names something, or npos.
std::size_t response_clause(const nlp::labelling& l) {
  for (std::size_t c = 0; c < l.clauses.size(); ++c) {
    if (l.clauses[c].link == nlp::link::whenever && names_something(l, c)) return c;
  }
  return std::string::npos;
}

// The clauses a response condition governs: the ones that follow it up to the next "and" /
// "but" (a separate command), or, when it comes last, the clause before it.
std::vector<bool> response_scope(const nlp::labelling& l, std::size_t w) {
  std::vector<bool> in(l.clauses.size(), false);
  if (w + 1 < l.clauses.size()) {
    for (std::size_t c = w + 1; c < l.clauses.size(); ++c) {
      const nlp::link k = l.clauses[c].link;
      if (c > w + 1 && (k == nlp::link::conj || k == nlp::link::but || k == nlp::link::whenever ||
                        l.clauses[c].sentence)) {
        break;
      }
      // (a clause after the response that only forbids is a rule of its own: "..., the
      // lounge must be visited afterwards, and the pool deck is off limits")
      const bool only_avoids =
          std::any_of(l.roles.begin(), l.roles.end(),
                      [&](const nlp::role_label& o) { return o.clause == c; }) &&
          std::all_of(l.roles.begin(), l.roles.end(), [&](const nlp::role_label& o) {
            return o.clause != c || (o.role == role::avoid && o.scope != nlp::scope::until);
          });
      if (c > w + 1 && only_avoids) break;
      in[c] = true;
    }
  } else if (w > 0) {
    in[w - 1] = true;
  }
  return in;
}

}  // namespace

namespace {
plan make_plan_without_response(const nlp::labelling& l, const nlp::domain& d,
                                const conventions& c, const nlp::grounder& g);

/// Beyond a few dozen subgoals an instruction is no planning task a person writes.
constexpr std::size_t max_subgoals = 40;
}  // namespace

// A response ("whenever X, go to Y"): G ( X -> what the governed clauses ask ), next to what
// the other clauses ask.
plan make_plan(const nlp::labelling& l, const nlp::domain& d, const conventions& c,
               const nlp::grounder& g) {
  // Far more roles than subgoals can be composed (below): say so before any work, which for a
  // response would copy the labelling once for each "whenever" in it.
  if (l.roles.size() > 3 * max_subgoals) {
    plan p;
    p.failure = error{errc::limit_exceeded,
                      "the instruction names " + std::to_string(l.roles.size()) +
                          " places; the rules translator composes at most " +
                          std::to_string(max_subgoals) + " subgoals",
                      "rules"};
    return p;
  }
  const std::size_t w = response_clause(l);
  if (w == std::string::npos || c.task_template.valid()) {
    return make_plan_without_response(l, d, c, g);
  }
  const std::vector<bool> governed = response_scope(l, w);
  formula condition;
  std::string condition_text;
  for (const nlp::role_label& r : l.roles) {
    if (r.clause != w) continue;
    const formula lit = r.role == role::avoid ? formula::neg(formula::ap(r.proposition))
                                              : formula::ap(r.proposition);
    condition = !condition.valid() ? lit
                : r.disjoined      ? formula::disj(condition, lit)
                                   : formula::conj(condition, lit);
    condition_text += (condition_text.empty() ? "" : r.disjoined ? " or " : " and ") + r.text;
  }
  // (the part governed by the condition has no further response; the rest may have one:
  // "whenever A, go to B. Also, whenever C, go to D")
  auto part = [&l, w](auto keep, bool all_links) {
    nlp::labelling sub = l;
    sub.roles.clear();
    for (const nlp::role_label& r : l.roles) {
      if (keep(r.clause)) sub.roles.push_back(r);
    }
    for (std::size_t k = 0; k < sub.clauses.size(); ++k) {
      if ((all_links || k == w) && sub.clauses[k].link == nlp::link::whenever) {
        sub.clauses[k].link = nlp::link::none;
      }
    }
    return sub;
  };
  const nlp::labelling then_part = part([&](std::size_t k) { return governed[k]; }, true);
  if (then_part.roles.empty()) return make_plan_without_response(l, d, c, g);
  const nlp::labelling rest_part =
      part([&](std::size_t k) { return k != w && !governed[k]; }, false);
  plan p;
  p.confidence = 0.9;
  plan response = make_plan(then_part, d, c, g);
  if (response.failure) return response;
  p.steps = response.steps;
  p.confidence = std::min(p.confidence, response.confidence);
  const formula f = formula::always(formula::implies(condition, response.value));
  p.steps.push_back({.kind = "relation",
                     .text = "whenever " + condition_text + " holds, that is asked again",
                     .formula = spot(f)});
  std::vector<formula> parts{f};
  if (!rest_part.roles.empty()) {
    plan rest = make_plan(rest_part, d, c, g);
    if (rest.failure) return rest;
    p.steps.insert(p.steps.end(), rest.steps.begin(), rest.steps.end());
    p.confidence = std::min(p.confidence, rest.confidence);
    parts.push_back(rest.value);
  }
  p.value = formula::conj(parts);
  p.steps.push_back({.kind = "compose", .text = "the whole task", .formula = spot(p.value)});
  return p;
}

namespace {

plan make_plan_without_response(const nlp::labelling& l, const nlp::domain& d,
                                const conventions& c, const nlp::grounder& g) {
  plan p;
  p.confidence = 0.95;
  std::vector<nlp::role_label> roles = l.roles;

  // Confidence from the grounding.
  for (const nlp::role_label& r : roles) p.confidence = std::min(p.confidence, 0.95 * r.score);
  if (!l.ground.ambiguous.empty()) p.confidence *= 0.6;
  if (!l.ground.unknown.empty()) p.confidence *= 0.7;
  if (l.predicates.empty()) p.confidence *= 0.8;

  // A carried object that reaches a destination: "push the chair to the blue room" is the
  // domain's proposition for "chair to the blue room", if it has one.
  if (!l.objects.empty()) {
    const auto [obj_token, noun] = l.objects.front();
    for (nlp::role_label& r : roles) {
      if (r.first <= obj_token || r.role != role::destination) continue;
      bool replaced = false;
      for (const std::string& thing : {noun, std::string("object"), std::string("chair")}) {
        const nlp::grounding gg = g.ground(thing + " to the " + r.text);
        if (gg.mentions.size() == 1 && gg.mentions[0].proposition != r.proposition) {
          p.steps.push_back({.kind = "roles",
                             .text = "the " + noun + " is moved to " + r.text + ", which is " +
                                     gg.mentions[0].proposition,
                             .formula = ""});
          r.proposition = gg.mentions[0].proposition;
          replaced = true;
          break;
        }
      }
      if (replaced) break;
    }
  }

  // A goal whose proposition implies another one (an object that starts in some room: moving
  // it means going there first) is preceded by that one, unless the instruction names it.
  for (std::size_t i = 0; i < roles.size(); ++i) {
    if (roles[i].role != role::destination) continue;
    const nlp::proposition* prop = nullptr;
    for (const nlp::proposition& q : d.propositions) {
      if (q.name == roles[i].proposition) prop = &q;
    }
    if (prop == nullptr) continue;
    for (const std::string& before : prop->implies) {
      const bool named = std::any_of(roles.begin(), roles.end(), [&](const nlp::role_label& r) {
        return r.proposition == before;
      });
      if (named) continue;
      nlp::role_label pre = roles[i];
      pre.proposition = before;
      pre.text = before + " (implied by " + roles[i].proposition + ")";
      pre.coordinated = false;
      pre.disjoined = false;
      p.steps.push_back({.kind = "roles",
                         .text = roles[i].proposition + " implies " + before + ": reached first",
                         .formula = ""});
      roles.insert(roles.begin() + static_cast<std::ptrdiff_t>(i), pre);
      ++i;
    }
  }

  // Regions (exactly one holds at a time): "only through a region" is staying in it.
  auto is_region = [&c](const std::string& n) {
    return std::find(c.regions.begin(), c.regions.end(), n) != c.regions.end();
  };
  for (nlp::role_label& r : roles) {
    if (r.role == role::path && r.only && is_region(r.proposition)) r.role = role::stay;
  }
  // Avoiding every region but one is staying in that one.
  if (c.regions.size() >= 2) {
    std::set<std::string> avoided;
    for (const nlp::role_label& r : roles) {
      if (r.role == role::avoid && r.scope != nlp::scope::until && is_region(r.proposition)) {
        avoided.insert(r.proposition);
      }
    }
    if (avoided.size() + 1 == c.regions.size()) {
      std::string rest;
      for (const std::string& n : c.regions) {
        if (!avoided.contains(n)) rest = n;
      }
      bool placed = false;
      for (nlp::role_label& r : roles) {
        if (r.role == role::avoid && avoided.contains(r.proposition)) {
          if (!placed) {
            r.proposition = rest;
            r.role = role::stay;
            r.coordinated = false;
            r.text = "the only region not avoided (" + rest + ")";
            placed = true;
          } else {
            r.role = role::stay;  // the same stay, said again
            r.proposition = rest;
          }
        }
      }
    }
  }

  // Step 1: key propositions and their roles.
  {
    std::string text;
    for (const nlp::role_label& r : roles) {
      if (!text.empty()) text += ", ";
      const bool optional = l.clauses[r.clause].permission;
      text += r.text + " (" + r.proposition + ") is ";
      switch (r.role) {
        case role::destination: text += "a destination"; break;
        case role::path: text += "a path to pass through"; break;
        case role::source: text += "the starting point"; break;
        case role::avoid: text += "to be avoided"; break;
        case role::stay: text += "where to stay"; break;
        case role::theme: text += "the object handled"; break;
      }
      if (r.scope == nlp::scope::until) text += " until a goal is reached";
      if (optional) text += " (optional: a permission, not a goal)";
    }
    if (text.empty()) text = "no proposition of the domain is mentioned";
    p.steps.push_back({.kind = "roles", .text = text, .formula = ""});
  }
  const bool manipulation = has_frame(l, {"get-13.5.1", "put-9.1", "carry-11.4", "push-12",
                                          "search-35.2", "see-30.1"});
  if (roles.empty() && !(c.task_template.valid() && (manipulation || !l.ground.implied.empty()))) {
    p.failure = error{errc::not_found,
                      "no proposition of domain '" + d.name + "' is mentioned in the instruction",
                      "rules"};
    return p;
  }

  // A domain's recurring task shape (a template with a slot for the exception).
  const bool has_goal = std::any_of(roles.begin(), roles.end(), [](const nlp::role_label& r) {
    return r.role == role::destination || r.role == role::path;
  });
  // A domain with a template states that every task has that shape.
  (void)has_goal;
  if (c.task_template.valid()) {
    std::set<std::string> fixed;
    for (const std::string& ap : ltl::atomic_propositions(c.task_template)) {
      if (ap != c.task_slot) fixed.insert(ap);
    }
    std::vector<std::string> candidates;
    for (const std::string& n : d.proposition_names()) {
      if (!fixed.contains(n) && n != c.task_default) candidates.push_back(n);
    }
    auto is_candidate = [&](const std::string& n) {
      return std::find(candidates.begin(), candidates.end(), n) != candidates.end();
    };
    std::string slot, why;
    for (const nlp::role_label& r : roles) {
      if (r.role == role::avoid && is_candidate(r.proposition)) {
        slot = r.proposition;
        why = r.text + " is excepted";
        break;
      }
    }
    if (slot.empty()) {
      std::set<std::string> wanted;
      for (const nlp::role_label& r : roles) {
        if (r.role != role::avoid && is_candidate(r.proposition)) wanted.insert(r.proposition);
      }
      if (wanted.size() >= 2 && wanted.size() + 1 == candidates.size()) {
        for (const std::string& n : candidates) {
          if (!wanted.contains(n)) slot = n;
        }
        why = "every kind but " + slot + " is named, so " + slot + " is left out";
      }
    }
    if (slot.empty()) {
      // An exception stated as a condition: "if the block is X, do not take it / ignore it".
      // The word naming X is the one the domain reads as an exception once negated.
      for (const nlp::predicate& pr : l.predicates) {
        const bool rejects =
            pr.frame == "avoid-52" ||
            (pr.negated && (pr.frame == "get-13.5.1" || pr.frame == "put-9.1" ||
                            pr.frame == "carry-11.4"));
        const nlp::link k = l.clauses[pr.clause].link;
        if (!rejects || !(k == nlp::link::condition || k == nlp::link::once ||
                          k == nlp::link::whenever)) {
          continue;
        }
        for (std::size_t i = l.clauses[pr.clause].first; i < pr.token && slot.empty(); ++i) {
          const nlp::grounding gg = g.ground("not " + l.ground.tokens[i].norm);
          if (gg.mentions.size() == 1 && is_candidate(gg.mentions[0].proposition)) {
            slot = gg.mentions[0].proposition;
            why = l.ground.tokens[i].text + " is excepted by a condition";
          }
        }
        if (!slot.empty()) break;
      }
    }
    if (slot.empty()) {
      // The domain's grounding may imply the exception ("every colour but red is named").
      for (const std::string& n : l.ground.implied) {
        if (is_candidate(n)) {
          slot = n;
          why = n + " is implied by what the instruction names";
          break;
        }
      }
    }
    if (slot.empty()) {
      slot = c.task_default;
      why = "nothing is excepted";
      if (slot.empty()) {
        p.failure = error{errc::invalid_input,
                          "the domain's task template needs an exception and none is stated "
                          "(set task_default in [conventions])",
                          "rules"};
        return p;
      }
    }
    const formula f = ltl::substitute(c.task_template, {{c.task_slot, formula::ap(slot)}});
    p.steps.push_back({.kind = "subgoal",
                       .text = "the task follows the domain's template; " + why,
                       .formula = spot(f)});
    p.steps.push_back({.kind = "compose", .text = "the task", .formula = spot(f)});
    p.value = f;
    return p;
  }

  // Step 2: subgoals, one per clause, in temporal order.
  std::vector<goal> goals;
  std::vector<constraint> avoids, stays;
  std::vector<std::string> permitted;
  const std::vector<std::size_t> order = clause_order(l);
  // "in any order", "the order does not matter": every goal is visited in some order.
  const bool unordered = std::any_of(l.clauses.begin(), l.clauses.end(),
                                     [](const nlp::clause& k) { return k.unordered; });
  std::map<std::size_t, int> restated;  // an "until" clause -> the goal it names again
  std::vector<std::string> restricted;  // permitted only after a condition ("only after")
  for (std::size_t ci : order) {
    const nlp::clause& cl = l.clauses[ci];
    std::vector<const nlp::role_label*> in_clause;
    for (const nlp::role_label& r : roles) {
      if (r.clause == ci) in_clause.push_back(&r);
    }
    if (cl.permission) {
      // ("Only after A may you enter X": X waits for A even when X is also asked for)
      const bool restrictive = ci > 0 && l.clauses[ci - 1].only;
      for (const nlp::role_label* r : in_clause) {
        if (r->role == role::destination || r->role == role::path) {
          permitted.push_back(r->proposition);
          if (restrictive) restricted.push_back(r->proposition);
        }
      }
      continue;
    }
    if (restates_condition(l, ci)) continue;
    // Within a clause: where it starts, then what it passes, then where it ends.
    auto rank = [](role k) {
      return k == role::source ? 0 : k == role::path ? 1 : 2;
    };
    // Sort groups (a role and the roles coordinated with it) by the rank of their head.
    {
      std::vector<std::vector<const nlp::role_label*>> groups;
      for (const nlp::role_label* r : in_clause) {
        if (r->coordinated && !groups.empty()) {
          groups.back().push_back(r);
        } else {
          groups.push_back({r});
        }
      }
      std::stable_sort(groups.begin(), groups.end(), [&](const auto& a, const auto& b) {
        return rank(a.front()->role) < rank(b.front()->role);
      });
      in_clause.clear();
      for (const auto& gr : groups) in_clause.insert(in_clause.end(), gr.begin(), gr.end());
    }
    std::string subgoal_text;
    const std::size_t first_goal = goals.size();
    // "Either go to A or go to B": the clause is an alternative to the goal before it.
    bool alternative_clause = cl.link == nlp::link::disj && !goals.empty();
    // "go to A, but don't go there before you've been to B": B's order is the bound's.
    const bool bound_goal =
        (cl.link == nlp::link::before || cl.link == nlp::link::until) && ci >= 1 &&
        std::any_of(l.roles.begin(), l.roles.end(), [&](const nlp::role_label& o) {
          return o.clause == ci - 1 && o.role == role::avoid && o.scope == nlp::scope::until;
        });
    // "..., and do not enter X until you have reached A" where A is already a goal: the
    // "until" names that goal again, it adds none.
    if (cl.link == nlp::link::until && !in_clause.empty() &&
        std::all_of(in_clause.begin(), in_clause.end(), [&](const nlp::role_label* r) {
          return (r->role == role::destination || r->role == role::path) &&
                 std::any_of(goals.begin(), goals.end(), [&](const goal& gl) {
                   return gl.f == formula::ap(r->proposition);
                 });
        })) {
      for (std::size_t gi = 0; gi < goals.size(); ++gi) {
        if (goals[gi].f == formula::ap(in_clause.front()->proposition)) restated[ci] = static_cast<int>(gi);
      }
      continue;
    }
    for (const nlp::role_label* r : in_clause) {
      switch (r->role) {
        case role::avoid:
          avoids.push_back({r->proposition, r->text, r->scope, r->route, false, r->first, -1, ci});
          break;
        case role::stay:
          stays.push_back({r->proposition, r->text, r->scope, false, r->eventual, r->first, -1, ci});
          break;
        case role::source:
          if (!c.source_visited || (r->predicate >= 0 &&
              l.predicates[static_cast<std::size_t>(r->predicate)].frame == "leave-51.2")) {
            break;  // "leave X": nothing to reach
          }
          [[fallthrough]];
        case role::destination:
        case role::path:
        case role::theme: {
          // "take the yellow (colour) object": a word describing the object, not a place.
          if (r->role == role::theme &&
              std::any_of(l.objects.begin(), l.objects.end(), [&](const auto& o) {
                return o.first >= r->last && o.first <= r->last + 1;
              })) {
            break;
          }
          const formula a = formula::ap(r->proposition);
          const bool alternative =
              r->disjoined || (c.path_and_either && r->coordinated && r->role == role::path &&
                               goals.size() > first_goal && goals.back().kind == role::path);
          if (alternative_clause) {
            alternative_clause = false;
            goals.back().f = formula::disj(goals.back().f, a);
            goals.back().text += " or " + r->text;
          } else if (alternative && goals.size() > first_goal) {
            goals.back().f = formula::disj(goals.back().f, a);
            goals.back().text += " or " + r->text;
          } else if ((r->coordinated && goals.size() > first_goal &&
                      (r->role == role::destination || r->role == role::theme) &&
                      goals.back().kind == r->role && !c.ordered_and && !cl.ordered) ||
                     (unordered && !goals.empty() && r->role != role::source) ||
                     (r->additional && !goals.empty() && !r->coordinated) ||
                     (bound_goal && !goals.empty() && goals.size() == first_goal) ||
                     // ("avoid X until A, and avoid Y until B": two bounds, two goals)
                     (cl.link == nlp::link::until && ci >= 1 && !goals.empty() &&
                      goals.back().clause + 1 < ci &&
                      l.clauses[ci - 1].link == nlp::link::conj &&
                      std::any_of(l.roles.begin(), l.roles.end(), [&](const nlp::role_label& o) {
                        return o.clause == ci - 1 &&
                               (o.role == role::avoid || o.role == role::stay);
                      })) ||
                     (r->sometime && !goals.empty() && goals.back().sometime &&
                      (goals.back().clause == ci || cl.link == nlp::link::conj ||
                       (cl.link == nlp::link::then && cl.cue.empty())))) {
            // ("eventually be at A and eventually be at B": two goals, each in its own time)
            goals.push_back({a, r->text, ci, r->first, r->role, r->repeated, true, false,
                             r->sometime, bound_goal});
          } else {
            goals.push_back({a, r->text, ci, r->first, r->role, r->repeated, false, false,
                             r->sometime});
          }
          break;
        }
      }
    }
    for (std::size_t i = first_goal; i < goals.size(); ++i) {
      subgoal_text += (subgoal_text.empty() ? "" : ", then ");
      subgoal_text += std::string(goals[i].kind == role::path ? "pass through " : "reach ") +
                      goals[i].text;
    }
    if (!subgoal_text.empty()) {
      std::vector<formula> fs;
      for (std::size_t i = first_goal; i < goals.size(); ++i) {
        fs.push_back(formula::eventually(goals[i].f));
      }
      p.steps.push_back({.kind = "subgoal", .text = subgoal_text,
                         .formula = spot(formula::conj(fs))});
    }
  }

  // A conditional permission to go somewhere ("if you reached Y, you may go to X") forbids it
  // before: avoid X until Y.
  for (const std::string& x : permitted) {
    const bool is_goal = std::any_of(goals.begin(), goals.end(), [&](const goal& gl) {
      return ltl::atomic_propositions(gl.f) == std::vector<std::string>{x};
    });
    const bool avoided = std::any_of(avoids.begin(), avoids.end(),
                                     [&](const constraint& a) { return a.name == x; });
    const bool only = std::find(restricted.begin(), restricted.end(), x) != restricted.end();
    if ((!is_goal || only) && !avoided && !goals.empty()) {
      avoids.push_back({x, x, nlp::scope::until, false, false, 0, -1, 0});
    }
  }
  // "Inspect X, but only after Y": X is not reached before Y, ! x U y, besides the order.
  std::vector<formula> waits;
  for (std::size_t ci = 0; ci < l.clauses.size(); ++ci) {
    if (!l.clauses[ci].only || l.clauses[ci].link != nlp::link::after || ci == 0) continue;
    formula after_goal;
    for (const goal& gl : goals) {
      if (gl.clause == ci) after_goal = after_goal.valid() ? formula::disj(after_goal, gl.f) : gl.f;
    }
    if (!after_goal.valid()) continue;
    for (const goal& gl : goals) {
      if (gl.clause >= ci || l.clauses[gl.clause].permission) continue;
      waits.push_back(formula::until(formula::neg(gl.f), after_goal));
      p.steps.push_back({.kind = "relation",
                         .text = gl.text + " only after " + ltl::to_string(after_goal),
                         .formula = spot(waits.back())});
    }
  }

  // Step 3: relations. Until-targets: the goal of the "until" clause that follows, else the
  // last goal.
  auto goal_in_clause_after = [&](std::size_t c0) -> int {
    if (auto it = restated.find(c0 + 1); it != restated.end()) return it->second;
    for (std::size_t i = 0; i < goals.size(); ++i) {
      if (goals[i].clause == c0 + 1) return static_cast<int>(i);
    }
    // "until you have visited A, do not enter X", "but until you reach A keep away from X":
    // the "until" clause comes first.
    if (c0 >= 1 && (l.clauses[c0 - 1].link == nlp::link::until ||
                    l.clauses[c0 - 1].link == nlp::link::before)) {
      if (auto it = restated.find(c0 - 1); it != restated.end()) return it->second;
      for (std::size_t i = 0; i < goals.size(); ++i) {
        if (goals[i].clause == c0 - 1) return static_cast<int>(i);
      }
    }
    return -1;
  };
  std::vector<formula> globals;
  std::vector<std::string> at_goal;
  // A place both asked for and avoided for good ("go to the yellow room through blue or red
  // but not yellow"): the words contradict each other; the goal is kept, the avoidance is
  // dropped, and the confidence says so.
  std::erase_if(avoids, [&](const constraint& a) {
    if (a.scope == nlp::scope::until) return false;
    const bool asked = std::any_of(goals.begin(), goals.end(),
                                   [&](const goal& gl) { return gl.f == formula::ap(a.name); });
    if (!asked) return false;
    p.steps.push_back({.kind = "relation",
                       .text = a.text + " is both a goal and avoided; the avoidance is dropped",
                       .formula = ""});
    p.confidence *= 0.4;
    return true;
  });
  for (constraint& a : avoids) {
    const bool bounded = a.scope == nlp::scope::until;
    // An avoided route is avoided on the way, unless the words say "never" / "always".
    const avoid_reading reading =
        a.route && a.scope != nlp::scope::always ? c.avoid_route : c.avoid;
    if (goals.empty()) {
      globals.push_back(formula::always(formula::neg(formula::ap(a.name))));
      p.steps.push_back({.kind = "relation", .text = "never go to " + a.text,
                         .formula = spot(globals.back())});
      continue;
    }
    if (bounded || reading == avoid_reading::until) {
      // "Get to A without passing X on the way, and afterwards go to B": the route is A's,
      // the goal of its own clause (unless an "until" clause names the end).
      int own = -1;
      if (a.route && a.scope != nlp::scope::until) {
        for (std::size_t i = 0; i < goals.size(); ++i) {
          if (goals[i].clause == a.clause) own = static_cast<int>(i);
        }
      }
      const bool until_next =
          a.clause + 1 < l.clauses.size() && l.clauses[a.clause + 1].link == nlp::link::until;
      int t = own >= 0 && !until_next ? own : goal_in_clause_after(a.clause);
      const bool named = t >= 0 && t != own;
      if (t < 0) t = own;
      if (t < 0) t = static_cast<int>(goals.size()) - 1;
      // A goal named by "until" that is not the first step, is visited repeatedly, or is one
      // of several in any order ("until you've been to both A and B"): the avoidance ends at
      // that goal itself, whatever else happens around it, so it stands apart: ! X U a.
      std::vector<std::size_t> named_goals{static_cast<std::size_t>(t)};
      for (std::size_t k = static_cast<std::size_t>(t) + 1;
           named && l.clauses[goals[t].clause].link == nlp::link::until && k < goals.size() &&
           goals[k].with_previous && goals[k].clause == goals[t].clause;
           ++k) {
        named_goals.push_back(k);
      }
      if (named && (t > 0 || goals[static_cast<std::size_t>(t)].repeated || named_goals.size() > 1)) {
        for (const std::size_t k : named_goals) {
          globals.push_back(formula::until(formula::neg(formula::ap(a.name)), goals[k].f));
          p.steps.push_back({.kind = "relation",
                             .text = "avoid " + a.text + " until " + goals[k].text + " is reached",
                             .formula = spot(globals.back())});
        }
        continue;
      }
      a.target = t;
      const goal& tg = goals[static_cast<std::size_t>(t)];
      p.steps.push_back(
          {.kind = "relation",
           .text = "avoid " + a.text + " until " + tg.text + " is reached",
           .formula = spot(formula::until(formula::neg(formula::ap(a.name)), tg.f))});
    } else if (reading == avoid_reading::at_goal) {
      at_goal.push_back(a.name);
      p.steps.push_back({.kind = "relation",
                         .text = a.text + " is avoided where " + goals.back().text +
                                 " is reached (the domain's convention)",
                         .formula = spot(formula::eventually(formula::conj(
                             goals.back().f, formula::neg(formula::ap(a.name)))))});
    } else {
      globals.push_back(formula::always(formula::neg(formula::ap(a.name))));
      p.steps.push_back({.kind = "relation", .text = "always avoid " + a.text,
                         .formula = spot(globals.back())});
    }
  }
  // A stay in a place reached before ("go to A and stay there", "never leave it"), or one that
  // begins at the end ("eventually remain in A"): the last goal is kept for good, F G a.
  auto position_of = [&order](std::size_t clause) {
    return std::find(order.begin(), order.end(), clause) - order.begin();
  };
  for (auto it = stays.begin(); it != stays.end();) {
    int reached = -1;
    for (std::size_t i = 0; i < goals.size(); ++i) {
      if (goals[i].f == formula::ap(it->name) &&
          (position_of(goals[i].clause) < position_of(it->clause) ||
           (goals[i].clause == it->clause && goals[i].token < it->token))) {
        reached = static_cast<int>(i);
      }
    }
    // (the last goal but for the ends of avoidances: "go to A and stay there, but don't enter
    // X until you've been to B")
    std::size_t end = goals.size();
    while (end > 0 && goals[end - 1].bound && static_cast<int>(end - 1) > reached) --end;
    const bool last = reached >= 0 && static_cast<std::size_t>(reached) + 1 == end;
    if (it->scope != nlp::scope::until && (last || it->eventual)) {
      if (!last) {
        goals.push_back({formula::ap(it->name), it->text, it->clause, it->token,
                         role::destination, false, false, false});
      }
      goal& kept = last ? goals[static_cast<std::size_t>(reached)] : goals.back();
      kept.persist = true;
      p.steps.push_back({.kind = "relation",
                         .text = "once " + kept.text + " is reached, stay there for good",
                         .formula = spot(formula::eventually(formula::always(kept.f)))});
      it = stays.erase(it);
    } else {
      ++it;
    }
  }
  for (constraint& s : stays) {
    const int t = goal_in_clause_after(s.clause);
    if (s.scope == nlp::scope::until && t >= 0) {
      const formula f = formula::until(formula::ap(s.name), goals[static_cast<std::size_t>(t)].f);
      globals.push_back(f);
      p.steps.push_back({.kind = "relation",
                         .text = "stay in " + s.text + " until " +
                                 goals[static_cast<std::size_t>(t)].text + " is reached",
                         .formula = spot(f)});
    } else {
      globals.push_back(formula::always(formula::ap(s.name)));
      p.steps.push_back({.kind = "relation", .text = "stay in " + s.text + " throughout",
                         .formula = spot(globals.back())});
    }
  }
  if (goals.size() > 1) {
    std::string text;
    for (std::size_t i = 0; i < goals.size(); ++i) {
      if (i > 0) text += goals[i].with_previous ? " and, in any order with it, " : ", then ";
      text += goals[i].text;
    }
    const bool any_order = std::any_of(goals.begin() + 1, goals.end(),
                                       [](const goal& gl) { return gl.with_previous; });
    p.steps.push_back({.kind = "relation",
                       .text = std::string(any_order ? "visit: " : "visit in this order: ") + text,
                       .formula = ""});
  }

  // Beyond a few dozen subgoals the instruction is not a planning task a person writes, and the
  // check would be slow: answer with an error instead.
  if (goals.size() + avoids.size() + stays.size() > max_subgoals) {
    p.failure = error{errc::limit_exceeded,
                      "the instruction has " + std::to_string(goals.size()) +
                          " subgoals; the rules translator composes at most " +
                          std::to_string(max_subgoals),
                      "rules"};
    return p;
  }

  // The end of an avoidance named after the goals of other clauses ("Go to A, then B. Don't
  // enter X until you've been to C") is reached by the avoidance itself, in any order with
  // them: ! X U c stands apart, and C is no step of the sequence.
  while (goals.size() > 1 && goals.back().bound && goals.back().with_previous &&
         !goals.back().persist && !goals.back().repeated &&
         goals[goals.size() - 2].clause + 1 < goals.back().clause &&
         std::none_of(avoids.begin(), avoids.end(), [&](const constraint& a) {
           return a.target >= 0 && static_cast<std::size_t>(a.target) + 1 >= goals.size();
         })) {
    goals.pop_back();
  }

  // Step 4: compose, from the last goal back to the first. Goals in any order with each other
  // form a group, and what follows the group follows every one of them ("A, B and C, and D
  // last": F(a & F d) & F(b & F d) & F(c & F d)).
  formula rest;  // the task from goal k + 1 on
  formula tail;  // what follows the group goal k belongs to
  for (std::size_t k = goals.size(); k-- > 0;) {
    const goal& gl = goals[k];
    std::vector<formula> body{gl.persist ? formula::always(gl.f) : gl.f};
    if (k + 1 == goals.size()) {
      for (const std::string& n : at_goal) body.push_back(formula::neg(formula::ap(n)));
    }
    const bool next_unordered = k + 1 < goals.size() && goals[k + 1].with_previous;
    if (!next_unordered) tail = rest;
    if (tail.valid()) body.push_back(tail);
    const formula b = formula::conj(body);
    std::vector<formula> guards;
    for (const constraint& a : avoids) {
      if (a.target >= static_cast<int>(k)) guards.push_back(formula::neg(formula::ap(a.name)));
    }
    formula step;
    if (gl.repeated) {
      step = formula::always(formula::eventually(b));
    } else if (!guards.empty() && gl.persist) {
      // avoided on the way there; staying for good is asked apart: (! X U a) & F G a
      body[0] = gl.f;
      step = formula::conj(formula::until(formula::conj(guards), formula::conj(body)),
                           formula::eventually(formula::always(gl.f)));
    } else if (!guards.empty()) {
      step = formula::until(formula::conj(guards), b);
    } else {
      step = formula::eventually(b);
    }
    rest = (rest.valid() && next_unordered) ? formula::conj(step, rest) : step;
  }
  std::vector<formula> parts = globals;
  parts.insert(parts.end(), waits.begin(), waits.end());
  if (rest.valid()) parts.push_back(rest);
  if (parts.empty()) {
    p.failure = error{errc::not_found, "the instruction states no goal and no constraint", "rules"};
    return p;
  }
  p.value = formula::conj(parts);
  p.steps.push_back({.kind = "compose", .text = "the whole task", .formula = spot(p.value)});
  return p;
}

}  // namespace

}  // namespace cottl::rules::detail
