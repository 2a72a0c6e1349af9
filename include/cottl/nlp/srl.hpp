#pragma once
// Semantic role labelling for planning instructions: VerbNet-style predicates (from a compact
// frame lexicon of motion, manipulation, perception and maintenance verbs), the thematic role of
// every proposition mention, and the temporal/logical links between clauses.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "cottl/nlp/domain.hpp"
#include "cottl/nlp/ground.hpp"

namespace cottl::nlp {

/// The thematic role of a proposition mention.
enum class role : std::uint8_t {
  destination,  ///< where the agent should get to ("go to X")
  path,         ///< a waypoint passed on the way ("via X", "through X")
  source,       ///< where the motion starts ("from X", "leave X")
  avoid,        ///< a negated theme or location ("avoid X", "never X", "without X", "except X")
  stay,         ///< a place to remain in throughout ("stay on X", "never leave X")
  theme,        ///< an object that is manipulated ("pick up X")
};

/// "destination", "path", "source", "avoid", "stay", "theme".
[[nodiscard]] const char* to_string(role r) noexcept;

/// How a clause attaches to the clause before it (or, for the first clause, to the rest).
enum class link : std::uint8_t {
  none,       ///< the first clause, or juxtaposition
  then,       ///< "then", "and then", "next", ", " between two commands
  conj,       ///< "and" (no order stated)
  disj,       ///< "or"
  before,     ///< "before ..."
  after,      ///< "after ..."
  until,      ///< "until ...", "till ..."
  once,       ///< "once ...", "when ...", "as soon as ..."
  while_,     ///< "while ...", "as ...", "whilst ..."
  condition,  ///< "if ...", "in case ..."
  whenever,   ///< "whenever ...", "every time ..."
  but,        ///< "but ...", "however ..."
};

/// "none", "then", "and", "or", "before", "after", "until", "once", "while", "if", "whenever", "but".
[[nodiscard]] const char* to_string(link l) noexcept;

/// A verb of the frame lexicon found in the instruction.
struct predicate {
  std::string lemma;        ///< "go", "pick up", "stay away"
  std::string frame;        ///< VerbNet-like class: "run-51.3.2", "avoid-52", "put-9.1", ...
  std::size_t token = 0;    ///< index of the verb's first token
  std::size_t clause = 0;
  bool negated = false;     ///< "do not go", "never enter", "without leaving"
};

/// Temporal scope of an avoid or stay role, as the words state it.
enum class scope : std::uint8_t {
  unmarked,  ///< nothing said ("go to Y, avoiding X")
  always,    ///< "always", "never", "at all times", "ever"
  until,     ///< bounded by a later goal: "until", "first", "on your way to", "before reaching",
             ///< or a later permission to go there ("then you may go to X")
};

/// One proposition mention with its role.
struct role_label {
  std::string text;         ///< the words as written
  std::string proposition;  ///< the grounded proposition
  nlp::role role = role::destination;
  std::size_t first = 0;    ///< tokens [first, last)
  std::size_t last = 0;
  std::size_t clause = 0;
  int predicate = -1;       ///< index into `labelling::predicates`, -1 when none governs it
  bool coordinated = false; ///< joined to the previous role of the clause by "and"/"or"
  bool disjoined = false;   ///< joined by "or"
  nlp::scope scope = scope::unmarked;
  bool repeated = false;    ///< "again and again", "repeatedly", "keep visiting", "patrol"
  bool route = false;       ///< an avoided route: "without going through X", "avoid passing X"
  bool only = false;        ///< "only through X", "only via X"
  /// A stay that begins once reached: "eventually stay in X", "end up remaining in X".
  bool eventual = false;
  /// "eventually X", "at some point X": a goal of its own, in no order with another such goal.
  bool sometime = false;
  /// "and also visit X", "X too": one more goal, in no order with those before.
  bool additional = false;
  double score = 1.0;       ///< the grounder's match score
};

/// A clause: a span of tokens with its link to the previous clause.
struct clause {
  std::size_t first = 0;
  std::size_t last = 0;
  nlp::link link = link::none;
  std::string cue;          ///< the connective words ("and then", "until after")
  bool permission = false;  ///< "you may / can ...", "stay there or continue to ...": no obligation
  bool first_marked = false;  ///< "... first" after the verb: do this clause before the others
  bool ordered = false;  ///< "A, B and C in that order": coordinated goals are visited in turn
  bool unordered = false;  ///< "in any order", "the order does not matter": no order at all
  bool sentence = false;   ///< starts a new sentence
  bool only = false;       ///< "only after Y": what it conditions must wait for Y
};

/// The semantic roles of one instruction.
struct labelling {
  grounding ground;
  std::vector<clause> clauses;
  std::vector<predicate> predicates;
  std::vector<role_label> roles;  ///< in token order
  /// Non-proposition objects of manipulation verbs ("chair", "object"): (token index, word).
  std::vector<std::pair<std::size_t, std::string>> objects;

  /// The paper's bracketed form: `enter [arg0] blue room [destination] via red room [path]`.
  [[nodiscard]] std::string bracketed() const;
  /// {"propositions", "roles": [{text, proposition, role, scope, clause}], "predicates",
  ///  "clauses", "bracketed", "ambiguous", "unknown"}.
  [[nodiscard]] nlohmann::json to_json() const;
};

/// Labels instructions of one domain. Building it compiles the domain's lexicon (a grounder);
/// `label` is const, thread-safe and never throws on any input (empty, huge, non-ASCII).
class role_labeller {
 public:
  explicit role_labeller(const domain& d);

  [[nodiscard]] labelling label(std::string_view instruction) const;
  /// The grounder the labeller uses (for re-grounding composed phrases).
  [[nodiscard]] const grounder& ground() const noexcept { return grounder_; }

 private:
  grounder grounder_;
};

}  // namespace cottl::nlp
